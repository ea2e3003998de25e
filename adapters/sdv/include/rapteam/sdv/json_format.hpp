// The JSON format of `rapteam sdv` (docs/sdv.md, "The command"): one voting image in, its analysis
// out. Parsing never throws: bad input of any kind gives an error message naming the field.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/checked.hpp>
#include <rapteam/sdv/consensus.hpp>
#include <rapteam/sdv/ensemble.hpp>
#include <rapteam/sdv/voting_image.hpp>

namespace rapteam::sdv {

/// Largest request text parse_analysis_request accepts (and `rapteam sdv` reads): room for the
/// 1,000,000-vote benchmark image with full-precision coordinates (73 MiB). Worst-case memory
/// for an input at this size is in docs/sdv.md, "Memory budget".
inline constexpr std::size_t kMaxRequestBytes = std::size_t{96} << 20;
/// Longest voter name, in bytes (names are echoed in the output and kept per vote).
inline constexpr std::size_t kMaxVoterNameBytes = 256;

/// One voting image as the command reads it.
struct AnalysisRequest {
  ImageGrid grid;
  /// The default voter interest function, from "sigma". When every vote has its own, sigma 1, or
  /// sigma = the larger image side where 1 is outside sigma's range for the image (no vote uses
  /// it then, but the ensemble builds it).
  Covariance covariance = Covariance::isotropic(1.0);
  KernelOptions kernel;
  ConsensusOptions consensus;
  /// The voting image V_k: each voter's latest votel (largest "t"; on equal t the later one in
  /// the input), in the order in which voters first appear in the input.
  std::vector<Votel> votes;
  /// The positions of `votes`, parallel to it, kept apart so that the analysis of a large image
  /// reads 16 bytes per vote rather than each whole Votel. The parser fills it; when its size
  /// differs from that of `votes` (a request built by hand), the analysis takes the positions
  /// from `votes`.
  std::vector<Point> points;
  /// The voter of each vote as a number, parallel to `votes` when the parser filled it: voters
  /// are numbered 0, 1, 2, ... in the order in which they first appear in the input (the parser
  /// looks each name up as it copies it). With these, replace_voters() is one pass over 4 bytes
  /// per vote with no table: a voter's kept slot is its number. A request built by hand may
  /// leave it empty, and replace_voters() then goes by the names (voter_hashes); it does so too
  /// when the numbers cannot be a first-appearance numbering (a number more than one above all
  /// numbers before it). Numbers of that form are trusted to tell the voters apart.
  std::vector<std::uint32_t> voter_ids;
  /// Hashes of the voters' names, parallel to `votes` when given; used by replace_voters() only
  /// when voter_ids is not a first-appearance numbering of the votes, and computed by it then if
  /// absent. The parser does not fill it (it fills voter_ids).
  std::vector<std::uint64_t> voter_hashes;
  /// Whether some vote carries its own covariance (the analysis then reads `votes` for shapes).
  bool shaped = false;
  /// The frame the request is held in (docs/sdv.md, "Input ranges"): grid.width, x positions and
  /// x extents are the input's times 2^-scale_x, and likewise y with scale_y. The parser sets them
  /// to 0 (no scaling, bit-for-bit the input) for a side within [kMinUnscaledSide,
  /// kMaxUnscaledSide] and otherwise to std::ilogb of the side, so that the analysis never squares
  /// an extreme length; format_analysis() writes its output back in input units. 0 for a request
  /// built by hand.
  int scale_x = 0;
  int scale_y = 0;
  std::size_t votes_read = 0;  ///< votes in the input, before later ones replaced earlier ones
};

/// Image sides in [kMinUnscaledSide, kMaxUnscaledSide] are analysed as given; a side outside is
/// rescaled exactly by a power of two (AnalysisRequest::scale_x, scale_y).
inline constexpr double kMinUnscaledSide = 0x1p-60;
inline constexpr double kMaxUnscaledSide = 0x1p60;
/// Smallest image area width * height accepted: the densities per unit area of the output (at
/// most cells / area) then stay finite. The largest is the largest finite double.
inline constexpr double kMinImageArea = 0x1p-1000;

/// Either a request or the reason there is none ("votes[2].x: 700 is outside the image width
/// [0, 640]", ...).
using ParsedRequest = Checked<AnalysisRequest>;

/// Parses and validates the input format. Never throws (short of running out of memory).
[[nodiscard]] ParsedRequest parse_analysis_request(std::string_view json);

/// parse_analysis_request without voter replacement: `votes` (and `points`) hold every votel in
/// input order, votes_read of them, and replace_voters() finishes the job. `rapteam sdv` parses
/// this way so that its elapsed_us covers voter replacement as well as the analysis.
[[nodiscard]] ParsedRequest parse_analysis_request_as_read(std::string_view json);

/// Voter replacement: keeps each voter's latest votel (largest t; on equal t the later one),
/// in the order in which voters first appear, in `votes` and, when they are parallel, `points`,
/// `voter_ids` (afterwards 0, 1, 2, ...) and `voter_hashes`.
/// parse_analysis_request_as_read() followed by this equals parse_analysis_request().
void replace_voters(AnalysisRequest& request);

/// The analysis of a request: the ensemble, its consensus, and for every vote of the request
/// whether its votel lies in the majority region. Lengths, areas and densities are in the frame
/// of the request (AnalysisRequest::scale_x, scale_y; the input's units unless it was rescaled).
struct ImageAnalysis {
  Ensemble ensemble;
  Consensus consensus;
  std::vector<std::uint8_t> in_majority;  ///< parallel to AnalysisRequest::votes
};

/// Builds the interest functions and the ensemble, and finds the consensus. Throws
/// std::invalid_argument only for a request that parse_analysis_request would have rejected.
[[nodiscard]] ImageAnalysis analyze_request(const AnalysisRequest& request);

/// The output format: threshold, regions by label, majority, collaboration, voters in request
/// order, elapsed_us; lengths, areas and densities in the input's units (undoing the request's
/// scale_x and scale_y exactly). `indent` < 0 prints on one line.
[[nodiscard]] std::string format_analysis(const AnalysisRequest& request,
                                          const ImageAnalysis& analysis, double elapsed_us,
                                          int indent = 2);

/// The analysis of a closed voting image in the same format (voters from the outcome, no
/// elapsed_us); what the store keeps as the self-describing result of an image.
[[nodiscard]] std::string format_outcome(const ImageOutcome& outcome);

}  // namespace rapteam::sdv
