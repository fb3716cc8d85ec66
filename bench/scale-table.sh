#!/usr/bin/env bash
# Issue 18's table in one command: the mission at 6, 60, 600 and 6,000 robots against the
# targets (docs/performance.md, "Latest"), each row measured by mission_bench in one process
# with its bare Box2D replay, then unlimited range, then one thread against two.
#   bench/scale-table.sh [BUILD_DIR]      # default build/; about 4 minutes on a quiet core
# Run it on a quiet machine: the wall columns carry any other load (the CPU columns less so).
set -euo pipefail
cd "$(dirname "$0")/.."
bench="${1:-build}/bench/mission_bench"
if [[ ! -x "$bench" ]]; then
  echo "scale-table.sh: $bench not found; build first (cmake --build ${1:-build})" >&2
  exit 2
fi
table() { grep -E '^\|' || true; }
echo "## 5 m range, 600 turns"
"$bench" --robots 6 --robots 60 --robots 600 --robots 6000 --range 5 --runs 1 | table
echo
echo "## 6,000 robots with DPTSS bounds 8/8 (an agents-file setting, off by default)"
"$bench" --robots 6000 --range 5 --runs 1 --schedule-tasks 8 --schedule-agents 8 | table
echo
echo "## unlimited range, 600 turns (4 GiB limit)"
"$bench" --robots 60 --robots 600 --range 0 --runs 1 | table
echo
echo "## one thread against two, same process"
"$bench" --threads 1 --threads 2 --robots 600 --runs 3 | table
"$bench" --threads 1 --threads 2 --robots 6000 --turns 120 --runs 1 | table
