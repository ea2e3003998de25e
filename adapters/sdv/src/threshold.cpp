#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <rapteam/sdv/threshold.hpp>

#include "cut_buffer.hpp"

namespace rapteam::sdv {

namespace {

struct Totals {
  double sum = 0.0;
  double max = 0.0;
};

// Totals the positive values (one read-only pass, so that the copy below knows its size).
Totals totals(std::span<const double> values, std::size_t& positive) {
  Totals t;
  std::size_t n = 0;
  for (const double v : values) {
    const bool p = v > 0.0;
    n += p;
    t.sum += p ? v : 0.0;
    t.max = std::max(t.max, v);
  }
  positive = n;
  return t;
}

// Copies the positive values into `out`, in order.
void copy_positive(std::span<const double> values, double* out) {
  std::size_t i = 0;
  for (const double v : values) {
    out[i] = v;
    i += v > 0.0;
  }
}

// Reorders [begin, end) so that the values passing `above` come first; returns the split and
// their sum. One pass, in place.
template <typename Above>
std::pair<double*, double> split(double* begin, double* end, Above above) {
  double sum = 0.0;
  while (begin < end) {
    if (above(*begin)) {
      sum += *begin++;
    } else {
      std::swap(*begin, *--end);
    }
  }
  return {begin, sum};
}

// The same without branches (the comparisons are unpredictable): values above z go to the front
// of `out`, the others to its back. Returns the count above and their sum.
std::pair<std::size_t, double> split_into(const double* in, std::size_t n, double z, double* out) {
  std::size_t hi = 0;
  std::size_t lo = n;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = in[i];
    const bool above = v > z;
    out[hi] = v;
    out[lo - 1] = v;
    hi += above;
    lo -= !above;
    sum += above ? v : 0.0;
  }
  return {hi, sum};
}

// Binary search of seed 000 with one refinement: only the cells strictly between the bounds can
// still change their contribution, so each step scans just those (the others are summarised by a
// running sum and count). The bracket shrinks geometrically, so the whole search costs O(m)
// rather than O(m log(1/eps)).
Threshold cap_cut(double* cells, std::size_t m, double ratio, double tolerance, Totals t) {
  const double target = ratio * t.sum;
  double lo = 0.0;
  double hi = t.max;
  double above_hi_sum = 0.0;  // sum and count of the cells known to be above hi
  double above_hi_count = 0.0;
  // Ping-pong between the two halves of the buffer: candidates in one, split into the other.
  double* const base = cells;
  double* from = base;
  double* to = base + m;
  std::size_t n = m;
  Threshold result;
  for (int iteration = 1; iteration <= 200; ++iteration) {
    const double z = 0.5 * (lo + hi);
    const auto [above_n, above_sum] = split_into(from, n, z, to);
    const auto above_count = static_cast<double>(above_n);
    const double cap = above_hi_sum + above_sum - z * (above_hi_count + above_count);
    result = {z, cap / t.sum, iteration};
    if (std::abs(cap / t.sum - ratio) <= tolerance || z <= lo || z >= hi) {
      return result;
    }
    if (cap > target) {
      lo = z;  // plane too low; the cells at or below z never contribute again
      from = to;
      n = above_n;
    } else {
      hi = z;  // plane too high; the cells above z always contribute from now on
      above_hi_sum += above_sum;
      above_hi_count += above_count;
      from = to + above_n;
      n -= above_n;
    }
    to = from >= base + m ? base : base + m;  // the other half
  }
  return result;
}

// The largest cell value z whose region {v >= z} holds at least the ratio of the total.
Threshold mass_cut(double* cells, std::size_t m, double ratio, Totals t) {
  const double target = ratio * t.sum;
  double* begin = cells;
  double* end = begin + m;
  // Cells at the maximum first: if they alone hold enough, the plane is the maximum.
  const auto [at_max_end, at_max] = split(begin, end, [&t](double v) { return v >= t.max; });
  if (at_max >= target) {
    return {t.max, at_max / t.sum, 0};
  }
  begin = at_max_end;  // [begin, end): values strictly between lo and hi
  double lo = 0.0;     // mass(lo) >= target
  double hi = t.max;   // mass(hi) < target
  double mass_hi = at_max;
  int iteration = 0;
  while (begin < end && iteration < 200) {
    ++iteration;
    const double z = 0.5 * (lo + hi);
    if (z <= lo || z >= hi) {
      break;
    }
    const auto [middle, above] = split(begin, end, [z](double v) { return v >= z; });
    if (mass_hi + above >= target) {
      lo = z;
      // Values equal to z sit at lo now: in the region, no longer between the bounds.
      end = split(begin, middle, [z](double v) { return v > z; }).first;
    } else {
      hi = z;
      mass_hi += above;
      begin = middle;
    }
  }
  // The region is every cell at or above lo; the plane is the lowest of their values.
  double level = t.max;
  double mass = 0.0;
  for (const double v : std::span<const double>(cells, m)) {
    if (v >= lo) {
      level = std::min(level, v);
      mass += v;
    }
  }
  return {level, mass / t.sum, iteration};
}

}  // namespace

namespace detail {

Threshold volume_cut(std::span<const double> values, double ratio, VolumeMeasure measure,
                     double tolerance, CutBuffer& buffer) {
  std::size_t n = 0;
  const Totals t = totals(values, n);
  if (t.sum <= 0.0) {
    return {};
  }
  // The cap cut ping-pongs between two halves; neither needs initialising (every value read was
  // written first), so the buffer is raw memory kept between calls.
  const std::size_t needed = 2 * n;
  if (buffer.capacity < needed) {
    buffer.values.reset(new double[needed]);
    buffer.capacity = needed;
  }
  copy_positive(values, buffer.values.get());
  return measure == VolumeMeasure::cap ? cap_cut(buffer.values.get(), n, ratio, tolerance, t)
                                       : mass_cut(buffer.values.get(), n, ratio, t);
}

}  // namespace detail

Threshold volume_cut(std::span<const double> values, double ratio, VolumeMeasure measure,
                     double tolerance, std::vector<double>& scratch) {
  std::size_t n = 0;
  const Totals t = totals(values, n);
  if (t.sum <= 0.0) {
    return {};
  }
  scratch.resize(2 * n);
  copy_positive(values, scratch.data());
  return measure == VolumeMeasure::cap ? cap_cut(scratch.data(), n, ratio, tolerance, t)
                                       : mass_cut(scratch.data(), n, ratio, t);
}

Threshold volume_cut(std::span<const double> values, double ratio, VolumeMeasure measure,
                     double tolerance) {
  std::vector<double> scratch;
  return volume_cut(values, ratio, measure, tolerance, scratch);
}

Threshold peak_cut(std::span<const double> values, double ratio) {
  double max = 0.0;
  for (const double v : values) {
    max = std::max(max, v);
  }
  return {ratio * max, max > 0.0 ? ratio : 0.0, 0};
}

}  // namespace rapteam::sdv
