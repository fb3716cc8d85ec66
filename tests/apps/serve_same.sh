#!/usr/bin/env bash
# A run served to the browser (--serve, started at once, as fast as possible, no page
# watching) is the same run as a plain one: same completion turn, trace hash and world hash.
set -eu
bin=$1
plain=$("$bin" run --seed 4 --loss 0.2 --max-turns 500 --json | sed 's/"wall_seconds":[^,]*,//') || true
served=$("$bin" run --seed 4 --loss 0.2 --max-turns 500 --json --serve 0 --start --speed 0 \
           --linger 0 2>/dev/null | sed 's/"wall_seconds":[^,]*,//') || true
[[ -n "$plain" && "$plain" == "$served" ]] || { echo "--serve changed the run:"; echo "$plain"; echo "$served"; exit 1; }
echo "ok: $served"
