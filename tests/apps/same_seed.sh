#!/usr/bin/env bash
# Two runs with the same seed and loss give the same completion turn, trace hash and world
# hash; a different seed gives a different trace.
set -eu
bin=$1
a=$("$bin" run --seed 7 --loss 0.3 --json | sed 's/"wall_seconds":[^,]*,//')
b=$("$bin" run --seed 7 --loss 0.3 --json | sed 's/"wall_seconds":[^,]*,//')
c=$("$bin" run --seed 8 --loss 0.3 --json | sed 's/"wall_seconds":[^,]*,//')
[[ "$a" == "$b" ]] || { echo "same seed, different runs:"; echo "$a"; echo "$b"; exit 1; }
[[ "$a" != "$c" ]] || { echo "different seeds gave the same run: $a"; exit 1; }
echo "ok: $a"
