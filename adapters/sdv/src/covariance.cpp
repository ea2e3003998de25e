#include <cmath>

#include <rapteam/sdv/covariance.hpp>

namespace rapteam::sdv {

std::string sigma_problem(double sigma, double image_side) {
  if (std::isnan(sigma) || sigma <= 0.0) {
    return "sigma must be positive";
  }
  // Compared as quotients, so that neither the limit nor the sigma is ever squared.
  if (!(sigma / image_side <= kMaxSigmaPerImageSide)) {
    return "sigma is too large: at most 1e6 times the larger image side";
  }
  if (!(sigma / image_side >= kMinSigmaPerImageSide)) {
    return "sigma is too small: at least 1e-50 times the larger image side";
  }
  return {};
}

std::string covariance_problem(const Covariance& c, double image_side) {
  if (!std::isfinite(c.xx) || !std::isfinite(c.xy) || !std::isfinite(c.yy)) {
    return "the covariance must be finite numbers";
  }
  if (c.xx <= 0.0 || c.yy <= 0.0) {
    return "sigma must be positive (the covariance needs positive variances)";
  }
  // xx*yy - xy^2 > 0, written so that it neither overflows nor loses the sign to rounding.
  const double rho = c.xy / (std::sqrt(c.xx) * std::sqrt(c.yy));
  if (!(std::abs(rho) < 1.0 - 1e-9)) {
    return "the covariance must be positive definite (|xy| < sqrt(xx * yy))";
  }
  for (const double sigma : {std::sqrt(c.xx), std::sqrt(c.yy)}) {
    if (std::string problem = sigma_problem(sigma, image_side); !problem.empty()) {
      return problem;
    }
  }
  return {};
}

}  // namespace rapteam::sdv
