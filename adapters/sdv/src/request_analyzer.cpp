#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>

#include <rapteam/sdv/request_analyzer.hpp>

namespace rapteam::sdv {

void RequestAnalyzer::reserve(const AnalysisRequest& request) {
  if (analysis_) {
    analysis_->ensemble.reset(request.grid, request.covariance, request.kernel);
  } else {
    analysis_.emplace(
        ImageAnalysis{Ensemble(request.grid, request.covariance, request.kernel), {}, {}});
  }
  const auto cells = static_cast<std::size_t>(request.grid.cells());
  analysis_->ensemble.reserve(request.votes.size());
  finder_.reserve(cells);
  analysis_->consensus.labels.assign(cells, 0);
  majority_cell_.assign(cells, 0);
  analysis_->in_majority.assign(request.votes.size(), 0);
}

const ImageAnalysis& RequestAnalyzer::analyze(const AnalysisRequest& request) {
  if (analysis_) {
    analysis_->ensemble.reset(request.grid, request.covariance, request.kernel);
  } else {
    analysis_.emplace(
        ImageAnalysis{Ensemble(request.grid, request.covariance, request.kernel), {}, {}});
  }
  ImageAnalysis& out = *analysis_;
  const std::size_t n = request.votes.size();
  if (request.points.size() == n && !request.shaped) {
    // Every voter has the default shape: the ensemble needs the positions only.
    out.ensemble.assign(std::span<const Point>(request.points));
  } else {
    std::vector<Placement> placements;
    placements.reserve(n);
    for (const Votel& v : request.votes) {
      placements.push_back(
          {v.at, v.covariance ? out.ensemble.kernel(*v.covariance) : Ensemble::default_kernel});
    }
    out.ensemble.assign(placements);
  }
  finder_.find(out.ensemble, request.consensus, out.consensus);

  // Membership: whether each cell lies in the majority region, then one look-up per vote through
  // the bin the ensemble already found for it (no second pass over the positions).
  const Consensus& c = out.consensus;
  majority_cell_.resize(c.labels.size());
  if (c.majority) {
    const std::int32_t majority = *c.majority;
    for (std::size_t cell = 0; cell < c.labels.size(); ++cell) {
      majority_cell_[cell] = c.labels[cell] == majority ? 1 : 0;
    }
  } else {
    std::fill(majority_cell_.begin(), majority_cell_.end(), std::uint8_t{0});
  }
  out.in_majority.resize(n);  // no fill when reserve() sized it for the votes
  out.ensemble.lookup_assigned(majority_cell_, out.in_majority);
  return out;
}

ImageAnalysis RequestAnalyzer::take() && {
  ImageAnalysis out = std::move(*analysis_);
  analysis_.reset();
  return out;
}

}  // namespace rapteam::sdv
