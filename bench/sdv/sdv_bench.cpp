// Speed of spatial dynamic voting on the seeds' 160 x 160 grid, 640 x 480 image, sigma 10 px.
//   BM_FullAnalysis:    n votels -> ensemble (binned, convolved), volume cut, labelling, regions,
//                       majority, and each votel's membership: what `rapteam sdv` times.
//   BM_IncrementalVote: one voter moves in an ensemble of n votels (remove + add).
//   BM_SessionCast:     the same through VotingSession, with voter ids (hash lookup, history).
//   BM_Consensus:       the O(m) analysis of an existing ensemble (cut, labels, regions).
//   BM_AnalyzeRequest:  analyze_request on the parsed input `rapteam sdv` reads for the same
//                       crowd (rapteam_sdv_workload N): exactly what the command's elapsed_us
//                       times.
//   BM_AnalyzeRequestCold: the same with every cache emptied before each iteration (untimed),
//                       as the command, which runs it once after a parse, finds them.
//   BM_AnalyzeRequestReserved, BM_AnalyzeRequestReservedCold: the same through one
//                       RequestAnalyzer whose working memory was reserved before the loop: what
//                       the command's elapsed_us times since the sixth round (BM_AnalyzeRequest,
//                       a new analysis's memory each time, is kept beside it as the baseline).
//   BM_ReplaceVoters:   voter replacement alone, by the parser's voter numbers (fourth round).
//   BM_ReplaceVotersHashed, BM_AnalyzeRequestHashed: replacement by name (hash-tag buckets),
//                       alone and with the analysis: what the command timed before the fourth
//                       round.
//   BM_ReplaceVotersBaseline, BM_AnalyzeRequestReplaceBaseline: the same with the second round's
//                       table (kept below as a reference).
//   BM_AnalyzeRequestBaseline: the same request analysed the way analyze_request did before
//                       issue 16 (a Placement per vote, Ensemble::assign, find_consensus with
//                       fresh buffers, membership from the Votel array), for comparison in one run.
// Run: rapteam_sdv_bench --benchmark_counters_tabular=true
#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <rapteam/sdv/consensus.hpp>
#include <rapteam/sdv/ensemble.hpp>
#include <rapteam/sdv/json_format.hpp>
#include <rapteam/sdv/request_analyzer.hpp>
#include <rapteam/sdv/voting_session.hpp>

#include "crowd_workload.hpp"

namespace {

using namespace rapteam::sdv;

using bench::crowd;
using bench::kGrid;
const Covariance kSigma = Covariance::isotropic(bench::kSigma);

void BM_FullAnalysis(benchmark::State& state) {
  const std::vector<Placement> votes = crowd(static_cast<std::size_t>(state.range(0)));
  Ensemble ensemble(kGrid, kSigma);
  ConsensusFinder finder;
  Consensus c;
  std::vector<std::uint8_t> in_majority(votes.size());
  for (auto _ : state) {
    ensemble.assign(votes);
    finder.find(ensemble, {}, c);
    const CellLocator locate(kGrid);
    for (std::size_t i = 0; i < votes.size(); ++i) {
      in_majority[i] = c.in_majority(locate.cell(votes[i].at));
    }
    benchmark::DoNotOptimize(in_majority.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_FullAnalysis)
    ->RangeMultiplier(10)
    ->Range(10, 1'000'000)
    ->Unit(benchmark::kMicrosecond);

void BM_IncrementalVote(benchmark::State& state) {
  std::vector<Placement> votes = crowd(static_cast<std::size_t>(state.range(0)));
  const std::vector<Placement> moves = crowd(4096, 7);
  Ensemble ensemble(kGrid, kSigma);
  ensemble.assign(votes);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t who = (i * 2654435761u) % votes.size();
    const Placement to = moves[i % moves.size()];
    ensemble.move(votes[who], to);
    votes[who] = to;
    ++i;
  }
  benchmark::DoNotOptimize(ensemble.mass().data());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IncrementalVote)
    ->RangeMultiplier(10)
    ->Range(10, 1'000'000)
    ->Unit(benchmark::kNanosecond);

void BM_SessionCast(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const std::vector<Placement> votes = crowd(n);
  const std::vector<Placement> moves = crowd(4096, 7);
  std::vector<std::string> ids(n);
  for (std::size_t i = 0; i < n; ++i) {
    ids[i] = "voter-" + std::to_string(i);
  }
  SessionOptions options{.grid = kGrid, .covariance = kSigma};
  // A period long enough for every cast below; time advances by a microsecond per vote.
  VotingSession session(options, 0.0, 1e9);
  double now = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    session.cast(ids[i], votes[i].at, now += 1e-6);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    session.cast(ids[(i * 2654435761u) % n], moves[i % moves.size()].at, now += 1e-6);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SessionCast)->RangeMultiplier(10)->Range(10, 100'000)->Unit(benchmark::kNanosecond);

void BM_Consensus(benchmark::State& state) {
  const std::vector<Placement> votes = crowd(static_cast<std::size_t>(state.range(0)));
  Ensemble ensemble(kGrid, kSigma);
  ensemble.assign(votes);
  ConsensusFinder finder;
  Consensus c;
  for (auto _ : state) {
    finder.find(ensemble, {}, c);
    benchmark::DoNotOptimize(c.labels.data());
  }
}
BENCHMARK(BM_Consensus)->Arg(100)->Arg(100'000)->Unit(benchmark::kMicrosecond);

AnalysisRequest& parsed_crowd(std::size_t n) {
  static std::map<std::size_t, AnalysisRequest> cache;
  auto found = cache.find(n);
  if (found == cache.end()) {
    ParsedRequest parsed = parse_analysis_request(bench::crowd_json(n));
    found = cache.emplace(n, std::move(parsed).value()).first;
  }
  return found->second;
}

// The same request without the parser's voter numbers, its names hashed once here: replace_voters()
// then takes its by-name path (cache-line buckets of hash tags), which is what the command timed
// before issue 16's fourth round, when the parser handed it hashes instead of numbers.
AnalysisRequest& hashed_crowd(std::size_t n) {
  static std::map<std::size_t, AnalysisRequest> cache;
  auto found = cache.find(n);
  if (found == cache.end()) {
    AnalysisRequest request = parsed_crowd(n);
    request.voter_ids.clear();
    replace_voters(request);  // fills voter_hashes; the crowd's voters are distinct
    request.voter_ids.clear();
    found = cache.emplace(n, std::move(request)).first;
  }
  return found->second;
}

// What the command's elapsed_us covers: voter replacement, then the analysis. The crowd's voters
// are all distinct, so replace_voters() does its whole pass (one number read per vote) and
// leaves the request as it was, and every iteration does the same work.
void BM_AnalyzeRequest(benchmark::State& state) {
  AnalysisRequest& request = parsed_crowd(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    replace_voters(request);
    ImageAnalysis analysis = analyze_request(request);
    benchmark::DoNotOptimize(analysis.in_majority.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AnalyzeRequest)
    ->RangeMultiplier(10)
    ->Range(100, 1'000'000)
    ->Unit(benchmark::kMicrosecond);

// BM_AnalyzeRequest as the command runs it: once, with nothing of it in the caches. Before each
// iteration (untimed) 64 MiB is written, more than every cache of this machine, so the request's
// positions and voter numbers and the analysis's buffers come from memory, as they do in
// `rapteam sdv`, where the parse has filled the caches with its JSON document since the parser
// wrote them. The difference from BM_AnalyzeRequest is what cold caches cost (docs/sdv.md).
void BM_AnalyzeRequestCold(benchmark::State& state) {
  AnalysisRequest& request = parsed_crowd(static_cast<std::size_t>(state.range(0)));
  std::vector<std::uint64_t> evict(std::size_t{8} << 20);
  std::uint64_t round = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::fill(evict.begin(), evict.end(), ++round);
    benchmark::ClobberMemory();
    state.ResumeTiming();
    replace_voters(request);
    ImageAnalysis analysis = analyze_request(request);
    benchmark::DoNotOptimize(analysis.in_majority.data());
  }
  benchmark::DoNotOptimize(evict.data());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AnalyzeRequestCold)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);

// What the command's elapsed_us times since issue 16's sixth round: replacement, then the
// analysis in a RequestAnalyzer whose working memory was reserved (untimed) before the loop.
void BM_AnalyzeRequestReserved(benchmark::State& state) {
  AnalysisRequest& request = parsed_crowd(static_cast<std::size_t>(state.range(0)));
  RequestAnalyzer analyzer;
  analyzer.reserve(request);
  for (auto _ : state) {
    replace_voters(request);
    const ImageAnalysis& analysis = analyzer.analyze(request);
    benchmark::DoNotOptimize(analysis.in_majority.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AnalyzeRequestReserved)
    ->RangeMultiplier(10)
    ->Range(100, 1'000'000)
    ->Unit(benchmark::kMicrosecond);

// BM_AnalyzeRequestReserved with every cache emptied before each iteration, as in
// BM_AnalyzeRequestCold.
void BM_AnalyzeRequestReservedCold(benchmark::State& state) {
  AnalysisRequest& request = parsed_crowd(static_cast<std::size_t>(state.range(0)));
  RequestAnalyzer analyzer;
  analyzer.reserve(request);
  std::vector<std::uint64_t> evict(std::size_t{8} << 20);
  std::uint64_t round = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::fill(evict.begin(), evict.end(), ++round);
    benchmark::ClobberMemory();
    state.ResumeTiming();
    replace_voters(request);
    const ImageAnalysis& analysis = analyzer.analyze(request);
    benchmark::DoNotOptimize(analysis.in_majority.data());
  }
  benchmark::DoNotOptimize(evict.data());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AnalyzeRequestReservedCold)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMicrosecond);

// Voter replacement alone (the part of BM_AnalyzeRequest that the parser did, untimed, before).
void BM_ReplaceVoters(benchmark::State& state) {
  AnalysisRequest& request = parsed_crowd(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    replace_voters(request);
    benchmark::DoNotOptimize(request.votes.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ReplaceVoters)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);

// Replacement by name, the third round's (the fourth round's baseline): buckets of hash tags.
void BM_ReplaceVotersHashed(benchmark::State& state) {
  AnalysisRequest& request = hashed_crowd(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    replace_voters(request);
    benchmark::DoNotOptimize(request.votes.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ReplaceVotersHashed)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);

// BM_AnalyzeRequest with the replacement by name: what elapsed_us covered before the fourth round.
void BM_AnalyzeRequestHashed(benchmark::State& state) {
  AnalysisRequest& request = hashed_crowd(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    replace_voters(request);
    ImageAnalysis analysis = analyze_request(request);
    benchmark::DoNotOptimize(analysis.in_majority.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AnalyzeRequestHashed)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);

// replace_voters as it was before the third round (issue 16): single-entry linear probing
// over 32-bit entries (8 bits of tag, 24 of kept index + 1), at most two thirds full, with the
// first probe of the vote 16 places ahead prefetched. Kept here, verbatim but for names, so that
// BM_ReplaceVotersBaseline runs it beside replace_voters in the same program.
void replace_voters_baseline(AnalysisRequest& request) {
  using Entry = std::uint32_t;
  constexpr int kIndexBits = 24;
  constexpr int kTagBits = 8;
  constexpr Entry kIndexMask = (Entry{1} << kIndexBits) - 1;
  std::vector<Votel>& votes = request.votes;
  std::vector<Point>& points = request.points;
  std::vector<std::uint64_t>& hashes = request.voter_hashes;
  const bool parallel = points.size() == votes.size();
  const std::size_t n = votes.size();
  const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(n + n / 2, 16));
  const std::unique_ptr<Entry[]> table(new Entry[capacity]());
  const std::size_t mask = capacity - 1;
  constexpr std::size_t kAhead = 16;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) {
      __builtin_prefetch(&table[hashes[i + kAhead] & mask], 1);
    }
    const std::uint64_t h = hashes[i];
    const auto tag = static_cast<Entry>(static_cast<Entry>(h >> (64 - kTagBits)) << kIndexBits);
    std::size_t at = h & mask;
    std::size_t slot = n;
    for (;; at = (at + 1) & mask) {
      const Entry entry = table[at];
      if (entry == 0) {
        table[at] = static_cast<Entry>(tag | static_cast<Entry>(kept + 1));
        break;
      }
      const std::size_t index = static_cast<std::size_t>(entry & kIndexMask) - 1;
      if ((entry & ~kIndexMask) == tag && hashes[index] == h &&
          votes[index].voter == votes[i].voter) {
        slot = index;
        break;
      }
    }
    if (slot == n) {
      if (kept != i) {
        hashes[kept] = h;
        votes[kept] = std::move(votes[i]);
        if (parallel) {
          points[kept] = points[i];
        }
      }
      ++kept;
    } else if (votes[i].t >= votes[slot].t) {
      votes[slot] = std::move(votes[i]);
      if (parallel) {
        points[slot] = points[i];
      }
    }
  }
  votes.resize(kept);
  hashes.resize(kept);
  if (parallel) {
    points.resize(kept);
  }
}

void BM_ReplaceVotersBaseline(benchmark::State& state) {
  AnalysisRequest& request = hashed_crowd(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    replace_voters_baseline(request);
    benchmark::DoNotOptimize(request.votes.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ReplaceVotersBaseline)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);

// What elapsed_us covered before this round: the baseline replacement, then analyze_request.
// (The analysis's own speed-up this round, the convolution at the processor's vector width, is
// inside the library; docs/sdv.md gives the figures of the previous commit's build beside it.)
void BM_AnalyzeRequestReplaceBaseline(benchmark::State& state) {
  AnalysisRequest& request = hashed_crowd(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    replace_voters_baseline(request);
    ImageAnalysis analysis = analyze_request(request);
    benchmark::DoNotOptimize(analysis.in_majority.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AnalyzeRequestReplaceBaseline)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMicrosecond);

// analyze_request as it was before issue 16.
ImageAnalysis analyze_request_baseline(const AnalysisRequest& request) {
  ImageAnalysis out{Ensemble(request.grid, request.covariance, request.kernel), {}, {}};
  std::vector<Placement> placements;
  placements.reserve(request.votes.size());
  for (const Votel& v : request.votes) {
    placements.push_back(
        {v.at, v.covariance ? out.ensemble.kernel(*v.covariance) : Ensemble::default_kernel});
  }
  out.ensemble.assign(placements);
  out.consensus = find_consensus(out.ensemble, request.consensus);
  out.in_majority.resize(request.votes.size());
  const CellLocator locate(request.grid);
  for (std::size_t i = 0; i < request.votes.size(); ++i) {
    out.in_majority[i] = out.consensus.in_majority(locate.cell(request.votes[i].at));
  }
  return out;
}

void BM_AnalyzeRequestBaseline(benchmark::State& state) {
  const AnalysisRequest& request = parsed_crowd(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    ImageAnalysis analysis = analyze_request_baseline(request);
    benchmark::DoNotOptimize(analysis.in_majority.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AnalyzeRequestBaseline)
    ->RangeMultiplier(10)
    ->Range(100, 1'000'000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
