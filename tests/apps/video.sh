#!/usr/bin/env bash
# --video makes a real MP4 and GIF with ffmpeg; ffprobe checks frame count, size and duration.
# Skipped (exit 77) only when ffmpeg or ffprobe is missing.
set -eu
bin=$1 dir=$2
command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null || { echo "SKIPPED: ffmpeg/ffprobe not installed (tools/setup-debian.sh installs ffmpeg)"; exit 77; }
rm -rf "$dir" && mkdir -p "$dir"
for ext in mp4 gif; do
  "$bin" run --max-turns 240 --frames "$dir/frames_$ext" --frame-every 10 --frame-size 320x240 \
    --video "$dir/run.$ext" >/dev/null 2>"$dir/$ext.log" || true
  [[ -s "$dir/run.$ext" ]] || { echo "no $dir/run.$ext:"; cat "$dir/$ext.log"; exit 1; }
  # Turns 0, 10, ..., 240: 25 frames at 30 frames per second.
  info=$(ffprobe -v error -select_streams v:0 -count_frames \
           -show_entries stream=width,height,nb_read_frames:format=duration -of csv=p=0 \
           "$dir/run.$ext" | tr '\n' ',')
  IFS=, read -r w h frames duration _ <<<"$info"
  [[ "$w" == 320 && "$h" == 240 ]] || { echo "$ext: size ${w}x${h}, expected 320x240"; exit 1; }
  [[ "$frames" == 25 ]] || { echo "$ext: $frames frames, expected 25 ($info)"; exit 1; }
  # 25 frames at 30 fps: 0.833 s (a GIF stores 1/100 s delays: 0.84 s).
  awk -v d="$duration" 'BEGIN { exit !(d >= 0.82 && d <= 0.85) }' || { echo "$ext: duration $duration s, expected 0.83"; exit 1; }
  echo "ok: run.$ext ${w}x${h}, $frames frames, $duration s"
done
