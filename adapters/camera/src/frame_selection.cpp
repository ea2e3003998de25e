// Algorithms 1 and 2 of seed 002 over the lattice of lattice.cpp, with whole-layer evaluation
// (layer_raster.hpp) and the pruning of pruner.hpp.
//
// Threads: the expensive part of a layer is rasterizing the requests; scanning its frames (the
// update of the chosen frame and the test of Corollary 1) is cheap but must go layer after layer,
// top down, because each layer's pruning depends on the layers above. So with T threads, thread i
// takes layers top - i, top - i - T, ...: it rasterizes its layer while the others rasterize
// theirs, then waits for the layer above to be scanned and scans its own. A layer's rasterization
// cannot wait for the layer just above (that would serialize everything), so it covers a
// prediction made when the thread's previous layer was scanned, which holds every frame the layer
// can turn out to need (see LayerScan::predict).
#include <algorithm>
#include <atomic>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include <rapteam/camera/frame_selection.hpp>

#include "layer_raster.hpp"
#include "node_mask.hpp"
#include "prepared_requests.hpp"
#include "pruner.hpp"
#include "worker_pool.hpp"

namespace rapteam::camera {

namespace {

unsigned thread_count(unsigned requested) {
  if (requested > kMaxSearchThreads) {
    throw InputError("threads: at most " + std::to_string(kMaxSearchThreads) + ", got " +
                     std::to_string(requested));
  }
  if (requested > 0) {
    return requested;
  }
  return std::clamp(std::thread::hardware_concurrency(), 1U, kMaxSearchThreads);
}

// An upper bound, with a wide margin, on the rounding error of one computed s(c). The raster sums
// signed edge contributions along rows and columns of the corner grid, so its error grows with
// the grid's length and with each request's weight times the extent its edges' cover is carried
// over. The search treats values within this of each other as equal, and prunes only frames that
// fail eq. (20) by more than it, so rounding can never make it skip a frame it should not.
double rounding_tolerance(const detail::PreparedRequests& r, const Lattice& lattice) {
  const Camera& c = lattice.camera();
  const double extent_x = c.w + c.kx * c.zmax;
  const double extent_y = c.h + c.ky * c.zmax;
  const double lines = 2.0 * static_cast<double>(lattice.xs().size() + lattice.ys().size());
  double sum = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Box& b = r.bounds[i];
    sum += (b.height() * (extent_x + b.width()) + b.width() * (extent_y + b.height())) *
           r.inverse_area[i];
  }
  return 64 * DBL_EPSILON * (lines * static_cast<double>(r.size()) + sum);
}

// The lattice columns (x indices) and rows (y indices) holding frames to evaluate, ascending.
struct Support {
  std::vector<std::uint32_t> ps, qs;

  bool empty() const { return ps.empty(); }
  bool covers(const Support& other) const {
    return std::includes(ps.begin(), ps.end(), other.ps.begin(), other.ps.end()) &&
           std::includes(qs.begin(), qs.end(), other.qs.begin(), other.qs.end());
  }
  static Support all(std::size_t nx, std::size_t ny) {
    Support s;
    for (std::size_t p = 0; p < nx; ++p) {
      s.ps.push_back(static_cast<std::uint32_t>(p));
    }
    for (std::size_t q = 0; q < ny; ++q) {
      s.qs.push_back(static_cast<std::uint32_t>(q));
    }
    return s;
  }
  static Support of(const detail::NodeMask& mask, std::vector<std::uint64_t>& any_row) {
    Support s;
    any_row.assign(mask.words(), 0);
    for (std::size_t p = 0; p < mask.rows(); ++p) {
      if (mask.row_empty(p)) {
        continue;
      }
      s.ps.push_back(static_cast<std::uint32_t>(p));
      const std::uint64_t* row = mask.row(p);
      for (std::size_t w = 0; w < mask.words(); ++w) {
        any_row[w] |= row[w];
      }
    }
    for_each_bit(any_row.data(), any_row.size(),
                 [&](std::size_t q) { s.qs.push_back(static_cast<std::uint32_t>(q)); });
    return s;
  }

  template <typename Fn>
  static void for_each_bit(const std::uint64_t* words, std::size_t count, Fn fn) {
    for (std::size_t w = 0; w < count; ++w) {
      for (std::uint64_t bits = words[w]; bits != 0; bits &= bits - 1) {
        fn(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
      }
    }
  }
};

// The state of one search that the layer scans share. Scans run one at a time in descending layer
// order (the threads hand over through an atomic), so none of this needs a lock.
//
// Two rules decide which frames of a layer Algorithm 2 evaluates, both from Lemma 1 (if frame a
// lies inside frame b then s(a) z_a <= s(b) z_b):
//  * Corollary 1 (eq. 20): a frame b with s(b) < s(best) zmin / z_b contains no frame that beats
//    the best, at any size; the lattice frames inside b (eq. 21) are skipped in every lower layer.
//  * Pruning::containment_bounds adds the bound itself: the frame directly below an evaluated
//    frame b, at size z, has s <= s(b) z_b / z, so it is skipped while that is below the best.
//    Near the top of the lattice this is far sharper than Corollary 1's worst case zmin / z_b.
// Either way a skipped frame cannot beat the best frame found, so the search still returns the
// lattice optimum, and the frame Algorithm 1 returns.
class LayerScan {
 public:
  LayerScan(const Lattice& lattice, const SearchOptions& options, double eta, double known)
      : lattice_(lattice),
        eta_(eta),
        bnb_(options.algorithm == Algorithm::branch_and_bound),
        bounded_(bnb_ && options.pruning == Pruning::containment_bounds),
        pruner_(lattice, options.pruning == Pruning::paper_lemma3_unsound
                             ? Pruning::paper_lemma3_unsound
                             : Pruning::contained_frames),
        candidates_(lattice.xs().size(), lattice.ys().size()),
        active_(lattice.xs().size(), lattice.ys().size()),
        failing_(lattice.xs().size(), lattice.ys().size()),
        best_(known),
        chosen_t_(lattice.zs().size() - 1) {
    candidates_.fill();  // before the first begin_layer, for predict (nothing is ruled out yet)
    if (bounded_) {
      bound_.assign(lattice.xs().size() * lattice.ys().size(),
                    std::numeric_limits<double>::infinity());
      word_max_.assign(lattice.xs().size() * active_.words(),
                       std::numeric_limits<double>::infinity());
    }
  }

  /// Marks the frames of layer t to evaluate and returns where they are (empty if none).
  /// Afterwards candidates_any() says whether any layer below can have frames to evaluate.
  Support begin_layer(std::size_t t) {
    const std::size_t nx = lattice_.xs().size();
    const detail::NodeMask* deleted = bnb_ ? &pruner_.deleted_at(t) : nullptr;
    candidates_any_ = false;
    for (std::size_t p = 0; p < nx; ++p) {
      std::uint64_t* row = candidates_.row(p);
      for (std::size_t w = 0; w < candidates_.words(); ++w) {
        row[w] = deleted ? ~deleted->row(p)[w] : ~std::uint64_t{0};
      }
      row[candidates_.words() - 1] &= candidates_.last_word_mask();
      candidates_any_ = candidates_any_ || !candidates_.row_empty(p);
    }
    count_ = select_active(t, active_);
    return Support::of(active_, scratch_);
  }

  /// False when Corollary 1 has ruled out every frame of the last layer begun, hence of every
  /// layer below it (a frame below a skipped frame lies inside it).
  bool candidates_any() const { return candidates_any_; }

  /// During the scan of a layer: where the frames of a lower layer t to evaluate can be. The
  /// candidates can only shrink layer by layer, bounds only fall and the best only rises as more
  /// layers are scanned, so what is active at t's size now includes what will be.
  Support predict(std::size_t t, detail::NodeMask& mask) {
    (void)select_active(t, mask);
    return Support::of(mask, scratch_);
  }

  const detail::NodeMask& active_mask() const { return active_; }

  bool active(std::size_t p, std::size_t q) const { return active_.test(p, q); }

  /// Takes the values of the frames begin_layer(t) marked: updates the chosen frame and, for
  /// Algorithm 2, the bounds and the frames that fail eq. (20).
  template <typename Value>
  void finish_layer(std::size_t t, Value value) {
    const std::size_t nx = lattice_.xs().size(), ny = lattice_.ys().size();
    const double z = lattice_.zs()[t];
    values_.resize(nx * ny);
    // Algorithm 2's update, in lexicographic order: a frame replaces the chosen one only when it
    // is better by more than the rounding tolerance, so ties go to the first frame found.
    for (std::size_t p = 0; p < nx; ++p) {
      Support::for_each_bit(active_.row(p), active_.words(), [&](std::size_t q) {
        const double v = value(p, q);
        values_[p * ny + q] = v;
        best_ = std::max(best_, v);
        if (v > chain_ + eta_) {
          chain_ = v;
          chosen_p_ = p;
          chosen_q_ = q;
          chosen_t_ = t;
        }
        if (bounded_) {
          // An upper bound on s z of every frame in this column below, rounding included.
          bound_[p * ny + q] = std::min(bound_[p * ny + q], (v + eta_) * z);
        }
      });
    }
    evaluated_ += count_;
    ++layers_evaluated_;
    if (!bnb_) {
      return;
    }
    // Corollary 1: a frame with s(c) < s(best) zmin / z contains no optimal frame (nor the
    // lattice optimum), so neither does any frame inside it. The value of any frame found so far
    // may serve as s(best); the largest, this layer's included, prunes most. The rounding
    // tolerance is applied on the side of not pruning.
    const double threshold = (best_ - eta_) * lattice_.camera().zmin / z - eta_;
    failing_.clear();
    std::size_t f0 = 1, f1 = 0;
    for (std::size_t p = 0; p < nx; ++p) {
      bool any = false;
      Support::for_each_bit(active_.row(p), active_.words(), [&](std::size_t q) {
        if (values_[p * ny + q] < threshold) {
          failing_.set(p, q);
          any = true;
        }
      });
      if (any) {
        f0 = f0 > f1 ? p : f0;
        f1 = p;
      }
    }
    pruner_.add_failures(t, failing_, f0, f1);
  }

  /// Layer t had nothing to evaluate.
  void skip_layer(std::size_t t) {
    if (bnb_) {
      failing_.clear();
      pruner_.add_failures(t, failing_, 1, 0);
    }
  }

  /// Lemma 1 from a frame b, evaluated outside the search, that contains every frame of column
  /// (p, q): `b` >= s(b) z_b, rounding included.
  void bound_column(std::size_t p, std::size_t q, double b) {
    if (bounded_) {
      double& entry = bound_[p * lattice_.ys().size() + q];
      entry = std::min(entry, b);
    }
  }

  Frame chosen() const {
    return Frame{lattice_.xs()[chosen_p_], lattice_.ys()[chosen_q_], lattice_.zs()[chosen_t_]};
  }
  std::uint64_t evaluated() const { return evaluated_; }
  std::uint64_t layers_evaluated() const { return layers_evaluated_; }

 private:
  // mask = the candidates whose containment bound at layer t's size can still beat the best;
  // returns how many.
  std::size_t select_active(std::size_t t, detail::NodeMask& mask) const {
    const std::size_t nx = lattice_.xs().size(), ny = lattice_.ys().size();
    const double floor = (best_ - eta_) * lattice_.zs()[t];  // a bound below this cannot win
    std::size_t count = 0;
    for (std::size_t p = 0; p < nx; ++p) {
      std::uint64_t* row = mask.row(p);
      const std::uint64_t* from = candidates_.row(p);
      if (bounded_) {
        // A word of comparisons at a time, without branches: most candidates are tested. A
        // word whose largest bound (as of its last test; bounds only fall, so it stays an upper
        // bound) is below the floor is skipped whole: most words, above the optimum's size.
        const double* b = &bound_[p * ny];
        double* top = &word_max_[p * mask.words()];
        for (std::size_t w = 0; w < mask.words(); ++w) {
          const std::uint64_t bits = from[w];
          std::uint64_t keep = 0;
          if (bits != 0 && !(top[w] < floor)) {
            const std::size_t base = w * 64;
            const std::size_t n = std::min<std::size_t>(64, ny - base);
            double largest = -std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < n; ++j) {
              keep |= static_cast<std::uint64_t>(!(b[base + j] < floor)) << j;
              largest = std::max(largest, b[base + j]);
            }
            top[w] = largest;
          }
          row[w] = bits & keep;
        }
      } else {
        std::copy(from, from + mask.words(), row);
      }
      count += mask.count_row(p);
    }
    return count;
  }

  const Lattice& lattice_;
  double eta_;
  bool bnb_;
  bool bounded_;
  detail::Pruner pruner_;
  detail::NodeMask candidates_;  // not inside a frame that failed eq. (20)
  detail::NodeMask active_;      // candidates the containment bounds do not rule out
  detail::NodeMask failing_;
  bool candidates_any_ = true;
  std::vector<std::uint64_t> scratch_;
  std::vector<double> bound_;             // per column: upper bound on s z of the frames below
  mutable std::vector<double> word_max_;  // per 64 columns: an upper bound on their bound_
  std::vector<double> values_;
  std::size_t count_ = 0;
  double best_;                                              // largest s known
  double chain_ = -std::numeric_limits<double>::infinity();  // s of the frame chosen so far
  std::size_t chosen_p_ = 0, chosen_q_ = 0, chosen_t_;
  std::uint64_t evaluated_ = 0, layers_evaluated_ = 0;
};

// Prefix counts of a mask: "is any frame centred in this index box marked?" in O(1). Only the
// support's rows and columns can hold marked frames, so the counts are kept over those alone
// (a few times fewer than the lattice's once Algorithm 2 has narrowed a layer down), with a map
// from lattice index to the number of support lines below it.
class MaskCounts {
 public:
  void build(const detail::NodeMask& mask, const Support& support) {
    nx_ = support.ps.size();
    ny_ = support.qs.size();
    index_map(support.ps, mask.rows(), below_p_);
    index_map(support.qs, mask.columns(), below_q_);
    const std::size_t w = ny_ + 1;
    // Every entry is written below (row 0 and column 0 are the zero border), so no zero-fill.
    counts_.resize((nx_ + 1) * w);
    std::fill(counts_.begin(), counts_.begin() + static_cast<std::ptrdiff_t>(w), 0);
    for (std::size_t i = 0; i < nx_; ++i) {
      const std::uint32_t* above = &counts_[i * w];
      std::uint32_t* here = &counts_[(i + 1) * w];
      here[0] = 0;
      const std::uint64_t* bits = mask.row(support.ps[i]);
      std::uint32_t row = 0;
      for (std::size_t j = 0; j < ny_; ++j) {
        const std::uint32_t q = support.qs[j];
        row += static_cast<std::uint32_t>((bits[q / 64] >> (q % 64)) & 1U);
        here[j + 1] = above[j + 1] + row;
      }
    }
  }
  /// Any marked frame with p in [p0, p1) and q in [q0, q1) (lattice indices)?
  bool any(std::size_t p0, std::size_t p1, std::size_t q0, std::size_t q1) const {
    const std::size_t i0 = below_p_[p0], i1 = below_p_[p1];
    const std::size_t j0 = below_q_[q0], j1 = below_q_[q1];
    if (i0 >= i1 || j0 >= j1) {
      return false;
    }
    const std::size_t w = ny_ + 1;
    return counts_[i1 * w + j1] - counts_[i0 * w + j1] - counts_[i1 * w + j0] +
               counts_[i0 * w + j0] >
           0;
  }

 private:
  // below[i] = how many of `lines` (ascending) are < i, for i in [0, count].
  static void index_map(const std::vector<std::uint32_t>& lines, std::size_t count,
                        std::vector<std::uint32_t>& below) {
    below.resize(count + 1);
    std::size_t k = 0;
    for (std::size_t i = 0; i <= count; ++i) {
      while (k < lines.size() && lines[k] < i) {
        ++k;
      }
      below[i] = static_cast<std::uint32_t>(k);
    }
  }

  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> below_p_, below_q_;
  std::vector<std::uint32_t> counts_;
};

// Rasterizes layer t for the frames marked in `frames`, whose centres lie in `support` (see
// layer_raster.hpp). A request that meets none of those frames cannot change their values, so it
// is left out even when it lies inside the grid: most of them, once Algorithm 2 has narrowed the
// layer down to a few clusters.
// `z` is the frame size, normally lattice.zs()[t]; any size > 0 will do (see above_bounds).
void raster_frames(const Lattice& lattice, const detail::PreparedRequests& requests,
                   const detail::NodeMask& frames, const Support& support, double z,
                   detail::LayerRaster& raster, MaskCounts& counts) {
  const Camera& camera = lattice.camera();
  const double half_w = camera.kx * z / 2, half_h = camera.ky * z / 2;
  raster.reset(lattice.xs(), support.ps, lattice.ys(), support.qs, half_w, half_h);
  raster.clear();
  counts.build(frames, support);
  const auto& xs = lattice.xs();
  const auto& ys = lattice.ys();
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const Box& b = requests.bounds[i];
    // Frames meeting the request's bounding box have centres within half a frame of it.
    const auto p0 = static_cast<std::size_t>(
        std::lower_bound(xs.begin(), xs.end(), b.xmin - half_w) - xs.begin());
    const auto p1 = static_cast<std::size_t>(
        std::upper_bound(xs.begin(), xs.end(), b.xmax + half_w) - xs.begin());
    const auto q0 = static_cast<std::size_t>(
        std::lower_bound(ys.begin(), ys.end(), b.ymin - half_h) - ys.begin());
    const auto q1 = static_cast<std::size_t>(
        std::upper_bound(ys.begin(), ys.end(), b.ymax + half_h) - ys.begin());
    if (counts.any(p0, p1, q0, q1)) {
      raster.add_request(requests, i, std::min(requests.z[i] / z, 1.0) * requests.inverse_area[i]);
    }
  }
  raster.integrate();
}

void raster_layer(const Lattice& lattice, const detail::PreparedRequests& requests,
                  const detail::NodeMask& frames, const Support& support, std::size_t t,
                  detail::LayerRaster& raster, MaskCounts& counts) {
  raster_frames(lattice, requests, frames, support, lattice.zs()[t], raster, counts);
}

// Rough cost of rasterizing every layer, in cell visits, to decide whether threads pay.
double raster_work(const Lattice& lattice, const detail::PreparedRequests& requests) {
  const double cells = 4.0 * static_cast<double>(lattice.points_per_layer());
  const double cell = std::max(lattice.nominal_d() / 2, 1e-300);
  double crossings = 0;
  for (double perimeter : requests.perimeter) {
    crossings += 2 * perimeter / cell;
  }
  return (cells + crossings) * static_cast<double>(lattice.zs().size());
}

// The up-front bound on a search's work (LatticeLimits::max_raster_work): a request with a long
// boundary on a fine lattice (a comb of many teeth) costs layers x boundary length however few
// its vertices are. Names the request with the longest boundary, the usual culprit.
void check_raster_work(const Lattice& lattice, const detail::PreparedRequests& requests,
                       const LatticeLimits& limits) {
  const double work = raster_work(lattice, requests);
  if (work <= static_cast<double>(limits.max_raster_work)) {
    return;
  }
  const auto longest = static_cast<std::size_t>(
      std::max_element(requests.perimeter.begin(), requests.perimeter.end()) -
      requests.perimeter.begin());
  throw InputError(fmt::format(
      "the search would take about {:.3g} cell visits (the requests' boundaries, {:.6g} long in "
      "all, rasterized on each of {} zoom layers with cells of {:.6g}), more than the limit of "
      "{}; requests[{}] has the longest boundary ({:.6g}). Use simpler or fewer polygons, a "
      "larger epsilon or zmin, or a smaller zoom range",
      work, std::accumulate(requests.perimeter.begin(), requests.perimeter.end(), 0.0),
      lattice.zs().size(), lattice.nominal_d() / 2, limits.max_raster_work, longest,
      requests.perimeter[longest]));
}

constexpr std::ptrdiff_t kStopped = std::numeric_limits<std::ptrdiff_t>::min();

}  // namespace

namespace {

// FrameSelector's buffers and threads, kept between searches.
struct SearchSpace {
  explicit SearchSpace(unsigned threads)
      : pool(threads), rasters(threads), counts(threads), predicted(threads) {}

  detail::WorkerPool pool;
  // One of each per thread.
  std::vector<detail::LayerRaster> rasters;
  std::vector<MaskCounts> counts;
  std::vector<detail::NodeMask> predicted;
  std::vector<double> values;  // Evaluation::clip: s of the current layer
  detail::NodeMask seed_mask;  // coarse_start: the fine frames around the coarse answer
};

// What one search over one lattice found (before the exact s of the answer is computed).
struct Outcome {
  Frame frame;
  std::uint64_t evaluated = 0, layers_evaluated = 0;
  std::uint64_t coarse_evaluated = 0;  // by coarse_start, on coarser lattices and around
};

// SearchOptions::coarse_start: the coarser lattice's bound, epsilon times this (so about 4^3 =
// 64 times fewer frames), and the smallest lattice worth starting that way. Below it a search is
// cheap enough that the coarse search would cost more than it saves.
constexpr double kCoarseFactor = 4;
constexpr double kLargestCoarseEpsilon = 0.5;
constexpr std::uint64_t kSmallestCoarseStarted = 1U << 17;

bool starts_coarse(const SearchOptions& o, const Lattice& lattice) {
  return o.coarse_start && o.algorithm == Algorithm::branch_and_bound &&
         o.evaluation == Evaluation::raster && o.pruning == Pruning::containment_bounds &&
         lattice.size() >= kSmallestCoarseStarted &&
         kCoarseFactor * o.epsilon <= kLargestCoarseEpsilon;
}

Outcome search(const Problem& problem, const Lattice& lattice,
               const detail::PreparedRequests& requests, const SearchOptions& options,
               SearchSpace& ws, double known);

// SearchOptions::coarse_start. Algorithm 2's pruning compares with the best value found so far,
// and from no value at all it climbs to the optimum only layer by layer, evaluating many frames
// that a good value would have ruled out. A search of a lattice kCoarseFactor times coarser finds
// a frame close to the optimum at a small fraction of the cost; the lattice frames of this
// (fine) lattice around it (the nearest centre and its eight neighbours, in the layers just above
// and below its size) are evaluated the way the search evaluates frames, and the best of them,
// less the rounding tolerance, is returned. It is the value of a frame of this lattice (rounded
// down), so it is at most the lattice optimum: starting from it the search still never skips the
// lattice optimum and returns the frame it would return without it.
double coarse_start(const Problem& problem, const Lattice& lattice,
                    const detail::PreparedRequests& requests, const SearchOptions& options,
                    SearchSpace& ws, double eta, std::uint64_t& evaluated) {
  SearchOptions coarse_options = options;
  coarse_options.epsilon = kCoarseFactor * options.epsilon;
  coarse_options.hint.reset();
  const Lattice coarse = Lattice::for_bound(problem.camera, coarse_options.epsilon, options.limits);
  const Outcome found = search(problem, coarse, requests, coarse_options, ws,
                               -std::numeric_limits<double>::infinity());
  evaluated += found.evaluated + found.coarse_evaluated;

  auto nearest = [](const std::vector<double>& v, double x) {
    const auto it = std::lower_bound(v.begin(), v.end(), x);
    if (it == v.end()) {
      return v.size() - 1;
    }
    const auto i = static_cast<std::size_t>(it - v.begin());
    return i > 0 && x - v[i - 1] < *it - x ? i - 1 : i;
  };
  const auto& xs = lattice.xs();
  const auto& ys = lattice.ys();
  const auto& zs = lattice.zs();
  const std::size_t pc = nearest(xs, found.frame.x), qc = nearest(ys, found.frame.y);
  const std::size_t tc = nearest(zs, found.frame.z);
  Support support;
  for (std::size_t p = pc > 0 ? pc - 1 : 0; p <= std::min(pc + 1, xs.size() - 1); ++p) {
    support.ps.push_back(static_cast<std::uint32_t>(p));
  }
  for (std::size_t q = qc > 0 ? qc - 1 : 0; q <= std::min(qc + 1, ys.size() - 1); ++q) {
    support.qs.push_back(static_cast<std::uint32_t>(q));
  }
  detail::NodeMask& mask = ws.seed_mask;
  mask = detail::NodeMask(xs.size(), ys.size());
  for (const std::uint32_t p : support.ps) {
    for (const std::uint32_t q : support.qs) {
      mask.set(p, q);
    }
  }
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t t = tc > 0 ? tc - 1 : 0; t <= std::min(tc + 1, zs.size() - 1); ++t) {
    raster_layer(lattice, requests, mask, support, t, ws.rasters[0], ws.counts[0]);
    for (const std::uint32_t p : support.ps) {
      for (const std::uint32_t q : support.qs) {
        best = std::max(best, ws.rasters[0].value(p, q));
        ++evaluated;
      }
    }
  }
  return best - eta;
}

// Relative size of the frames of above_bounds over zmax.
constexpr double kAboveGrowth = 0.03;

// SearchOptions::coarse_start, second part. The top layer has no frame above it, so the
// containment bounds cannot skip any of its frames, and it is the most expensive layer (the
// whole lattice, the largest grid). But Lemma 1 (s(a) z_a <= s(b) z_b for a inside b) needs no
// camera: b may be larger than zmax. Frames of size zv = zmax (1 + kAboveGrowth) centred on
// every (2 rx + 1)-th lattice column contain every frame of the (2 rx + 1) x (2 ry + 1) columns
// around them, at every size; evaluating those few thousand frames bounds every column, so that
// with the coarse start's value most of the top layers are skipped. The values get twice the
// rounding tolerance (the frames are a little larger than those eta was computed for).
void above_bounds(const Lattice& lattice, const detail::PreparedRequests& requests, SearchSpace& ws,
                  double eta, LayerScan& scan, std::uint64_t& evaluated) {
  const Camera& camera = lattice.camera();
  const double zv = camera.zmax * (1 + kAboveGrowth);
  const std::size_t nx = lattice.xs().size(), ny = lattice.ys().size();
  const std::size_t rx =
      detail::Pruner::radius_for(camera.kx * (zv - camera.zmax) / 2, lattice.dx(), nx);
  const std::size_t ry =
      detail::Pruner::radius_for(camera.ky * (zv - camera.zmax) / 2, lattice.dy(), ny);
  if (rx == 0 && ry == 0) {
    return;  // one frame per column: as dear as the top layer itself
  }
  // Block b of columns [b (2r + 1), (b + 1) (2r + 1)) has its centre r in, or at the last column.
  auto centres = [](std::size_t count, std::size_t r, std::vector<std::uint32_t>& list,
                    std::vector<std::uint32_t>& of) {
    list.clear();
    of.resize(count);
    const std::size_t block = 2 * r + 1;
    for (std::size_t i = 0; i < count; ++i) {
      if (i % block == 0) {
        list.push_back(static_cast<std::uint32_t>(std::min(i + r, count - 1)));
      }
      of[i] = static_cast<std::uint32_t>(list.size() - 1);
    }
  };
  Support support;
  std::vector<std::uint32_t> px, qy;
  centres(nx, rx, support.ps, px);
  centres(ny, ry, support.qs, qy);
  detail::NodeMask& mask = ws.seed_mask;
  mask = detail::NodeMask(nx, ny);
  for (const std::uint32_t p : support.ps) {
    for (const std::uint32_t q : support.qs) {
      mask.set(p, q);
    }
  }
  raster_frames(lattice, requests, mask, support, zv, ws.rasters[0], ws.counts[0]);
  evaluated += support.ps.size() * support.qs.size();
  for (std::size_t p = 0; p < nx; ++p) {
    for (std::size_t q = 0; q < ny; ++q) {
      const double v = ws.rasters[0].value(support.ps[px[p]], support.qs[qy[q]]);
      scan.bound_column(p, q, (v + 2 * eta) * zv);
    }
  }
}

Outcome search(const Problem& problem, const Lattice& lattice,
               const detail::PreparedRequests& requests, const SearchOptions& options,
               SearchSpace& ws, double known) {
  const double eta = rounding_tolerance(requests, lattice);
  Outcome outcome;
  if (starts_coarse(options, lattice)) {
    known = std::max(known, coarse_start(problem, lattice, requests, options, ws, eta,
                                         outcome.coarse_evaluated));
  }
  LayerScan scan(lattice, options, eta, known);
  if (starts_coarse(options, lattice)) {
    above_bounds(lattice, requests, ws, eta, scan, outcome.coarse_evaluated);
  }
  const std::size_t nx = lattice.xs().size(), ny = lattice.ys().size();
  const auto top = static_cast<std::ptrdiff_t>(lattice.zs().size()) - 1;

  if (options.evaluation == Evaluation::clip) {
    // The naive evaluation is per frame, so it evaluates exactly the active frames, spread over
    // the threads within each layer.
    ws.values.resize(nx * ny);
    for (std::ptrdiff_t t = top; t >= 0; --t) {
      const auto layer = static_cast<std::size_t>(t);
      const Support support = scan.begin_layer(layer);
      if (!scan.candidates_any()) {
        break;  // and every layer below is ruled out too
      }
      if (support.empty()) {
        scan.skip_layer(layer);
        continue;
      }
      const double z = lattice.zs()[layer];
      ws.pool.parallel_for(support.ps.size(), [&](std::size_t i) {
        const std::size_t p = support.ps[i];
        for (const std::uint32_t q : support.qs) {
          if (scan.active(p, q)) {
            ws.values[p * ny + q] =
                satisfaction(problem, Frame{lattice.xs()[p], lattice.ys()[q], z});
          }
        }
      });
      scan.finish_layer(layer, [&](std::size_t p, std::size_t q) { return ws.values[p * ny + q]; });
    }
  } else {
    const bool parallel = ws.pool.threads() > 1 && raster_work(lattice, requests) > 2e5;
    const std::ptrdiff_t threads = parallel ? ws.pool.threads() : 1;
    // The lowest layer scanned so far (top + 1 before the first), or kStopped.
    std::atomic<std::ptrdiff_t> scanned{top + 1};
    auto stop = [&] {
      scanned.store(kStopped, std::memory_order_release);
      scanned.notify_all();
    };
    // First predictions: what the bounds known before the top layer (the coarse start's) leave
    // of each thread's first layer. The state only narrows as layers are scanned, so these
    // are supersets as LayerScan::predict's are; made here, one at a time, as predict must be.
    std::vector<Support> first_covered(static_cast<std::size_t>(threads));
    for (std::ptrdiff_t i = 0; i < threads && top - i >= 0; ++i) {
      auto& mask = ws.predicted[static_cast<std::size_t>(i)];
      mask = detail::NodeMask(nx, ny);
      first_covered[static_cast<std::size_t>(i)] =
          scan.predict(static_cast<std::size_t>(top - i), mask);
    }
    auto run = [&](std::size_t index) {
      if (static_cast<std::ptrdiff_t>(index) >= threads) {
        return;
      }
      detail::LayerRaster& raster = ws.rasters[index];
      MaskCounts& counts = ws.counts[index];
      // What this thread's next layer may evaluate, from its last scan; at first, from the state
      // before any scan (made above, before the threads start).
      detail::NodeMask& predicted = ws.predicted[index];
      Support covered = std::move(first_covered[index]);
      try {
        for (std::ptrdiff_t t = top - static_cast<std::ptrdiff_t>(index); t >= 0; t -= threads) {
          const auto layer = static_cast<std::size_t>(t);
          if (scanned.load(std::memory_order_acquire) == kStopped) {
            return;
          }
          // Alone, a thread can wait for the scan above and rasterize exactly what it needs.
          const bool ahead = threads > 1;
          if (ahead && !covered.empty()) {
            raster_layer(lattice, requests, predicted, covered, layer, raster, counts);
          }
          for (std::ptrdiff_t seen = scanned.load(std::memory_order_acquire); seen != t + 1;
               seen = scanned.load(std::memory_order_acquire)) {
            if (seen == kStopped) {
              return;
            }
            scanned.wait(seen, std::memory_order_acquire);
          }
          const Support support = scan.begin_layer(layer);
          if (!scan.candidates_any()) {
            scan.skip_layer(layer);
            stop();  // nothing below can be evaluated either
            return;
          }
          if (support.empty()) {
            scan.skip_layer(layer);
          } else {
            if (!ahead || !scan.active_mask().subset_of(predicted)) {
              // (When ahead, this cannot happen: see LayerScan::predict.)
              raster_layer(lattice, requests, scan.active_mask(), support, layer, raster, counts);
            }
            scan.finish_layer(layer,
                              [&](std::size_t p, std::size_t q) { return raster.value(p, q); });
          }
          if (ahead && t >= threads) {
            covered = scan.predict(static_cast<std::size_t>(t - threads), predicted);
          }
          scanned.store(t, std::memory_order_release);
          scanned.notify_all();
        }
      } catch (...) {
        stop();
        throw;
      }
    };
    if (threads > 1) {
      ws.pool.run_on_all(run);
    } else {
      run(0);
    }
  }

  outcome.frame = scan.chosen();
  outcome.evaluated = scan.evaluated();
  outcome.layers_evaluated = scan.layers_evaluated();
  return outcome;
}

}  // namespace

struct FrameSelector::Workspace : SearchSpace {
  using SearchSpace::SearchSpace;
};

FrameSelector::FrameSelector(SearchOptions options)
    : options_(options), workspace_(std::make_unique<Workspace>(thread_count(options.threads))) {}

FrameSelector::~FrameSelector() = default;

SearchResult FrameSelector::select(const Problem& problem) {
  if (auto error = check_problem(problem)) {
    throw InputError(*error);
  }
  const Lattice lattice = Lattice::for_bound(problem.camera, options_.epsilon, options_.limits);
  const Camera& camera = problem.camera;
  SearchResult result;
  result.lattice_points = lattice.size();
  result.guaranteed_bound = lattice.guaranteed_bound();
  result.guaranteed_zmax = lattice.guaranteed_zmax();
  if (problem.requests.empty()) {
    result.frame = Frame{camera.w / 2, camera.h / 2, camera.zmax};
    return result;
  }

  const detail::PreparedRequests requests(problem.requests);
  if (options_.evaluation == Evaluation::raster) {
    check_raster_work(lattice, requests, options_.limits);
  }
  double known = -std::numeric_limits<double>::infinity();
  Frame hint;
  if (options_.hint) {
    hint = Frame{std::clamp(options_.hint->x, 0.0, camera.w),
                 std::clamp(options_.hint->y, 0.0, camera.h),
                 std::clamp(options_.hint->z, camera.zmin, camera.zmax)};
    if (std::isfinite(hint.x) && std::isfinite(hint.y) && std::isfinite(hint.z)) {
      known = satisfaction(problem, hint);
    }
  }
  const Outcome outcome = search(problem, lattice, requests, options_, *workspace_, known);
  result.frame = outcome.frame;
  result.satisfaction = satisfaction(problem, result.frame);
  // Lattice frames that could not beat the hint were skipped, so a hint better than the lattice
  // optimum (it need not be on the lattice) is the answer.
  if (known > result.satisfaction) {
    result.frame = hint;
    result.satisfaction = known;
  }
  result.evaluated = outcome.evaluated;
  result.layers_evaluated = outcome.layers_evaluated;
  result.coarse_evaluated = outcome.coarse_evaluated;
  return result;
}

std::vector<double> layer_satisfaction(const Problem& problem, const Lattice& lattice,
                                       std::size_t layer) {
  if (auto error = check_problem(problem)) {
    throw InputError(*error);
  }
  if (layer >= lattice.zs().size()) {
    throw InputError("layer index beyond the lattice");
  }
  const Camera& a = problem.camera;
  const Camera& b = lattice.camera();
  if (a.w != b.w || a.h != b.h || a.zmin != b.zmin || a.zmax != b.zmax || a.kx != b.kx ||
      a.ky != b.ky) {
    throw InputError("the lattice was built for another camera");
  }
  const std::size_t nx = lattice.xs().size(), ny = lattice.ys().size();
  std::vector<double> values(nx * ny, 0.0);
  if (problem.requests.empty()) {
    return values;
  }
  const detail::PreparedRequests requests(problem.requests);
  detail::LayerRaster raster;
  detail::NodeMask everything(nx, ny);
  everything.fill();
  MaskCounts counts;
  raster_layer(lattice, requests, everything, Support::all(nx, ny), layer, raster, counts);
  for (std::size_t p = 0; p < nx; ++p) {
    for (std::size_t q = 0; q < ny; ++q) {
      values[p * ny + q] = raster.value(p, q);
    }
  }
  return values;
}

SearchResult select_frame(const Problem& problem, const SearchOptions& options) {
  FrameSelector selector(options);
  return selector.select(problem);
}

}  // namespace rapteam::camera
