// analyze_request with its working memory kept between analyses and allocated up front: what
// `rapteam sdv` runs, so that its elapsed_us times the analysis and not the allocation and first
// touch of its buffers (docs/sdv.md, "Sixth round").
#pragma once

#include <optional>
#include <vector>

#include <rapteam/sdv/consensus.hpp>
#include <rapteam/sdv/json_format.hpp>

namespace rapteam::sdv {

/// Analyses requests one after another in memory it keeps: the ensemble's grid, counts and
/// binning and convolution buffers, the consensus finder's, the labels, the membership. One
/// caller at a time.
class RequestAnalyzer {
 public:
  /// Allocates and writes once all the working memory that analyze() of `request` needs (its
  /// grid, default shape and kernel options, and up to request.votes.size() votes with the
  /// default shape), so that analyze() finds it allocated and faulted in. Throws
  /// std::invalid_argument for a request that parse_analysis_request would have rejected.
  void reserve(const AnalysisRequest& request);
  /// The analysis of `request`, bit for bit analyze_request(request), reusing the memory of the
  /// previous analysis; valid until the next call. Throws as analyze_request does.
  const ImageAnalysis& analyze(const AnalysisRequest& request);
  /// The last analysis, moved out (the analyzer then starts from nothing again). Precondition:
  /// analyze() was called.
  ImageAnalysis take() &&;

 private:
  std::optional<ImageAnalysis> analysis_;
  ConsensusFinder finder_;
  std::vector<std::uint8_t> majority_cell_;
};

}  // namespace rapteam::sdv
