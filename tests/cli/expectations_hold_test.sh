#!/usr/bin/env bash
# Each scenario given runs to the end with every one of its expectations met (exit 0).
set -u
bin=$1
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
for scenario in "$@"; do
  name=$(basename "$scenario" .yaml)
  "$bin" run "$scenario" --out "$work/$name" >"$work/$name.log" 2>&1
  code=$?
  if [ "$code" -ne 0 ]; then
    echo "FAIL $name: exit $code"
    grep -E '^expect|^slam|error' "$work/$name.log"
    failures=$((failures + 1))
  else
    grep -E '^expect' "$work/$name.log" | sed "s/^/$name: /"
  fi
done
exit $failures
