// The inner loops of the separable convolution (Ensemble::assign), in a translation unit of their
// own: it is compiled with -ffp-contract=off and, on x86-64 with GCC, once per instruction set
// (AVX-512, AVX2, SSE2) with the widest picked at run time. Every output receives the same
// products, rounded separately and added in the same order, on every instruction set, so the
// grid is bit for bit the same whichever runs (tests/sdv/golden_analysis_test.cpp pins it).
#pragma once

#include <cstddef>
#include <utility>

namespace rapteam::sdv::detail {

/// Outputs per block: the loops below keep one block of outputs in registers.
inline constexpr int kConvolutionBlock = 8;

/// Along a row: out[i] += sum over d = -radius .. radius, ascending, of g[d] * w[radius + i - d]
/// for i in [0, padded), padded a multiple of kConvolutionBlock. `g` points at the tap of offset
/// 0; `w` holds radius values before and enough after for the whole blocks.
void convolve_row(double* out, int padded, const double* w, const double* g, int radius);

/// Across rows: target[i] += sum over the terms, in order, of coefficient * row[i], i in [0, n).
void sum_rows(double* target, int n, const std::pair<double, const double*>* terms,
              std::size_t count);

}  // namespace rapteam::sdv::detail
