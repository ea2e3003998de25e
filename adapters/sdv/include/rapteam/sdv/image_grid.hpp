// The voting image and the regular grid of cells laid over it (seed 000, section IV).
#pragma once

#include <cstdint>

namespace rapteam::sdv {

/// A position on the voting image, in image units (pixels for a photograph). The origin is the
/// top-left corner, x grows to the right and y grows downwards, as in the image itself.
struct Point {
  double x = 0.0;
  double y = 0.0;
};

/// The voting image (width x height image units) and the grid of cols x rows equal cells over it.
/// Cell (col, row) covers [col*cw, (col+1)*cw) x [row*ch, (row+1)*ch) with cw = width/cols and
/// ch = height/rows; the far edges x = width and y = height belong to the last column and row, so
/// every point of the closed image lies in exactly one cell.
///
/// `subcell` sets how finely a votel's position is resolved when its interest function is laid on
/// the grid: 1 (the seed's lattice algorithm) places every voter interest function at the centre
/// of the cell holding its votel; s > 1 places it at the centre of the s x s sub-cell holding it,
/// at s^2 times the cost of a full recomputation. See docs/sdv.md, "Discretisation".
struct ImageGrid {
  double width = 0.0;
  double height = 0.0;
  int cols = 160;
  int rows = 160;
  int subcell = 1;

  [[nodiscard]] double cell_width() const { return width / cols; }
  [[nodiscard]] double cell_height() const { return height / rows; }
  [[nodiscard]] double cell_area() const { return cell_width() * cell_height(); }
  [[nodiscard]] double image_area() const { return width * height; }
  [[nodiscard]] int cells() const { return cols * rows; }

  /// True when p lies on the closed image [0, width] x [0, height] (NaN is never inside).
  [[nodiscard]] bool contains(Point p) const {
    return p.x >= 0.0 && p.x <= width && p.y >= 0.0 && p.y <= height;
  }

  /// Column / row / row-major cell index holding a point of the image (precondition: contains).
  /// Derived from the fine (sub-cell) index so that cells and sub-cells never disagree.
  [[nodiscard]] int col_of(double x) const { return fine_col_of(x) / subcell; }
  [[nodiscard]] int row_of(double y) const { return fine_row_of(y) / subcell; }
  [[nodiscard]] int cell_of(Point p) const { return row_of(p.y) * cols + col_of(p.x); }

  /// Sub-cells per image unit along x / y: the one scale factor every position goes through.
  [[nodiscard]] double fine_per_unit_x() const { return (cols * subcell) / width; }
  [[nodiscard]] double fine_per_unit_y() const { return (rows * subcell) / height; }

  /// The sub-cell ("fine bin") along x / y holding a coordinate: 0 .. cols*subcell-1.
  [[nodiscard]] int fine_col_of(double x) const {
    return clamp_index(x * fine_per_unit_x(), cols * subcell);
  }
  [[nodiscard]] int fine_row_of(double y) const {
    return clamp_index(y * fine_per_unit_y(), rows * subcell);
  }

 public:
  /// floor(u) clamped to n - 1, for u >= 0: the far edge belongs to the last cell.
  static int clamp_index(double u, int n) {
    const int i = static_cast<int>(u);  // u >= 0 here, so truncation is floor
    return i < n ? i : n - 1;
  }
};

/// ImageGrid's position-to-cell mapping with its scale factors computed once, for loops over
/// many votels; gives exactly the same cells as ImageGrid::fine_col_of / cell_of.
class CellLocator {
 public:
  explicit CellLocator(const ImageGrid& grid)
      : sx_(grid.fine_per_unit_x()),
        sy_(grid.fine_per_unit_y()),
        fine_cols_(grid.cols * grid.subcell),
        fine_rows_(grid.rows * grid.subcell),
        cols_(grid.cols),
        subcell_(grid.subcell) {}
  [[nodiscard]] int fine_col(double x) const { return ImageGrid::clamp_index(x * sx_, fine_cols_); }
  [[nodiscard]] int fine_row(double y) const { return ImageGrid::clamp_index(y * sy_, fine_rows_); }
  [[nodiscard]] int fine_bin(Point p) const { return fine_row(p.y) * fine_cols_ + fine_col(p.x); }
  [[nodiscard]] int cell(Point p) const {
    // Integer division is slow enough to matter per votel; the seed's subcell 1 skips it.
    if (subcell_ == 1) {
      return fine_row(p.y) * cols_ + fine_col(p.x);
    }
    return fine_row(p.y) / subcell_ * cols_ + fine_col(p.x) / subcell_;
  }

 private:
  double sx_, sy_;
  int fine_cols_, fine_rows_, cols_, subcell_;
};

/// Largest number of cells along one side that an ImageGrid may have (memory and time bound).
inline constexpr int kMaxGridSide = 2048;
/// Smallest and largest image side (width, height) in image units: within them every length,
/// area and squared length the analysis computes (cell sizes, cell areas, variances in cells) is
/// a normal double, so that no result turns into an infinity, a NaN or a zero.
inline constexpr double kMinImageSide = 1e-50;
inline constexpr double kMaxImageSide = 1e50;
/// Largest sub-cell resolution.
inline constexpr int kMaxSubcell = 16;
/// Largest number of sub-cells, cols * rows * subcell^2 (bounds the working memory of a full
/// recomputation to about 100 MB).
inline constexpr long long kMaxFineBins = 1LL << 24;

/// Throws std::invalid_argument naming the offending field when the image or grid is unusable:
/// width and height in [kMinImageSide, kMaxImageSide], cols and rows in [1, kMaxGridSide], subcell
/// in [1, kMaxSubcell], at most kMaxFineBins sub-cells.
void validate(const ImageGrid& grid);

}  // namespace rapteam::sdv
