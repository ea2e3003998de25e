// The 2x2 covariance of a voter interest function (seeds 000 and 001: N(v, Sigma)).
#pragma once

#include <string>

namespace rapteam::sdv {

/// A symmetric 2x2 covariance matrix [[xx, xy], [xy, yy]] in squared image units.
struct Covariance {
  double xx = 1.0;
  double xy = 0.0;
  double yy = 1.0;

  /// sigma^2 * I: the isotropic interest function that voters get by default.
  static Covariance isotropic(double sigma) { return {sigma * sigma, 0.0, sigma * sigma}; }

  /// Axis-aligned (xy = 0) covariances separate into an x and a y factor, which is what makes
  /// the ensemble cheap to compute; correlated ones cost more (docs/sdv.md, "Speed").
  [[nodiscard]] bool separable() const { return xy == 0.0; }

  friend bool operator==(const Covariance&, const Covariance&) = default;
};

/// Largest standard deviation accepted, as a multiple of the larger image side: beyond it the
/// interest function is flat over the image to within rounding, and the normalisation underflows.
inline constexpr double kMaxSigmaPerImageSide = 1e6;
/// Smallest standard deviation accepted, as a multiple of the larger image side. Far below a cell
/// (all the mass in one cell), and with the image sides of ImageGrid it keeps every square the
/// analysis takes (the variance, the variance in cells) a normal double.
inline constexpr double kMinSigmaPerImageSide = 1e-50;

/// What is wrong with a standard deviation `sigma` for an image whose larger side is
/// `image_side`, in sigma's own terms (before it is squared into a variance): not positive, below
/// kMinSigmaPerImageSide or above kMaxSigmaPerImageSide times the side. Empty when it is usable.
[[nodiscard]] std::string sigma_problem(double sigma, double image_side);

/// An empty string when `c` is a usable covariance for an image whose larger side is
/// `image_side`, otherwise what is wrong with it ("sigma must be positive", ...): every entry
/// finite, xx > 0, yy > 0, positive definite (xx*yy > xy^2), standard deviations sqrt(xx) and
/// sqrt(yy) as sigma_problem() requires.
[[nodiscard]] std::string covariance_problem(const Covariance& c, double image_side);

}  // namespace rapteam::sdv
