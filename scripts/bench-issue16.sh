#!/usr/bin/env bash
# Issue 16's figures side by side with their baselines, for a quiet machine:
#   - `rapteam sdv` elapsed_us (voter replacement and analysis), median of 20 runs, 100k and 1M votes
#   - BM_AnalyzeRequest (what elapsed_us covers) beside BM_AnalyzeRequestHashed (the third round's
#     replacement by name), BM_AnalyzeRequestReplaceBaseline (the second round's) and
#     BM_AnalyzeRequestBaseline (the pre-issue-16 path), and BM_ReplaceVoters beside
#     BM_ReplaceVotersHashed and BM_ReplaceVotersBaseline (replacement alone)
#   - `rapteam frame --threads 1` elapsed_us, median of 20 runs, n = 1000, epsilon 0.05 and 0.02
#   - BM_Issue16/{1,0}/1000/{50,20}/1: Algorithm 2 on one thread, each of the five instances once,
#     the new path (1, coarse_start) beside the baseline (0, the frames evaluated before it)
# Usage: scripts/bench-issue16.sh [build dir, default build/release] [core, default 1]
set -euo pipefail
build=${1:-build/release}
core=${2:-1}
run() { taskset -c "$core" "$@"; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median_elapsed() {  # command args... -> median elapsed_us of 20 runs
  for _ in $(seq 20); do
    run "$@" | grep -o '"elapsed_us": *[0-9.]*' | grep -o '[0-9.]*$'
  done | sort -g | awk '{v[NR] = $1} END {print (v[10] + v[11]) / 2}'
}

echo "== rapteam sdv, elapsed_us (median of 20, core $core)"
for n in 100000 1000000; do
  "$build/bench/sdv/rapteam_sdv_workload" "$n" > "$tmp/votes-$n.json"
  echo "votes=$n elapsed_us=$(median_elapsed "$build/runtime/apps/rapteam" sdv --compact \
    -i "$tmp/votes-$n.json")"
done

echo "== library, SDV (CPU time is the one-core figure)"
run "$build/bench/sdv/rapteam_sdv_bench" \
  --benchmark_filter='BM_(AnalyzeRequest|AnalyzeRequestHashed|AnalyzeRequestReplaceBaseline|AnalyzeRequestBaseline|ReplaceVoters|ReplaceVotersHashed|ReplaceVotersBaseline|IncrementalVote)/(100000|1000000)$' \
  --benchmark_repetitions=3 --benchmark_min_time=0.2 --benchmark_report_aggregates_only=true |
  grep -E '_median|Load'

echo "== rapteam frame --threads 1, elapsed_us (median of 20, core $core; targets 25 ms, 100 ms)"
for eps in 0.05 0.02; do
  "$build/bench/camera/frame_workload" 1000 "$eps" > "$tmp/problem-$eps.json"
  echo "eps=$eps elapsed_us=$(median_elapsed "$build/runtime/apps/rapteam" frame --threads 1 \
    --input "$tmp/problem-$eps.json")" \
    "$(run "$build/runtime/apps/rapteam" frame --threads 1 --input "$tmp/problem-$eps.json" |
      grep -o '"evaluated": *[0-9]*')"
done

echo "== library, frame selection, one thread: BM_Issue16/1 new, /0 baseline (CPU time;"
echo "   evaluated_mean, coarse_mean frames per search; cpu_ns_per_eval per frame evaluated)"
run "$build/bench/camera/camera_bench" --benchmark_filter='BM_Issue16/' \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true | grep -E '_median|Load'
echo "(figures and profiles for frames: docs/frame-selection.md, 'Where the time goes (issue 16)')"
