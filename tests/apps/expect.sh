#!/usr/bin/env bash
# expect.sh EXIT REGEX COMMAND...: runs COMMAND; passes when it exits with EXIT and its output
# (stdout and stderr together) matches the extended regular expression REGEX.
set -u
expected=$1 regex=$2
shift 2
out=$("$@" 2>&1)
code=$?
if [[ $code -ne $expected ]]; then
  printf 'expected exit %s, got %s\n%s\n' "$expected" "$code" "$out"
  exit 1
fi
if ! grep -Eq -- "$regex" <<<"$out"; then
  printf 'output does not match /%s/:\n%s\n' "$regex" "$out"
  exit 1
fi
echo "ok: exit $code, output matches"
