#!/usr/bin/env bash
# --trace writes JSON lines with every kind of event; --log-dir writes one DEMiR-CF log per
# agent with the seed's per-module logger names.
set -eu
bin=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
"$bin" run --max-turns 1200 --loss 0.3 --fail b1@300 --trace "$dir/trace.jsonl" \
  --log-dir "$dir/logs" >/dev/null || true
for type in start send lost task_state plan_start plan_stop grab drop goal_event goal_events fail incomplete; do
  grep -q "\"type\":\"$type\"" "$dir/trace.jsonl" || { echo "no '$type' record in the trace"; exit 1; }
done
head -1 "$dir/trace.jsonl" | grep -q '^{"turn":0,' || { echo "records must start with the turn"; exit 1; }
for agent in searcher1 searcher2 ac1 ac2 b1 b2; do
  [[ -s "$dir/logs/$agent.log" ]] || { echo "no log for $agent"; exit 1; }
done
grep -q "demircf.allocation\[ac1\]" "$dir/logs/ac1.log" || { echo "no allocation logger lines"; exit 1; }
grep -q "demircf.model\[ac1\]" "$dir/logs/ac1.log" || { echo "no model logger lines"; exit 1; }
echo "ok: $(wc -l <"$dir/trace.jsonl") trace records"
