#!/usr/bin/env bash
# Reproduces docs/experiments.md: builds collbing (Release, into build/ unless BUILD_DIR is set),
# runs the seed's experimental design (configs/experiments/seed-design.xml, 360 runs) on every
# core, and prints the table and writes the plots that the document shows. Rerunning resumes:
# runs already in the CSV are not redone (delete it to start again).
#   tools/run-experiments.sh [EXPERIMENT.xml] [batch options...]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
experiment=${1:-configs/experiments/seed-design.xml}
shift $(( $# > 0 ? 1 : 0 ))
name=$(basename "$experiment" .xml)

if [[ ! -x "$BUILD_DIR/apps/collbing" ]]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD_DIR" --target collbing
mkdir -p results
"$BUILD_DIR/apps/collbing" batch "$experiment" --out "results/$name.csv" --resume "$@"
"$BUILD_DIR/apps/collbing" summarize "results/$name.csv" --markdown --plots "docs/experiments/$name"
