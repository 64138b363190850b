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
expect "list shows scenarios" 0 "living_room_loop" "$bin" list
expect "list shows worlds" 0 "office_corridor" "$bin" list
expect "list shows robots" 0 "mecanum" "$bin" list
expect "no subcommand" 2 "error:" "$bin"
expect "run without --out" 2 "--out" "$bin" run scenarios/living_room_loop.yaml
expect "floorplan of unknown world" 2 "unknown world 'attic'" "$bin" floorplan attic
expect "dataset --help lists the pipelines" 0 "graph" "$bin" dataset --help

# From another directory, `run` takes the names `list` prints.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
expect "run a listed name from elsewhere" 0 "living_room_loop" \
  "$bin" run living_room_loop --set duration=1 --set expect={} --out "$work/a"
# An existing output directory is refused (one line, nothing touched) unless --force.
touch "$work/a/keep"
expect "existing --out refused" 2 "pass --force" "$bin" run living_room_loop --set duration=1 --set expect={} --out "$work/a"
[ -e "$work/a/keep" ] || { echo "FAIL existing --out was touched"; failures=$((failures + 1)); }
expect "--force replaces it" 0 "living_room_loop" \
  "$bin" run living_room_loop --set duration=1 --set expect={} --out "$work/a" --force
[ ! -e "$work/a/keep" ] && [ -e "$work/a/run.json" ] ||
  { echo "FAIL --force did not replace the directory"; failures=$((failures + 1)); }
# A typo in an override is blamed on the override, not on the scenario file.
expect "--set typo names the override" 2 "--set rout.speed=0.5: rout: unknown key" \
  "$bin" run living_room_loop --set rout.speed=0.5 --out "$work/b"
# With stderr redirected, plain progress lines (no carriage returns).
"$bin" run living_room_loop --set duration=5 --set expect={} --out "$work/c" 2>"$work/progress" >/dev/null
if [ "$(grep -c '^progress: ' "$work/progress")" -ge 5 ] && ! grep -q $'\r' "$work/progress"; then
  echo "ok   progress lines when redirected"
else
  echo "FAIL progress lines when redirected:"; cat "$work/progress"; failures=$((failures + 1))
fi
echo "$((16 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
