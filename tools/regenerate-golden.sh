#!/usr/bin/env bash
# Rewrites the completed and turns columns of tests/golden/completion_times.csv by running
# every row through the collbing program. Use it only when a change is meant to alter the
# completion times, and say why in the commit message.
#   tools/regenerate-golden.sh [path/to/collbing]   (default: build/apps/collbing)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/apps/collbing}
for app in construction foraging; do
if [ "$app" = construction ]; then
  table=tests/golden/completion_times.csv
else
  table=tests/golden/${app}_completion_times.csv
fi
tmp=$(mktemp)
head -n 1 "$table" >"$tmp"
tail -n +2 "$table" | while IFS=, read -r name seed loss failures completed turns; do
  args=(run --app "$app" --json --max-turns 20000 --seed "$seed" --loss "$loss")
  for f in $failures; do args+=(--fail "$f"); done
  json=$("$bin" "${args[@]}" || true)
  c=$(sed -E 's/.*"completed":(true|false).*/\1/' <<<"$json")
  t=$(sed -E 's/.*"turns":([0-9]+).*/\1/' <<<"$json")
  echo "$name,$seed,$loss,$failures,$c,$t" >>"$tmp"
  echo "$name seed $seed: completed=$c turns=$t" >&2
done
mv "$tmp" "$table"
done
