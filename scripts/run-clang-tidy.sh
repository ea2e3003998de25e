#!/usr/bin/env bash
# Runs clang-tidy with the repository's .clang-tidy over every C++ source of runtime/, adapters/
# and interfaces/ that the release build compiles, and fails on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."
db=build/release
if [[ ! -f $db/compile_commands.json ]]; then
  echo "run-clang-tidy: no $db/compile_commands.json; run make build first" >&2
  exit 1
fi
mapfile -t files < <(git ls-files 'runtime/*.cpp' 'adapters/*.cpp' 'interfaces/*.cpp')
echo "run-clang-tidy: ${#files[@]} files"
run-clang-tidy -quiet -p "$db" -j "$(nproc)" "${files[@]}"
