#include "kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "normal_mass.hpp"

namespace rapteam::sdv::detail {

namespace {

// Cells a kernel must reach along one axis: its support box, but never further than the grid.
int support_radius(double sigma_cells, double support_sigmas, int cells) {
  const double r = std::ceil(support_sigmas * sigma_cells);
  return r >= cells - 1 ? cells - 1 : static_cast<int>(r);
}

// Cell masses of N(m, s^2) (cell units, cell k = [k, k+1)) for k = -radius .. radius.
void axis_profile(double m, double s, int radius, double* out) {
  for (int k = -radius; k <= radius; ++k) {
    out[k + radius] = normal_mass((k - m) / s, (k + 1 - m) / s);
  }
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton's method on the Legendre polynomial).
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      // p1 = P_n(x), p0 = P_{n-1}(x).
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-15) {
        break;
      }
    }
    nodes[i] = -x;
    nodes[n - 1 - i] = x;
    weights[i] = weights[n - 1 - i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
}

// The support radii (cells along x and y) of a covariance's kernel: the constructor's formula.
struct Radii {
  int x, y;
};

Radii radii_of(const ImageGrid& grid, const Covariance& covariance, const KernelOptions& options) {
  const double cw = grid.cell_width();
  const double ch = grid.cell_height();
  return {support_radius(std::sqrt(covariance.xx / (cw * cw)), options.support_sigmas, grid.cols),
          support_radius(std::sqrt(covariance.yy / (ch * ch)), options.support_sigmas, grid.rows)};
}

}  // namespace

std::size_t kernel_table_bytes(const ImageGrid& grid, const Covariance& covariance,
                               const KernelOptions& options) {
  const Radii r = radii_of(grid, covariance, options);
  const auto s = static_cast<std::size_t>(grid.subcell);
  const auto w = static_cast<std::size_t>(2 * r.x + 1);
  const auto h = static_cast<std::size_t>(2 * r.y + 1);
  if (covariance.separable()) {
    return s * (w + h + (w + 1) + (h + 1)) * sizeof(double);
  }
  return s * s * (w * h + (w + 1) * (h + 1)) * sizeof(double);
}

std::string kernel_problem(const ImageGrid& grid, const Covariance& covariance,
                           const KernelOptions& options) {
  if (covariance.separable()) {
    return {};
  }
  const Radii r = radii_of(grid, covariance, options);
  if (static_cast<double>(grid.subcell) * grid.subcell * (2 * r.x + 1) * (2 * r.y + 1) >
      static_cast<double>(kMaxCorrelatedPatchCells)) {
    return "this correlated covariance spans too many cells of the grid (at most " +
           std::to_string(kMaxCorrelatedPatchCells) +
           " in its patches); use a coarser grid, a smaller subcell or a smaller covariance";
  }
  return {};
}

Kernel::Kernel(const ImageGrid& grid, const Covariance& covariance, const KernelOptions& options)
    : covariance_(covariance),
      separable_(covariance.separable()),
      cols_(grid.cols),
      rows_(grid.rows),
      subcell_(grid.subcell) {
  // Everything below is in cell units: the mean of phase p sits at (p + 0.5) / subcell within
  // its cell, and cell k spans [k, k + 1).
  const double cw = grid.cell_width();
  const double ch = grid.cell_height();
  const double sxx = covariance.xx / (cw * cw);
  const double syy = covariance.yy / (ch * ch);
  const double sxy = covariance.xy / (cw * ch);
  const double sx = std::sqrt(sxx);
  const double sy = std::sqrt(syy);
  rx_ = support_radius(sx, options.support_sigmas, cols_);
  ry_ = support_radius(sy, options.support_sigmas, rows_);
  const int s = subcell_;

  if (separable_) {
    gx_.resize(static_cast<std::size_t>(s) * width());
    gy_.resize(static_cast<std::size_t>(s) * height());
    for (int phase = 0; phase < s; ++phase) {
      const double m = (phase + 0.5) / s;
      axis_profile(m, sx, rx_, &gx_[phase * width()]);
      axis_profile(m, sy, ry_, &gy_[phase * height()]);
    }
    // Prefix sums of each phase's profile give the mass inside the image of any fine bin in O(1).
    const auto prefixes = [s](const std::vector<double>& g, int radius, std::vector<double>& out) {
      const int w = 2 * radius + 1;
      out.assign(static_cast<std::size_t>(s) * (w + 1), 0.0);
      for (int phase = 0; phase < s; ++phase) {
        for (int k = 0; k < w; ++k) {
          out[phase * (w + 1) + k + 1] = out[phase * (w + 1) + k] + g[phase * w + k];
        }
      }
    };
    prefixes(gx_, rx_, prefix_x_);
    prefixes(gy_, ry_, prefix_y_);
    return;
  }

  // Correlated: one patch per pair of phases. Its size is bounded so that a very wide correlated
  // shape on a fine grid is a clear error rather than gigabytes of erf evaluations.
  if (const std::string problem = kernel_problem(grid, covariance, options); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  // Integrate over y with composite Gauss-Legendre, x | y exactly with erf.
  const double cond_mean_slope = sxy / syy;  // E[x | y] = mx + slope (y - my)
  const double cond_sd = std::sqrt((sxx * syy - sxy * sxy) / syy);  // sd(x | y)
  std::vector<double> nodes;
  std::vector<double> weights;
  gauss_legendre(std::max(1, options.quadrature_points), nodes, weights);
  const int w = width();
  const int h = height();
  g2_.assign(static_cast<std::size_t>(s) * s * w * h, 0.0);
  sat_.assign(static_cast<std::size_t>(s) * s * (w + 1) * (h + 1), 0.0);
  const double reach = options.support_sigmas * sy;
  for (int py = 0; py < s; ++py) {
    const double my = (py + 0.5) / s;
    for (int px = 0; px < s; ++px) {
      const double mx = (px + 0.5) / s;
      double* out = &g2_[(py * s + px) * w * h];
      for (int ky = -ry_; ky <= ry_; ++ky) {
        // Only the part of the row within the support band matters; split it into pieces no
        // longer than half a standard deviation so that narrow normals are integrated well.
        const double y0 = std::max<double>(ky, my - reach);
        const double y1 = std::min<double>(ky + 1, my + reach);
        if (y1 <= y0) {
          continue;
        }
        const int pieces = std::clamp(static_cast<int>(std::ceil((y1 - y0) / (0.5 * sy))), 1, 64);
        const double piece = (y1 - y0) / pieces;
        for (int q = 0; q < pieces; ++q) {
          const double a = y0 + q * piece;
          for (std::size_t node = 0; node < nodes.size(); ++node) {
            const double y = a + 0.5 * piece * (nodes[node] + 1.0);
            const double zy = (y - my) / sy;
            const double density_y =
                std::exp(-0.5 * zy * zy) / (sy * std::sqrt(2.0 * std::numbers::pi));
            const double wy = 0.5 * piece * weights[node] * density_y;
            const double cx = mx + cond_mean_slope * (y - my);
            for (int kx = -rx_; kx <= rx_; ++kx) {
              out[(ky + ry_) * w + kx + rx_] +=
                  wy * normal_mass((kx - cx) / cond_sd, (kx + 1 - cx) / cond_sd);
            }
          }
        }
      }
      double* table = &sat_[(py * s + px) * (w + 1) * (h + 1)];
      for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w; ++c) {
          table[(r + 1) * (w + 1) + c + 1] = out[r * w + c] + table[r * (w + 1) + c + 1] +
                                             table[(r + 1) * (w + 1) + c] - table[r * (w + 1) + c];
        }
      }
    }
  }
}

double Kernel::patch_sum(int phase_x, int phase_y, int k0x, int k1x, int k0y, int k1y) const {
  const int w = width();
  const double* table = &sat_[(phase_y * subcell_ + phase_x) * (w + 1) * (height() + 1)];
  const int c0 = k0x + rx_;
  const int c1 = k1x + rx_ + 1;
  const int r0 = k0y + ry_;
  const int r1 = k1y + ry_ + 1;
  return table[r1 * (w + 1) + c1] - table[r0 * (w + 1) + c1] - table[r1 * (w + 1) + c0] +
         table[r0 * (w + 1) + c0];
}

double Kernel::inv_axis_norm(const std::vector<double>& prefix, int radius, int cells,
                             int fine) const {
  const int cell = fine / subcell_;
  const double* p = &prefix[(fine % subcell_) * (2 * radius + 2)];
  const int k0 = std::max(-radius, -cell);
  const int k1 = std::min(radius, cells - 1 - cell);
  return 1.0 / (p[k1 + radius + 1] - p[k0 + radius]);
}

double Kernel::inv_norm(int fine_col, int fine_row) const {
  if (separable_) {
    return inv_norm_x(fine_col) * inv_norm_y(fine_row);
  }
  const int p = fine_col / subcell_;
  const int q = fine_row / subcell_;
  return 1.0 / patch_sum(fine_col % subcell_, fine_row % subcell_, std::max(-rx_, -p),
                         std::min(rx_, cols_ - 1 - p), std::max(-ry_, -q),
                         std::min(ry_, rows_ - 1 - q));
}

void Kernel::splat(double* cells, int fine_col, int fine_row, double scale) const {
  const int p = fine_col / subcell_;
  const int q = fine_row / subcell_;
  const int k0x = std::max(-rx_, -p);
  const int k1x = std::min(rx_, cols_ - 1 - p);
  const int k0y = std::max(-ry_, -q);
  const int k1y = std::min(ry_, rows_ - 1 - q);
  if (separable_) {
    const double* gx = profile_x(fine_col % subcell_) + rx_;
    const double* gy = profile_y(fine_row % subcell_) + ry_;
    for (int ky = k0y; ky <= k1y; ++ky) {
      const double coef = scale * gy[ky];
      double* row = cells + static_cast<std::ptrdiff_t>(q + ky) * cols_ + p;
      Eigen::Map<Eigen::ArrayXd>(row + k0x, k1x - k0x + 1) +=
          coef * Eigen::Map<const Eigen::ArrayXd>(gx + k0x, k1x - k0x + 1);
    }
    return;
  }
  const int w = width();
  const double* g = patch(fine_col % subcell_, fine_row % subcell_);
  for (int ky = k0y; ky <= k1y; ++ky) {
    const double* src = g + (ky + ry_) * w + rx_;
    double* row = cells + static_cast<std::ptrdiff_t>(q + ky) * cols_ + p;
    Eigen::Map<Eigen::ArrayXd>(row + k0x, k1x - k0x + 1) +=
        scale * Eigen::Map<const Eigen::ArrayXd>(src + k0x, k1x - k0x + 1);
  }
}

}  // namespace rapteam::sdv::detail
