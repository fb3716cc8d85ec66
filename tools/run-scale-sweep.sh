#!/usr/bin/env bash
# The completion sweep of the generated family (configs/experiments/scale.xml, 480 runs; issue
# 13), outside ctest: builds collbing (Release, into build/ unless BUILD_DIR is set), runs the
# sweep into results/scale.csv (resuming: runs already in it are not redone), then prints the
# per-cell table and writes the plots to docs/experiments/scale/.
#   tools/run-scale-sweep.sh                                  # all of it (hours on 2 cores)
#   tools/run-scale-sweep.sh --scenarios r06,r12              # the 6- and 12-robot rows
#   tools/run-scale-sweep.sh --scenarios r30 --seed-list 1,2  # fewer seeds of a larger team
# Options go to `collbing batch` after the experiment file (e.g. --jobs 2).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}

if [[ ! -x "$BUILD_DIR/apps/collbing" ]]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD_DIR" --target collbing
collbing="$BUILD_DIR/apps/collbing"

mkdir -p results docs/experiments/scale
"$collbing" batch configs/experiments/scale.xml --out results/scale.csv --resume "$@"
echo
echo "== scale =="
"$collbing" summarize results/scale.csv --markdown --plots docs/experiments/scale
cp results/scale.csv docs/experiments/scale/results.csv
