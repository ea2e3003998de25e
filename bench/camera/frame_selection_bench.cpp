// Frame selection speed on seed 002's section V workload (w = h = 500, zmin = 40, zmax = 80,
// 4:3; four seeds, triangles, random resolutions), n = 5 .. 1000 requests, epsilon 0.02 .. 0.2.
//
//   BM_Search/<algorithm>/<n>/<eps x 1000>/<threads>   one search, fast whole-layer evaluation;
//                                        evaluated_mean frames per search, coarse_mean frames
//                                        evaluated by SearchOptions::coarse_start, ns_per_eval
//                                        (wall time per frame evaluated, both counted),
//                                        cpu_ns_per_eval (the same in CPU time)
//   BM_Issue16/<coarse_start>/1000/<eps x 1000>/1   Algorithm 2, one thread, each of the five
//                                        instances once, so both sides cover the same searches:
//                                        1 is the new path, 0 the baseline without coarse_start
//                                        (the frames the search evaluated before issue 16)
//   BM_Gamma/<n>/<eps x 1000>           gamma of eq. (22): time(Algorithm 2) / time(Algorithm 1)
//   BM_GammaClip/<n>/<eps x 1000>       the same with per-frame clipping, the paper's setting
//   BM_NaiveBaseline/<n>/<eps x 1000>   Algorithm 2 the straightforward way: per frame, per
//                                        request, bounding-box reject else clip (one thread)
//
// As in the paper's Fig. 6, each measurement cycles through five random instances.
#include <chrono>
#include <ctime>
#include <map>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include <rapteam/camera/frame_selection.hpp>
#include <rapteam/camera/workload.hpp>

namespace {

using namespace rapteam::camera;

const Camera kSeedCamera{500, 500, 40, 80, 4, 3};

const std::vector<Problem>& instances(std::size_t n) {
  static std::map<std::size_t, std::vector<Problem>> cache;
  auto& list = cache[n];
  if (list.empty()) {
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      std::mt19937_64 random(1000 + seed);
      list.push_back(Problem{kSeedCamera, seed_workload(kSeedCamera, n, random)});
    }
  }
  return list;
}

SearchOptions options(Algorithm algorithm, double eps, Evaluation evaluation, unsigned threads,
                      bool coarse_start = true) {
  SearchOptions o;
  o.coarse_start = coarse_start;
  o.epsilon = eps;
  o.algorithm = algorithm;
  o.evaluation = evaluation;
  o.threads = threads;
  return o;
}

void report(benchmark::State& state, const SearchResult& r) {
  state.counters["evaluated"] = static_cast<double>(r.evaluated);
  state.counters["lattice"] = static_cast<double>(r.lattice_points);
  state.counters["evaluated_share"] =
      static_cast<double>(r.evaluated) / static_cast<double>(r.lattice_points);
}

void search(benchmark::State& state, Algorithm algorithm, bool coarse_start) {
  const auto n = static_cast<std::size_t>(state.range(1));
  const double eps = static_cast<double>(state.range(2)) / 1000;
  const auto threads = static_cast<unsigned>(state.range(3));
  FrameSelector selector(options(algorithm, eps, Evaluation::raster, threads, coarse_start));
  const auto& problems = instances(n);
  std::size_t i = 0;
  SearchResult last;
  double evaluated = 0, coarse = 0;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (auto _ : state) {
    last = selector.select(problems[i++ % problems.size()]);
    evaluated += static_cast<double>(last.evaluated);
    coarse += static_cast<double>(last.coarse_evaluated);
    benchmark::DoNotOptimize(last.satisfaction);
  }
  const std::chrono::duration<double, std::nano> wall = std::chrono::steady_clock::now() - start;
  const double cpu_ns = 1e9 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  report(state, last);
  // Over all instances of the run: frames evaluated per search and the search time per frame
  // evaluated, so that fewer evaluations (pruning) and cheaper ones (evaluation) can be told apart.
  const auto searches = static_cast<double>(std::max<std::size_t>(i, 1));
  state.counters["evaluated_mean"] = evaluated / searches;
  state.counters["coarse_mean"] = coarse / searches;
  state.counters["ns_per_eval"] =
      evaluated + coarse > 0 ? wall.count() / (evaluated + coarse) : 0.0;
  state.counters["cpu_ns_per_eval"] = evaluated + coarse > 0 ? cpu_ns / (evaluated + coarse) : 0.0;
  state.SetLabel(algorithm == Algorithm::exhaustive_lattice ? "lattice" : "bnb");
}

void BM_Search(benchmark::State& state) {
  search(state, state.range(0) == 0 ? Algorithm::exhaustive_lattice : Algorithm::branch_and_bound,
         true);
}
void BM_Issue16(benchmark::State& state) {
  search(state, Algorithm::branch_and_bound, state.range(0) != 0);
}

// Times both algorithms on the same instances inside one benchmark, so that their ratio is
// measured under the same conditions.
void gamma(benchmark::State& state, Evaluation evaluation) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double eps = static_cast<double>(state.range(1)) / 1000;
  const unsigned threads = evaluation == Evaluation::raster ? 0 : 1;
  FrameSelector lattice(options(Algorithm::exhaustive_lattice, eps, evaluation, threads));
  FrameSelector bnb(options(Algorithm::branch_and_bound, eps, evaluation, threads));
  const auto& problems = instances(n);
  std::chrono::duration<double> t_lattice{}, t_bnb{};
  std::size_t i = 0;
  double evaluated = 0, points = 0;
  for (auto _ : state) {
    const Problem& p = problems[i++ % problems.size()];
    const auto t0 = std::chrono::steady_clock::now();
    const SearchResult a = lattice.select(p);
    const auto t1 = std::chrono::steady_clock::now();
    const SearchResult b = bnb.select(p);
    const auto t2 = std::chrono::steady_clock::now();
    t_lattice += t1 - t0;
    t_bnb += t2 - t1;
    evaluated += static_cast<double>(b.evaluated);
    points += static_cast<double>(a.evaluated);
    if (a.frame != b.frame) {
      state.SkipWithError("Algorithm 2 and Algorithm 1 disagree");
      break;
    }
  }
  state.counters["gamma"] = t_bnb.count() / t_lattice.count();
  state.counters["evaluated_share"] = evaluated / points;
  state.counters["lattice_ms"] =
      1e3 * t_lattice.count() / static_cast<double>(std::max<std::size_t>(i, 1));
  state.counters["bnb_ms"] = 1e3 * t_bnb.count() / static_cast<double>(std::max<std::size_t>(i, 1));
}

void BM_Gamma(benchmark::State& state) {
  gamma(state, Evaluation::raster);
}
void BM_GammaClip(benchmark::State& state) {
  gamma(state, Evaluation::clip);
}

void BM_NaiveBaseline(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double eps = static_cast<double>(state.range(1)) / 1000;
  FrameSelector selector(options(Algorithm::branch_and_bound, eps, Evaluation::clip, 1));
  const auto& problems = instances(n);
  std::size_t i = 0;
  SearchResult last;
  for (auto _ : state) {
    last = selector.select(problems[i++ % problems.size()]);
    benchmark::DoNotOptimize(last.satisfaction);
  }
  report(state, last);
}

const std::vector<std::int64_t> kRequests{5, 10, 20, 50, 100, 200, 500, 1000};
const std::vector<std::int64_t> kEpsilons{20, 50, 100, 200};  // x 1000

void search_args(benchmark::internal::Benchmark* b) {
  for (std::int64_t algorithm : {0, 1}) {
    for (std::int64_t eps : kEpsilons) {
      for (std::int64_t n : kRequests) {
        b->Args({algorithm, n, eps, 0});
      }
    }
  }
  // One thread against both cores, on the headline case and its neighbours.
  for (std::int64_t n : {100, 1000}) {
    for (std::int64_t threads : {1, 2}) {
      b->Args({1, n, 50, threads});
    }
  }
  // The issue-16 targets at epsilon 0.02, on one core and on both.
  for (std::int64_t threads : {1, 2}) {
    b->Args({1, 1000, 20, threads});
  }
}

void gamma_args(benchmark::internal::Benchmark* b) {
  for (std::int64_t eps : kEpsilons) {
    for (std::int64_t n : kRequests) {
      b->Args({n, eps});
    }
  }
}

void gamma_clip_args(benchmark::internal::Benchmark* b) {
  // Per-frame clipping is slow; the exhaustive search at small epsilon is out of reach.
  for (std::int64_t eps : {100, 200}) {
    for (std::int64_t n : {5, 10, 20, 50}) {
      b->Args({n, eps});
    }
  }
  b->Args({5, 50});
}

BENCHMARK(BM_Search)->Apply(search_args)->Unit(benchmark::kMillisecond)->UseRealTime();
// Issue 16's figures beside their baseline, in the same run (scripts/bench-issue16.sh).
BENCHMARK(BM_Issue16)
    ->Args({1, 1000, 50, 1})
    ->Args({0, 1000, 50, 1})
    ->Args({1, 1000, 20, 1})
    ->Args({0, 1000, 20, 1})
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Gamma)->Apply(gamma_args)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GammaClip)
    ->Apply(gamma_clip_args)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);
BENCHMARK(BM_NaiveBaseline)
    ->Args({50, 50})
    ->Args({200, 50})
    ->Args({1000, 50})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
