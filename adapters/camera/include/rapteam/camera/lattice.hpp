// The lattice of candidate frames (seed 002, eq. 6) and the spacing that makes Theorem 1 hold.
#pragma once

#include <cstdint>
#include <vector>

#include <rapteam/camera/problem.hpp>

namespace rapteam::camera {

/// Limits that keep a search from exhausting memory or time on an extreme epsilon.
struct LatticeLimits {
  std::uint64_t max_points = std::uint64_t{1} << 28;            // whole lattice
  std::uint64_t max_points_per_layer = std::uint64_t{1} << 20;  // one zoom layer
  /// The raster search's estimated work, in cell visits: (4 x points per layer + the requests'
  /// boundary length in cells) x layers. 2^32 is a few tens of seconds on one core and more than
  /// the largest lattice alone needs (4 x 2^28); what exceeds it is a long boundary (a comb of
  /// many teeth) on a fine lattice. Checked by FrameSelector::select before any work.
  std::uint64_t max_raster_work = std::uint64_t{1} << 32;
};

/// The candidate frames of Algorithms I and II for a camera and an approximation bound epsilon.
///
/// Spacing (eq. 19): dz = (1/2) (epsilon / (1 - epsilon)) zmin and d = min(kx, ky) dz. Where the
/// paper's lattice (multiples of d and dz) would miss the far edges of the ranges, this one does
/// not: each axis is divided into equal steps no longer than d (or dz), with both ends included,
/// so every x in [0, w] is within d/2 of a lattice x, and the layers run from zmin to zmax
/// exactly. All lattice frames are within the camera's ranges. Then for every frame c* with
/// z* <= guaranteed_zmax() there is a lattice frame containing it whose size is at most z* + 2dz,
/// which is what Theorem 1 needs (see docs/frame-selection.md).
class Lattice {
 public:
  /// Throws InputError when the camera is invalid, epsilon is not in (0, 1), or the lattice would
  /// be larger than `limits` allow (the message says how large and what to change).
  static Lattice for_bound(const Camera& camera, double epsilon, const LatticeLimits& limits = {});

  const Camera& camera() const { return camera_; }
  double epsilon() const { return epsilon_; }
  /// Lattice pan and tilt values, ascending, from 0 to w (0 to h).
  const std::vector<double>& xs() const { return xs_; }
  const std::vector<double>& ys() const { return ys_; }
  /// Lattice frame sizes, ascending, from zmin to zmax (one layer when zmin == zmax).
  const std::vector<double>& zs() const { return zs_; }
  std::uint64_t size() const;
  std::uint64_t points_per_layer() const;

  /// dz of eq. (19) and d = min(kx, ky) dz, the spacings the paper prescribes.
  double nominal_dz() const { return nominal_dz_; }
  double nominal_d() const { return nominal_d_; }
  /// The spacings used (each no larger than the nominal one; 0 for a single value).
  double dx() const { return dx_; }
  double dy() const { return dy_; }
  double dz() const { return dz_; }

  /// epsilon_u of Theorem 1 for the spacings used: 1 - zmin / (zmin + max(dx/kx, dy/ky) + dz).
  /// Never more than epsilon().
  double guaranteed_bound() const;
  /// The largest optimal-frame size the guarantee covers: zmax - max(dx/kx, dy/ky). An optimum
  /// bigger than that has no lattice frame around it within the zoom range (the paper's lattice
  /// goes up to zmax + 2 dz instead, outside the camera's range; see the docs).
  double guaranteed_zmax() const;

 private:
  Lattice() = default;
  Camera camera_;
  double epsilon_ = 0;
  std::vector<double> xs_, ys_, zs_;
  double nominal_dz_ = 0, nominal_d_ = 0, dx_ = 0, dy_ = 0, dz_ = 0;
};

}  // namespace rapteam::camera
