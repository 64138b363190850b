#!/usr/bin/env bash
# Every malformed scenario in DIR (and a few bad command lines) must give exit code 2, exactly
# one line on stderr containing the text of its "# expect:" comment, and no output directory.
set -u
dir=$1
bin=${SLAMSIM:?SLAMSIM must name the slamsim binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

check() {  # name, expected text, command...
  local name=$1 expected=$2
  shift 2
  "$@" >"$work/stdout" 2>"$work/stderr"
  local code=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [ "$code" -ne 2 ]; then
    echo "FAIL $name: exit $code, expected 2"; failures=$((failures + 1))
  elif [ "$lines" -ne 1 ]; then
    echo "FAIL $name: $lines lines on stderr, expected one:"; cat "$work/stderr"; failures=$((failures + 1))
  elif ! grep -qF -- "$expected" "$work/stderr"; then
    echo "FAIL $name: message lacks '$expected':"; cat "$work/stderr"; failures=$((failures + 1))
  elif [ -e "$work/out" ] || ls "$work" | grep -q partial; then
    echo "FAIL $name: output was written"; failures=$((failures + 1))
  else
    echo "ok   $name: $(cat "$work/stderr")"
  fi
}

count=0
for f in "$dir"/*.yaml; do
  expected=$(sed -n 's/^# expect: //p' "$f" | head -n 1)
  check "$(basename "$f")" "$expected" "$bin" run "$f" --out "$work/out"
  # Messages must name the file and the line of the offending key.
  if ! grep -q "$(basename "$f"):[0-9]" "$work/stderr"; then
    echo "FAIL $(basename "$f"): message lacks file:line"; failures=$((failures + 1))
  fi
  count=$((count + 1))
done
check "nonexistent file" "cannot read file" "$bin" run "$work/nope.yaml" --out "$work/out"
check "directory as scenario" "cannot read file" "$bin" run "$dir" --out "$work/out"
check "bad --set" "--set route.speed=-1: route.speed: must be in (0, 2]" \
  "$bin" run "$dir/../../../scenarios/living_room_loop.yaml" --out "$work/out" --set route.speed=-1
check "malformed --set" "expected key.path=value" \
  "$bin" run "$dir/../../../scenarios/living_room_loop.yaml" --out "$work/out" --set speed
check "unknown option" "--bogus" "$bin" run "$dir/unknown_key.yaml" --out "$work/out" --bogus

echo "$((count + 5 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
