#!/usr/bin/env bash
# `slamsim --help`, `slamsim list` and argument errors behave as documented.
set -u
bin=$1
failures=0
expect() {  # description, wanted exit code, text the output must contain, command...
  local what=$1 code=$2 text=$3
  shift 3
  local out
  out=$("$@" 2>&1)
  local got=$?
  if [ "$got" -ne "$code" ]; then
    echo "FAIL $what: exit $got, expected $code"; failures=$((failures + 1))
  elif ! grep -qF -- "$text" <<<"$out"; then
    echo "FAIL $what: output lacks '$text':"; echo "$out"; failures=$((failures + 1))
  else
    echo "ok   $what"
  fi
}
expect "--help" 0 "run" "$bin" --help
expect "run --help" 0 "--set" "$bin" run --help
expect "list shows scenarios" 0 "scenarios/living_room_loop.yaml" "$bin" list
expect "list shows worlds" 0 "office_corridor" "$bin" list
expect "list shows robots" 0 "mecanum" "$bin" list
expect "no subcommand" 2 "error:" "$bin"
expect "run without --out" 2 "--out" "$bin" run scenarios/living_room_loop.yaml
expect "floorplan of unknown world" 2 "unknown world 'attic'" "$bin" floorplan attic
echo "$((8 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
