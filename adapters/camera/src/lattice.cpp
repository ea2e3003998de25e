// Lattice construction from epsilon (Algorithm 1, first step; eq. 19).
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include <rapteam/camera/lattice.hpp>

namespace rapteam::camera {
namespace {

// Number of equal steps, each at most `step`, that cover `range`; 0 for an empty range. Done in
// double so that an absurd ratio is caught by the limit checks before anything is allocated.
double steps_for(double range, double step) {
  return range > 0 ? std::ceil(range / step) : 0;
}

std::vector<double> evenly_spaced(double from, double to, double steps) {
  const auto n = static_cast<std::size_t>(steps);
  std::vector<double> values(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    values[i] =
        n == 0 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(n);
  }
  values.back() = to;  // exactly, whatever the rounding above did
  return values;
}

struct Counts {
  double per_layer, total;
};

Counts counts_for(const Camera& camera, double epsilon) {
  const double dz = 0.5 * (epsilon / (1 - epsilon)) * camera.zmin;
  const double d = std::min(camera.kx, camera.ky) * dz;
  const double per_layer = (steps_for(camera.w, d) + 1) * (steps_for(camera.h, d) + 1);
  return {per_layer, per_layer * (steps_for(camera.zmax - camera.zmin, dz) + 1)};
}

bool fits(const Counts& c, const LatticeLimits& limits) {
  return c.per_layer <= static_cast<double>(limits.max_points_per_layer) &&
         c.total <= static_cast<double>(limits.max_points);
}

// Epsilon above this is no useful advice: the guarantee of Theorem 1 is then close to nothing.
constexpr double kLargestAdvisedEpsilon = 0.5;

// Why the lattice is too large, and what would fix it: the smallest epsilon that fits when there
// is a useful one, else the camera value that makes the steps so small (zmin, kx or ky) or the
// ranges so long (w, h, zmax - zmin).
std::string too_large_message(const Camera& camera, double epsilon, const LatticeLimits& limits,
                              double per_layer, double total) {
  const bool layer = !(per_layer <= static_cast<double>(limits.max_points_per_layer));
  const double dz = 0.5 * (epsilon / (1 - epsilon)) * camera.zmin;
  const double d = std::min(camera.kx, camera.ky) * dz;
  std::string message =
      layer ? fmt::format(
                  "epsilon {} needs {:.0f} lattice points per zoom layer, more than the "
                  "limit of {}: the pan step d = min(kx, ky) * dz = {:.6g} (dz = "
                  "epsilon / (1 - epsilon) * zmin / 2 = {:.6g}) across w = {} and h = {}",
                  epsilon, per_layer, limits.max_points_per_layer, d, dz, camera.w, camera.h)
            : fmt::format(
                  "epsilon {} needs {:.0f} lattice points, more than the limit of {}: "
                  "{:.0f} per zoom layer, and zoom layers dz = {:.6g} apart from zmin "
                  "= {} to zmax = {}",
                  epsilon, total, limits.max_points, per_layer, dz, camera.zmin, camera.zmax);
  // The counts fall as epsilon grows: bisect for the smallest epsilon that fits.
  if (fits(counts_for(camera, kLargestAdvisedEpsilon), limits)) {
    double lo = epsilon;
    double hi = kLargestAdvisedEpsilon;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fits(counts_for(camera, mid), limits) ? hi : lo) = mid;
    }
    return message + fmt::format("; use a larger epsilon (at least {:.3g}) or a larger zmin", hi);
  }
  if (layer) {
    return message + fmt::format(
                         "; no epsilon up to {} fits: the smallest frame is too small for these "
                         "pan and tilt ranges (min(kx, ky) * zmin = {:g}); use a larger zmin, kx "
                         "or ky, or smaller w and h",
                         kLargestAdvisedEpsilon, std::min(camera.kx, camera.ky) * camera.zmin);
  }
  return message + fmt::format(
                       "; no epsilon up to {} fits: the zoom range is too long for zmin = {:g} "
                       "(use a larger zmin or a smaller zmax)",
                       kLargestAdvisedEpsilon, camera.zmin);
}

}  // namespace

Lattice Lattice::for_bound(const Camera& camera, double epsilon, const LatticeLimits& limits) {
  if (auto problem = check_camera(camera)) {
    throw InputError(*problem);
  }
  if (!(epsilon > 0 && epsilon < 1)) {
    throw InputError(fmt::format("epsilon must be in (0, 1), got {}", epsilon));
  }
  Lattice l;
  l.camera_ = camera;
  l.epsilon_ = epsilon;
  l.nominal_dz_ = 0.5 * (epsilon / (1 - epsilon)) * camera.zmin;  // eq. (19)
  l.nominal_d_ = std::min(camera.kx, camera.ky) * l.nominal_dz_;  // d = min(kx, ky) dz

  const double nx = steps_for(camera.w, l.nominal_d_);
  const double ny = steps_for(camera.h, l.nominal_d_);
  const double nz = steps_for(camera.zmax - camera.zmin, l.nominal_dz_);
  const double per_layer = (nx + 1) * (ny + 1);
  const double total = per_layer * (nz + 1);
  if (!(per_layer <= static_cast<double>(limits.max_points_per_layer)) ||
      !(total <= static_cast<double>(limits.max_points))) {
    throw InputError(too_large_message(camera, epsilon, limits, per_layer, total));
  }
  l.xs_ = evenly_spaced(0, camera.w, nx);
  l.ys_ = evenly_spaced(0, camera.h, ny);
  l.zs_ = evenly_spaced(camera.zmin, camera.zmax, nz);
  l.dx_ = nx > 0 ? camera.w / nx : 0;
  l.dy_ = ny > 0 ? camera.h / ny : 0;
  l.dz_ = nz > 0 ? (camera.zmax - camera.zmin) / nz : 0;
  return l;
}

std::uint64_t Lattice::points_per_layer() const {
  return static_cast<std::uint64_t>(xs_.size()) * ys_.size();
}

std::uint64_t Lattice::size() const {
  return points_per_layer() * zs_.size();
}

double Lattice::guaranteed_bound() const {
  // Lemma 2 with these spacings: the nearest lattice centre is at most dx/2 and dy/2 away, which
  // grows the enclosing frame by at most max(dx/kx, dy/ky); the next layer up is at most dz above.
  const double growth = std::max(dx_ / camera_.kx, dy_ / camera_.ky) + dz_;
  return 1 - camera_.zmin / (camera_.zmin + growth);
}

double Lattice::guaranteed_zmax() const {
  return camera_.zmax - std::max(dx_ / camera_.kx, dy_ / camera_.ky);
}

}  // namespace rapteam::camera
