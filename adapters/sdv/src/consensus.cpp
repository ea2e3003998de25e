#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <rapteam/sdv/collaboration.hpp>
#include <rapteam/sdv/consensus.hpp>

#include "cut_buffer.hpp"

namespace rapteam::sdv {

void validate(const ConsensusOptions& options) {
  if (!(options.ratio > 0.0 && options.ratio < 1.0)) {
    throw std::invalid_argument("ratio must be between 0 and 1 (exclusive)");
  }
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0)) {
    throw std::invalid_argument("tolerance must be between 0 and 1 (exclusive)");
  }
  if (options.connectivity != Connectivity::four && options.connectivity != Connectivity::eight) {
    throw std::invalid_argument("connectivity must be 4 or 8");
  }
}

namespace {

// Majority rule: more votels wins; a tie goes to the larger ensemble volume, then the smaller
// label. The volume comparison tolerates rounding so that mirror-image inputs tie exactly.
bool beats(const Region& a, const Region& b) {
  if (a.votes != b.votes) {
    return a.votes > b.votes;
  }
  if (std::abs(a.volume - b.volume) > 1e-9 * std::max(a.volume, b.volume)) {
    return a.volume > b.volume;
  }
  return a.label < b.label;
}

}  // namespace

void ConsensusFinder::find(const Ensemble& ensemble, const ConsensusOptions& options,
                           Consensus& out) {
  validate(options);
  const ImageGrid& grid = ensemble.grid();
  out.cols = grid.cols;
  out.rows = grid.rows;
  out.regions.clear();
  out.majority.reset();
  out.collaboration = 0.0;
  out.threshold = 0.0;
  out.cut = {};
  const std::span<const double> mass = ensemble.mass();
  if (ensemble.votes() == 0) {
    out.labels.assign(mass.size(), 0);
    return;
  }
  out.cut = options.cut == Cut::volume ? detail::volume_cut(mass, options.ratio, options.measure,
                                                            options.tolerance, cut_scratch_)
                                       : peak_cut(mass, options.ratio);
  const double n = static_cast<double>(ensemble.votes());
  const double per_density = 1.0 / (n * grid.cell_area());  // cell mass -> density of f_k
  out.threshold = out.cut.level * per_density;

  inside_.resize(mass.size());
  const double level = out.cut.level;
  for (std::size_t c = 0; c < mass.size(); ++c) {
    inside_[c] = mass[c] > 0.0 && mass[c] >= level;
  }
  // Label into our own buffer, then swap it with the caller's: both keep their capacity.
  labelling_.labels.swap(out.labels);
  label_components(inside_, grid.cols, grid.rows, options.connectivity, labelling_, table_);
  labelling_.labels.swap(out.labels);

  out.regions.resize(static_cast<std::size_t>(labelling_.count));
  std::vector<Extent>& extent = extent_;
  extent.assign(out.regions.size(), {grid.cols, grid.rows, -1, -1});
  const std::span<const std::int32_t> counts = ensemble.counts();
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      const std::size_t c = static_cast<std::size_t>(row) * grid.cols + col;
      const std::int32_t label = out.labels[c];
      if (label == 0) {
        continue;
      }
      Region& r = out.regions[label - 1];
      ++r.cells;
      r.votes += counts[c];
      r.volume += mass[c];
      r.peak = std::max(r.peak, mass[c]);
      Extent& e = extent[label - 1];
      e.col0 = std::min(e.col0, col);
      e.row0 = std::min(e.row0, row);
      e.col1 = std::max(e.col1, col);
      e.row1 = std::max(e.row1, row);
    }
  }

  const double image_area = grid.image_area();
  double votes_in_regions = 0.0;
  double regions_area = 0.0;
  for (std::size_t j = 0; j < out.regions.size(); ++j) {
    Region& r = out.regions[j];
    r.label = static_cast<int>(j) + 1;
    r.area = r.cells * grid.cell_area();
    r.volume /= n;
    r.peak *= per_density;
    r.density_ratio = density_ratio(r.votes, n, r.area, image_area);
    const Extent& e = extent[j];
    // The far edges are the image's own, not a product that rounding could push past it.
    r.bbox = {e.col0 * grid.cell_width(), e.row0 * grid.cell_height(),
              e.col1 + 1 == grid.cols ? grid.width : (e.col1 + 1) * grid.cell_width(),
              e.row1 + 1 == grid.rows ? grid.height : (e.row1 + 1) * grid.cell_height()};
    votes_in_regions += r.votes;
    regions_area += r.area;
    if (r.votes > 0 && (!out.majority || beats(r, out.region(*out.majority)))) {
      out.majority = r.label;
    }
  }
  out.collaboration = collaboration(votes_in_regions, n, regions_area, image_area);
}

void ConsensusFinder::reserve(std::size_t cells) {
  // The cut's ping-pong buffer holds at most every cell twice (detail::volume_cut).
  if (cut_scratch_.capacity < 2 * cells) {
    cut_scratch_.values.reset(new double[2 * cells]);
    cut_scratch_.capacity = 2 * cells;
  }
  std::fill_n(cut_scratch_.values.get(), cut_scratch_.capacity, 0.0);
  inside_.assign(cells, 0);
  // The labels are written into the caller's Consensus::labels (swapped in), not kept here.
}

Consensus find_consensus(const Ensemble& ensemble, const ConsensusOptions& options) {
  ConsensusFinder finder;
  Consensus out;
  finder.find(ensemble, options, out);
  return out;
}

}  // namespace rapteam::sdv
