#include "binning.hpp"

#include <cstring>

namespace rapteam::sdv::detail {

namespace {

// Two points (four coordinates, x and y interleaved as in memory) per step, in GCC/Clang vector
// types that the compiler lowers to one AVX2 register or two SSE2 ones (at 512 bits GCC 12 turns
// the comparisons into scalar code). A point off
// the image (or NaN) is binned as if at the origin and only flagged; the first block with a flag
// is then re-examined point by point for the index.
using Coords = double __attribute__((vector_size(4 * sizeof(double))));
using Mask = long long __attribute__((vector_size(4 * sizeof(long long))));
using Ints = int __attribute__((vector_size(4 * sizeof(int))));
constexpr std::size_t kPointsPerStep = 2;
constexpr std::size_t kBlock = 64;  // points between two checks of the flags

bool on_image(Point p, const BinScale& s) {
  return p.x >= 0.0 && p.x <= s.width && p.y >= 0.0 && p.y <= s.height;  // NaN is not
}

template <typename Bin>
[[gnu::always_inline]] inline Bin bin_of(Point p, const BinScale& s) {
  // ImageGrid::clamp_index(u, n): u >= 0, so truncation is floor.
  const int col = static_cast<int>(p.x * s.per_unit_x);
  const int row = static_cast<int>(p.y * s.per_unit_y);
  return static_cast<Bin>((row < s.fine_rows - 1 ? row : s.fine_rows - 1) * s.fine_cols +
                          (col < s.fine_cols - 1 ? col : s.fine_cols - 1));
}

template <typename Bin>
[[gnu::always_inline]] inline std::size_t bin_points(const Point* points, std::size_t n,
                                                     const BinScale& s, Bin* bins) {
  const double sx = s.per_unit_x, sy = s.per_unit_y, w = s.width, h = s.height;
  const Coords scale = {sx, sy, sx, sy};
  const Coords high = {w, h, w, h};
  const Coords zero = {};
  const int lc = s.fine_cols - 1, lr = s.fine_rows - 1;
  const Ints last = {lc, lr, lc, lr};
  std::size_t i0 = 0;
  for (; i0 + kBlock <= n; i0 += kBlock) {
    Mask outside = {};
    for (std::size_t i = i0; i < i0 + kBlock; i += kPointsPerStep) {
      Coords v;
      std::memcpy(&v, points + i, sizeof v);
      const Mask in = (v >= zero) & (v <= high);
      outside |= ~in;
      // A coordinate off the image becomes +0.0: its bits ANDed with the all-zero mask lane.
      Mask bits;
      std::memcpy(&bits, &v, sizeof bits);
      bits &= in;
      std::memcpy(&v, &bits, sizeof v);
      Ints k = __builtin_convertvector(v * scale, Ints);
      k = k < last ? k : last;
      bins[i] = static_cast<Bin>(k[1] * s.fine_cols + k[0]);
      bins[i + 1] = static_cast<Bin>(k[3] * s.fine_cols + k[2]);
    }
    long long flag = 0;
    for (int lane = 0; lane < 4; ++lane) {
      flag |= outside[lane];
    }
    if (flag != 0) {
      for (std::size_t i = i0; i < i0 + kBlock; ++i) {
        if (!on_image(points[i], s)) {
          return i;
        }
      }
    }
  }
  for (std::size_t i = i0; i < n; ++i) {
    if (!on_image(points[i], s)) {
      return i;
    }
    bins[i] = bin_of<Bin>(points[i], s);
  }
  return n;
}

}  // namespace

// Not under ThreadSanitizer: a clone's ifunc resolver runs while the dynamic linker relocates the
// program, before the sanitizer's runtime is up, and instrumented it crashed every tsan build.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
#define RAPTEAM_SDV_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define RAPTEAM_SDV_CLONES
#endif

RAPTEAM_SDV_CLONES
std::size_t fine_bins(const Point* points, std::size_t n, const BinScale& scale,
                      std::uint16_t* bins) {
  return bin_points(points, n, scale, bins);
}

RAPTEAM_SDV_CLONES
std::size_t fine_bins(const Point* points, std::size_t n, const BinScale& scale,
                      std::uint32_t* bins) {
  return bin_points(points, n, scale, bins);
}

void count_bins(const std::uint16_t* bins, std::size_t n, std::uint32_t* histogram) {
  for (std::size_t i = 0; i < n; ++i) {
    ++histogram[bins[i]];
  }
}

}  // namespace rapteam::sdv::detail
