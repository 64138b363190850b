#!/usr/bin/env bash
# Every malformed world or robot file in DIR must give exit code 2, exactly one line on stderr
# containing the expected text and the broken file's path, and no output at all (no output
# directory, no staging folder, no file in the working directory such as MUJOCO_LOG.TXT).
#
# A case is a folder that mirrors the part of a resource root it breaks (worlds/<name>/...,
# robots/<name>/...) plus a file `expect`:
#   expect: TEXT          the one stderr line must contain TEXT
#   scenario: NAME        shipped scenario to run (default living_room_slam)
#   set: KEY=VALUE        extra --set override (repeatable)
#   command: floorplan W  run `slamsim floorplan W` instead of the scenario
# The case's files are laid over a copy of the real robots/, worlds/ and scenarios/, which
# becomes $SLAMSIM_ROOT for the run.
set -u
dir=$1
src=$2  # the source tree, whose resources are copied
bin=${SLAMSIM:?SLAMSIM must name the slamsim binary}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")  # runs start in an empty folder
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
count=0

# One copy of the real resources; each case's root hard-links it and replaces (never writes
# through) the files the case breaks.
pristine=$work/pristine
mkdir -p "$pristine"
cp -r "$src/robots" "$src/worlds" "$src/scenarios" "$pristine/"

for case_dir in "$dir"/*/; do
  name=$(basename "$case_dir")
  count=$((count + 1))
  root=$work/root
  rm -rf "$root" "$work/cwd" "$work"/out*
  cp -al "$pristine" "$root"
  mkdir -p "$work/cwd"
  broken=""
  while IFS= read -r f; do
    f=${f#./}
    mkdir -p "$root/$(dirname "$f")"
    rm -f "$root/$f"
    cp "$case_dir/$f" "$root/$f"
    broken=${broken:-$f}
  done < <(cd "$case_dir" && find . -type f ! -name expect | sort)
  expected=$(sed -n 's/^expect: //p' "$case_dir/expect" | head -n 1)
  scenario=$(sed -n 's/^scenario: //p' "$case_dir/expect" | head -n 1)
  command=$(sed -n 's/^command: //p' "$case_dir/expect" | head -n 1)
  args=()
  while IFS= read -r s; do args+=(--set "$s"); done < <(sed -n 's/^set: //p' "$case_dir/expect")
  if [ -z "$expected" ] || [ -z "$broken" ]; then
    echo "FAIL $name: the case needs an 'expect:' line and a broken file"; failures=$((failures + 1))
    continue
  fi
  if [ -n "$command" ]; then
    # shellcheck disable=SC2086  # the command's words are meant to split
    (cd "$work/cwd" && SLAMSIM_ROOT=$root "$bin" $command --out "$work/out_plan") \
      >"$work/stdout" 2>"$work/stderr"
  else
    # A short duration: a case that wrongly passes validation must not run for minutes.
    (cd "$work/cwd" && SLAMSIM_ROOT=$root "$bin" run "$root/scenarios/${scenario:-living_room_slam}.yaml" \
      --out "$work/out" --set duration=1 "${args[@]}") >"$work/stdout" 2>"$work/stderr"
  fi
  code=$?
  lines=$(wc -l <"$work/stderr")
  if [ "$code" -ne 2 ]; then
    echo "FAIL $name: exit $code, expected 2:"; head -n 5 "$work/stderr"; failures=$((failures + 1))
  elif [ "$lines" -ne 1 ]; then
    echo "FAIL $name: $lines lines on stderr, expected one:"; cat "$work/stderr"; failures=$((failures + 1))
  elif ! grep -qF -- "$expected" "$work/stderr"; then
    echo "FAIL $name: message lacks '$expected':"; cat "$work/stderr"; failures=$((failures + 1))
  elif ! grep -qF -- "$broken" "$work/stderr"; then
    echo "FAIL $name: message does not name $broken:"; cat "$work/stderr"; failures=$((failures + 1))
  elif ls "$work" | grep -q '^out' || [ -n "$(ls -A "$work/cwd")" ] || [ -s "$work/stdout" ]; then
    echo "FAIL $name: output was written:"; ls -A "$work" "$work/cwd"; cat "$work/stdout"
    failures=$((failures + 1))
  else
    echo "ok   $name: $(sed "s|$root/||g" "$work/stderr")"
  fi
done

echo "$((count - failures)) passed, $failures failed"
[ "$count" -gt 0 ] && [ "$failures" -eq 0 ]
