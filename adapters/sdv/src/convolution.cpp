#include "convolution.hpp"

#include <cstring>

namespace rapteam::sdv::detail {

namespace {

// One block of outputs as a GCC/Clang vector: the compiler lowers it to one AVX-512 register,
// two AVX2 or four SSE2 ones, whichever the clone below is built for.
using Block = double __attribute__((vector_size(kConvolutionBlock * sizeof(double))));
// Blocks are moved with memcpy (unaligned loads and stores) and never passed to or returned from
// a function, whose calling convention would depend on the instruction set.

}  // namespace

// Not under ThreadSanitizer: a clone's ifunc resolver runs while the dynamic linker relocates the
// program, before the sanitizer's runtime is up, and instrumented it crashed every tsan build.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
#define RAPTEAM_SDV_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define RAPTEAM_SDV_CLONES
#endif

RAPTEAM_SDV_CLONES
void convolve_row(double* out, int padded, const double* w, const double* g, int radius) {
  for (int i0 = 0; i0 < padded; i0 += kConvolutionBlock) {
    Block acc;
    std::memcpy(&acc, out + i0, sizeof acc);
    // w[radius + i - d] for i = i0 .. i0 + kConvolutionBlock - 1 starts at w + radius + i0 - d.
    for (int d = -radius; d <= radius; ++d) {
      Block x;
      std::memcpy(&x, w + radius + i0 - d, sizeof x);
      acc += g[d] * x;
    }
    std::memcpy(out + i0, &acc, sizeof acc);
  }
}

RAPTEAM_SDV_CLONES
void sum_rows(double* target, int n, const std::pair<double, const double*>* terms,
              std::size_t count) {
  int i0 = 0;
  for (; i0 + kConvolutionBlock <= n; i0 += kConvolutionBlock) {
    Block acc;
    std::memcpy(&acc, target + i0, sizeof acc);
    for (std::size_t t = 0; t < count; ++t) {
      Block x;
      std::memcpy(&x, terms[t].second + i0, sizeof x);
      acc += terms[t].first * x;
    }
    std::memcpy(target + i0, &acc, sizeof acc);
  }
  for (; i0 < n; ++i0) {
    double acc = target[i0];
    for (std::size_t t = 0; t < count; ++t) {
      acc += terms[t].first * terms[t].second[i0];
    }
    target[i0] = acc;
  }
}

}  // namespace rapteam::sdv::detail
