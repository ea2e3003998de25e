#!/usr/bin/env bash
# Seed 003's experiment in the seed's regime (issue 11 section 1; docs/rescue.md, "Results"):
# Tables 1-3 beside the seed's, then the same with the camera over the city and with the crowd.
# Usage: scripts/seed-experiment.sh [BUILD_DIR] [SEEDS] [CROWD_SEEDS] [CAMERA_SEEDS]
# Writes OUT_DIR (default /tmp/seed-experiment)/{tables,camera,crowd}.txt and experiment.db, and
# prints each part's CPU and wall time.
set -euo pipefail
build=${1:-build/release}
seeds=${2:-3}
crowd_seeds=${3:-2}
camera_seeds=${4:-1}
out=${OUT_DIR:-/tmp/seed-experiment}
mkdir -p "$out"
rapteam="$build/runtime/apps/rapteam"
run() {
  local name=$1
  shift
  /usr/bin/time -f "$name: %e s wall, %U s user, %S s system" \
    "$rapteam" experiment --db "$out/experiment.db" "$@" >"$out/$name.txt"
  cat "$out/$name.txt"
}
run tables --seeds "$seeds"
run crowd --seeds "$crowd_seeds" --crowd
run camera --seeds "$camera_seeds" --camera
