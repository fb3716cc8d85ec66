#!/usr/bin/env bash
# A user's path: `collbing scenario` writes two files, the same ones again for the same options,
# `collbing validate` accepts them and `collbing run` builds the tower on them.
set -eu
bin=$1 dir=$2
rm -rf "$dir"
"$bin" scenario --robots 6 --placement random --seed 1 --out "$dir/a" >/dev/null
"$bin" scenario --robots 6 --placement random --seed 1 --out "$dir/b" >/dev/null
cmp "$dir/a/environment.xml" "$dir/b/environment.xml"
cmp "$dir/a/agents.xml" "$dir/b/agents.xml"
"$bin" validate --env "$dir/a/environment.xml" --agents "$dir/a/agents.xml" | grep -q "scenario OK"
out=$("$bin" run --env "$dir/a/environment.xml" --agents "$dir/a/agents.xml")
grep -q "Tower complete" <<<"$out" || { echo "the generated scenario did not complete:"; echo "$out"; exit 1; }
echo "ok: $(head -1 <<<"$out")"
