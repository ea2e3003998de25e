#!/usr/bin/env bash
# `make fuzz`: builds every fuzz target (each rapteam_add_fuzz_target registers itself, so targets
# added later are picked up) and runs each for FUZZ_SECONDS (default 60), then prints executions
# and crashes per target. With clang++ and a libFuzzer that links, the targets are libFuzzer
# binaries under AddressSanitizer and UBSan, the libraries instrumented for coverage
# (build/fuzz); otherwise they are the release build's replay driver (tests/fuzz/replay_main.cpp)
# mutating its corpus at random. Each target's corpus is copied to build/fuzz-work/NAME/corpus
# first, so new inputs never land in the source tree; crashing inputs go to
# build/fuzz-work/NAME/crashes/. Exit status 1 if any target crashed.
set -euo pipefail
cd "$(dirname "$0")/.."

SECONDS_EACH=${FUZZ_SECONDS:-60}
JOBS=${JOBS:-$(nproc)}
WORK=build/fuzz-work
mkdir -p "$WORK"

engine=replay
if command -v clang++ >/dev/null 2>&1; then
  probe="$WORK/probe"
  printf '%s\n' '#include <cstddef>' '#include <cstdint>' \
    'extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }' \
    >"$probe.cpp"
  if clang++ -fsanitize=fuzzer "$probe.cpp" -o "$probe" >/dev/null 2>&1 &&
     "$probe" -runs=1 >/dev/null 2>&1; then
    engine=libfuzzer
  fi
fi

if [ "$engine" = libfuzzer ]; then
  echo "fuzz: libFuzzer ($(clang++ --version | head -1)), ${SECONDS_EACH} s per target"
  build=build/fuzz
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
    "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer" \
    -DRAPTEAM_FUZZ=ON -DRAPTEAM_BUILD_BENCHMARKS=OFF -DRAPTEAM_BUILD_EXAMPLES=OFF \
    ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} \
    >/dev/null
else
  echo "fuzz: no libFuzzer here; the replay driver's random mutations, ${SECONDS_EACH} s per target"
  build=build/release
  cmake --preset release >/dev/null
fi
cmake --build "$build" -j "$JOBS" --target rapteam_fuzz_targets

results=()
status=0
for list in "$build"/fuzz-targets/*.txt; do
  name=$(basename "$list" .txt)
  binary=$(sed -n 1p "$list")
  corpus=$(sed -n 2p "$list")
  dir="$WORK/$name"
  rm -rf "$dir/crashes"
  mkdir -p "$dir/corpus" "$dir/crashes"
  cp -r "$corpus"/. "$dir/corpus/" 2>/dev/null || true
  log="$dir/log.txt"
  echo "fuzz: $name for ${SECONDS_EACH} s"
  set +e
  if [ "$engine" = libfuzzer ]; then
    "$binary" -max_total_time="$SECONDS_EACH" -print_final_stats=1 -rss_limit_mb=4096 \
      -timeout=30 -artifact_prefix="$dir/crashes/" "$dir/corpus" >"$log" 2>&1
  else
    (cd "$dir/crashes" && "$OLDPWD/$binary" -max_total_time="$SECONDS_EACH" \
      "$OLDPWD/$dir/corpus") >"$log" 2>&1
  fi
  rc=$?
  set -e
  executions=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' |
               tail -1)
  crashes=$(find "$dir/crashes" -type f | wc -l)
  if [ "$rc" -ne 0 ] && [ "$crashes" -eq 0 ]; then
    crashes=1  # died without leaving an input behind: still a crash
  fi
  [ "$crashes" -eq 0 ] || status=1
  results+=("$(printf '%-28s %12s %8s' "$name" "${executions:-?}" "$crashes")")
done

printf '\n%-28s %12s %8s\n' target executions crashes
printf '%s\n' "${results[@]}"
echo "(engine: $engine; logs and crashing inputs in $WORK/)"
exit "$status"
