#!/usr/bin/env bash
# Reproduces docs/experiments.md: builds collbing (Release, into build/ unless BUILD_DIR is set),
# runs the seed's experimental design (configs/experiments/seed-design.xml, 1080 runs) and the
# randomized-placement sweep (random-placement.xml, 360 runs), both with DEMiR-CF, the
# centralized baseline and CBBA (the files' <allocators>), on every core, then prints the tables
# (every cell, then the allocators side by side with their ratios to the baseline)
# and writes the plots that the document shows. Rerunning resumes: runs already in a CSV are not redone (delete it to start
# again; a CSV from before the distance_m column cannot be resumed and must be deleted).
#   tools/run-experiments.sh                          # both sweeps of the document
#   tools/run-experiments.sh EXPERIMENT.xml [batch options...]
# Batch options (e.g. --jobs 2) go to `collbing batch` after the experiment file.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}

if [[ ! -x "$BUILD_DIR/apps/collbing" ]]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD_DIR" --target collbing
collbing="$BUILD_DIR/apps/collbing"

run_one() {
  local experiment=$1
  shift
  local name
  name=$(basename "$experiment" .xml)
  mkdir -p results
  "$collbing" batch "$experiment" --out "results/$name.csv" --resume "$@"
  echo
  echo "== $name =="
  "$collbing" summarize "results/$name.csv" --markdown --plots "docs/experiments/$name"
  cp "results/$name.csv" "docs/experiments/$name/results.csv"
}

if [[ $# -gt 0 ]]; then
  run_one "$@"
else
  run_one configs/experiments/seed-design.xml
  run_one configs/experiments/random-placement.xml
fi
