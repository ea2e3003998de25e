// Which lattice frames Algorithm 2 may skip, layer by layer (seed 002, Corollary 1 and Lemma 3).
#pragma once

#include <cstddef>
#include <vector>

#include <rapteam/camera/frame_selection.hpp>
#include <rapteam/camera/lattice.hpp>

#include "node_mask.hpp"

namespace rapteam::camera::detail {

class Pruner {
 public:
  Pruner(const Lattice& lattice, Pruning rule);

  /// The frames of layer t to skip. Layers are visited from the top (largest z) down, each once,
  /// and add_failures for a layer comes before deleted_at for the layers below it.
  const NodeMask& deleted_at(std::size_t t);
  /// The frames of `layer` that failed eq. (20); rows [p0, p1] hold every set bit (p0 > p1: none).
  /// Call once for every layer visited, failures or not.
  void add_failures(std::size_t layer, const NodeMask& failing, std::size_t p0, std::size_t p1);

  /// How many lattice steps (of `step`, `count` points) a frame may be shifted and still lie
  /// inside a frame `reach` larger in half-width: the largest r with r * step <= reach, rounded
  /// down a hair so that rounding can only make it smaller.
  static std::size_t radius_for(double reach, double step, std::size_t count);

 private:
  struct Source {
    std::size_t layer;
    NodeMask mask;  // failures of `layer`, spread to the frames they contain so far
    std::size_t p0, p1;
    std::size_t rows_applied = 0, columns_applied = 0;
    bool merged = false;  // mask, as it is now, is in deleted_
  };
  std::size_t radius(double reach, double step, std::size_t count) const;

  const Lattice& lattice_;
  Pruning rule_;
  std::vector<Source> sources_;
  NodeMask deleted_;  // contained_frames: the union of the sources' masks, kept between layers
  NodeMask carried_;  // Pruning::paper_lemma3_unsound: what the layer above passes down
  bool carried_any_ = false;
  std::vector<std::uint64_t> scratch_;
};

}  // namespace rapteam::camera::detail
