#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang, AddressSanitizer and UndefinedBehaviorSanitizer
# into their own build folder, and runs each for SECONDS (default 25) from a seed corpus of the
# shipped configuration files and test data, with the format's dictionary (fuzz/dict/). Fails on any crash, leak, timeout (an input taking
# more than 10 s) or out-of-memory (more than 2 GB). Prints the executions per target.
#   tools/run-fuzzers.sh [SECONDS] [TARGET...]       e.g. tools/run-fuzzers.sh 25
# Environment: BUILD_DIR (default build-fuzz), CXX (default clang++-14), FUZZ_JOBS (build jobs, 2).
# A crashing input is kept as BUILD_DIR/artifacts/TARGET/crash-*; rerun it with
#   BUILD_DIR/fuzz/fuzz_TARGET BUILD_DIR/artifacts/TARGET/crash-...
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-25}
shift || true
build=${BUILD_DIR:-build-fuzz}
all=(environment agents cost_functions goal_model role_model experiment batch_csv command_line)
if [[ $# -gt 0 ]]; then targets=("$@"); else targets=("${all[@]}"); fi

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# Debug keeps the asserts (a broken invariant is a finding too); -O1 keeps the fuzzer fast.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 \
  -DCMAKE_CXX_COMPILER="${CXX:-clang++-14}" "${launcher[@]}" -DCOLLBING_BUILD_FUZZERS=ON \
  -DCOLLBING_BUILD_TESTS=OFF -DCOLLBING_BUILD_RENDER=OFF >/dev/null
cmake --build "$build" -j "${FUZZ_JOBS:-2}" --target "${targets[@]/#/fuzz_}"

# Seed corpus: the shipped files and the tests' data, by loader.
seeds() {
  case $1 in
    environment) echo configs/CollBingEnvironment.xml configs/experiments/random-placement-environment.xml tests/apps/data/malformed-environment.xml tests/apps/data/huge-arena.xml ;;
    agents) echo configs/CollBing-Agents.xml ;;
    cost_functions) echo configs/CollBing-CostFunctions.xml tests/apps/data/unknown-cost.xml ;;
    goal_model) echo configs/CollBingGoals.xml tests/organization/data/bad-goals.xml ;;
    role_model) echo configs/CollBingRoles.xml ;;
    experiment) echo configs/experiments/seed-design.xml configs/experiments/random-placement.xml configs/experiments/smoke.xml ;;
    *) ;;
  esac
}

failed=()
summary=()
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"       # grows from run to run
  artifacts="$build/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  shopt -s nullglob
  # shellcheck disable=SC2046
  cp $(seeds "$t") fuzz/corpus/"$t"/* "$corpus"/
  shopt -u nullglob
  log="$build/fuzz-$t.log"
  echo "== fuzz_$t for ${seconds} s"
  if ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
     UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=16384 -dict="fuzz/dict/$t.dict" -print_final_stats=1 \
       -artifact_prefix="$artifacts/" "$corpus" >"$log" 2>&1; then
    runs=$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+)/\1/p' "$log" | tail -n 1)
    summary+=("$(printf '%-15s %10s executions in %s s' "$t" "${runs:-?}" "$seconds")")
  else
    failed+=("$t")
    summary+=("$(printf '%-15s FAILED (see %s)' "$t" "$log")")
    grep -E "ERROR|SUMMARY|runtime error|Test unit written" "$log" | head -n 20 || true
  fi
done
echo
echo "== fuzzing summary"
printf '%s\n' "${summary[@]}"
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz targets that failed: ${failed[*]}"
  exit 1
fi
