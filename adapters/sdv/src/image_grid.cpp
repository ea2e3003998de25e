#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <rapteam/sdv/image_grid.hpp>

namespace rapteam::sdv {

namespace {

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

void validate(const ImageGrid& grid) {
  // Checked in the sides' own terms, before anything is divided or squared.
  const auto in_range = [](double v, const char* what) {
    if (!std::isfinite(v) || v <= 0.0) {
      throw std::invalid_argument(std::string(what) + ": must be a positive finite number, not " +
                                  number_text(v));
    }
    if (v < kMinImageSide || v > kMaxImageSide) {
      throw std::invalid_argument(std::string(what) + ": " + number_text(v) +
                                  " is outside the supported image sides [1e-50, 1e50]");
    }
  };
  in_range(grid.width, "width");
  in_range(grid.height, "height");
  const auto side = [](int n, const char* what) {
    if (n < 1 || n > kMaxGridSide) {
      throw std::invalid_argument(std::string("the grid must have 1 to ") +
                                  std::to_string(kMaxGridSide) + " " + what + ", not " +
                                  std::to_string(n));
    }
  };
  side(grid.cols, "columns");
  side(grid.rows, "rows");
  if (grid.subcell < 1 || grid.subcell > kMaxSubcell) {
    throw std::invalid_argument("subcell must be 1 to " + std::to_string(kMaxSubcell) + ", not " +
                                std::to_string(grid.subcell));
  }
  if (static_cast<long long>(grid.cols) * grid.rows * grid.subcell * grid.subcell > kMaxFineBins) {
    throw std::invalid_argument("the grid is too fine: cols * rows * subcell^2 must be at most " +
                                std::to_string(kMaxFineBins));
  }
}

}  // namespace rapteam::sdv
