// Consensus regions, the majority consensus region and the collaboration metric of one voting
// image (seed 001 VI.A.3, VI.B, VI.D; seed 000 III.A.2-3, IV).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <rapteam/sdv/ensemble.hpp>
#include <rapteam/sdv/labelling.hpp>
#include <rapteam/sdv/threshold.hpp>

namespace rapteam::sdv {

/// Where the cutting plane goes.
enum class Cut {
  volume,  ///< seed 000: the plane above which lies `ratio` of the ensemble's volume
  peak,    ///< seed 001: the plane at `ratio` times the ensemble's maximum
};

/// How consensus regions are cut out of the ensemble interest function.
struct ConsensusOptions {
  Cut cut = Cut::volume;
  double ratio = 0.10;  ///< r, in (0, 1); seed 000 uses 0.10, seed 001 names no value
  VolumeMeasure measure = VolumeMeasure::cap;
  double tolerance = 1e-6;  ///< volume cut with the cap measure: |achieved - ratio| at most this
  Connectivity connectivity = Connectivity::eight;
};

/// Throws std::invalid_argument naming the field when the options are unusable.
void validate(const ConsensusOptions& options);

/// An axis-aligned box in image units: [x0, x1] x [y0, y1].
struct BoundingBox {
  double x0 = 0.0;
  double y0 = 0.0;
  double x1 = 0.0;
  double y1 = 0.0;
};

/// One consensus region C_jk: a connected set of cells where the ensemble reaches the plane.
struct Region {
  int label = 0;               ///< 1 .. count, in raster order of the region's first cell
  int cells = 0;               ///< grid cells in the region
  double area = 0.0;           ///< a_kj, image units squared
  int votes = 0;               ///< n_kj, votels whose cell is in the region
  double density_ratio = 0.0;  ///< D_kj
  double volume = 0.0;         ///< share of the ensemble's unit volume over the region
  double peak = 0.0;           ///< highest density in the region, per unit image area
  BoundingBox bbox;            ///< cell-aligned, image units
};

/// The analysis of one voting image.
struct Consensus {
  double threshold = 0.0;       ///< z_k, density per unit image area (f_k integrates to 1)
  Threshold cut;                ///< the plane in cell-mass units, with the ratio it achieved
  std::vector<Region> regions;  ///< ordered by label
  /// Label of the majority (ensemble) consensus region C*_k: the region holding the most votels;
  /// on a tie the one over which the ensemble has the larger volume (equal to within 1e-9
  /// relative counts as a tie), then the smaller label. Empty when no region holds a votel.
  std::optional<int> majority;
  double collaboration = 0.0;  ///< D_k
  int cols = 0;
  int rows = 0;
  std::vector<std::int32_t> labels;  ///< per cell, row-major; 0 outside every region

  /// The label of the region holding cell `cell` (0 for none).
  [[nodiscard]] int region_of_cell(int cell) const { return labels[cell]; }
  /// The region record for a label in 1 .. regions.size().
  [[nodiscard]] const Region& region(int label) const { return regions[label - 1]; }
  /// True when cell `cell` lies in the majority region.
  [[nodiscard]] bool in_majority(int cell) const { return majority && labels[cell] == *majority; }
};

namespace detail {
/// Raw (never zero-filled) storage for the volume cut, kept between analyses.
struct CutBuffer {
  std::unique_ptr<double[]> values;
  std::size_t capacity = 0;
};
}  // namespace detail

/// Finds consensus regions again and again without allocating: keeps its working memory between
/// calls (one per thread; a VotingSession has one for its live analysis).
class ConsensusFinder {
 public:
  /// The analysis of `ensemble` into `out`, reusing out's memory. Same result as find_consensus.
  void find(const Ensemble& ensemble, const ConsensusOptions& options, Consensus& out);
  /// Allocates and writes once the working memory that find() needs on a grid of `cells` cells
  /// (the volume cut's buffer, the cells above the plane), so that find() on such a grid finds
  /// them allocated and faulted in; the labels go into the caller's Consensus::labels, whose
  /// memory is the caller's to keep. Changes no result.
  void reserve(std::size_t cells);

 private:
  detail::CutBuffer cut_scratch_;
  std::vector<std::uint8_t> inside_;
  Labelling labelling_;
  std::vector<std::int32_t> table_;
  struct Extent {
    int col0, row0, col1, row1;
  };
  std::vector<Extent> extent_;
};

/// Cuts the ensemble, labels the regions, counts their votels, picks the majority region and
/// computes the collaboration metrics, all in O(m) for m cells. An empty ensemble gives no regions.
/// Throws std::invalid_argument for unusable options.
[[nodiscard]] Consensus find_consensus(const Ensemble& ensemble,
                                       const ConsensusOptions& options = {});

}  // namespace rapteam::sdv
