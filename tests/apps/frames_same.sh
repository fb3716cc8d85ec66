#!/usr/bin/env bash
# A run with frames has the same completion turn and trace hash as one without, and writes the
# expected number of PNG frames of the asked size.
set -eu
bin=$1 dir=$2
rm -rf "$dir"
plain=$("$bin" run --seed 3 --max-turns 400 --json | sed 's/"wall_seconds":[^,]*,//') || true
framed=$("$bin" run --seed 3 --max-turns 400 --json --frames "$dir" --frame-every 100 \
           --frame-size 320x240 2>/dev/null | sed 's/"wall_seconds":[^,]*,//') || true
[[ "$plain" == "$framed" ]] || { echo "frames changed the run:"; echo "$plain"; echo "$framed"; exit 1; }
count=$(ls "$dir"/frame_*.png | wc -l)
# Turns 0, 100, 200, 300, 400.
[[ $count -eq 5 ]] || { echo "expected 5 frames, found $count"; ls "$dir"; exit 1; }
header=$(od -An -tx1 -N24 "$dir/frame_000400.png" | tr -d ' \n')
[[ ${header:0:16} == 89504e470d0a1a0a ]] || { echo "not a PNG: $header"; exit 1; }
[[ ${header:32:16} == 00000140000000f0 ]] || { echo "not 320x240: $header"; exit 1; }
echo "ok: $count frames, run unchanged"
