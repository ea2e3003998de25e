#include "pruner.hpp"

#include <cmath>

namespace rapteam::camera::detail {

Pruner::Pruner(const Lattice& lattice, Pruning rule)
    : lattice_(lattice),
      rule_(rule),
      deleted_(lattice.xs().size(), lattice.ys().size()),
      carried_(lattice.xs().size(), lattice.ys().size()) {}

// How many lattice steps a frame may be shifted and still lie inside a frame `reach` larger in
// half-width: the largest r with r * step <= reach. Rounded down a hair (1e-12) so that rounding
// can only make the pyramid smaller, which skips less but never skips a frame that is not inside.
std::size_t Pruner::radius(double reach, double step, std::size_t count) const {
  return radius_for(reach, step, count);
}

std::size_t Pruner::radius_for(double reach, double step, std::size_t count) {
  if (!(step > 0) || count <= 1) {
    return 0;
  }
  const double r = std::floor(reach / step * (1 - 1e-12));
  return r <= 0 ? 0 : static_cast<std::size_t>(std::min(r, static_cast<double>(count - 1)));
}

const NodeMask& Pruner::deleted_at(std::size_t t) {
  if (rule_ == Pruning::paper_lemma3_unsound) {
    deleted_.clear();
    if (carried_any_) {
      deleted_ = carried_;
    }
    return deleted_;
  }
  // The deleted set only grows as t falls (every source's rectangles grow with the gap, and
  // sources are only added), so deleted_ keeps the union so far and takes in only the sources
  // that are new or grew since the last layer: the same set as OR-ing all of them afresh, without
  // a pass over every source's rows for every layer.
  const Camera& camera = lattice_.camera();
  const auto& zs = lattice_.zs();
  const std::size_t nx = lattice_.xs().size(), ny = lattice_.ys().size();
  for (Source& s : sources_) {
    // Eq. (21): [x, y, z] lies inside [x', y', z'] when |x - x'| <= kx (z' - z) / 2 and
    // |y - y'| <= ky (z' - z) / 2; rectangles of lattice steps, growing with the layer gap.
    const double gap = zs[s.layer] - zs[t];
    const std::size_t rows = radius(camera.kx * gap / 2, lattice_.dx(), nx);
    const std::size_t columns = radius(camera.ky * gap / 2, lattice_.dy(), ny);
    bool changed = !s.merged;
    if (rows > s.rows_applied) {
      s.mask.dilate_rows(rows - s.rows_applied, s.p0, s.p1, scratch_);
      s.rows_applied = rows;
      changed = true;
    }
    if (columns > s.columns_applied) {
      s.mask.dilate_columns(columns - s.columns_applied, s.p0, s.p1);
      s.columns_applied = columns;
      changed = true;
    }
    if (changed) {
      deleted_.or_rows(s.mask, s.p0, s.p1);
      s.merged = true;
    }
  }
  return deleted_;
}

void Pruner::add_failures(std::size_t layer, const NodeMask& failing, std::size_t p0,
                          std::size_t p1) {
  const bool any = p0 <= p1;
  if (rule_ == Pruning::paper_lemma3_unsound) {
    // "If a node is deleted ... its nine child nodes in the next layer should also be deleted":
    // the deleted and the failed of this layer pass their 3 x 3 neighbourhood down.
    carried_ = deleted_;
    if (any) {
      carried_.or_rows(failing, p0, p1);
    }
    std::size_t lo = 0, hi = carried_.rows() - 1;
    carried_.dilate_rows(1, lo, hi, scratch_);
    carried_.dilate_columns(1, 0, carried_.rows() - 1);
    carried_any_ = true;
    return;
  }
  if (any) {
    sources_.push_back(Source{layer, failing, p0, p1});
  }
}

}  // namespace rapteam::camera::detail
