#!/usr/bin/env bash
# The committed floor plans are what `slamsim floorplan` makes from the current MJCF.
set -eu
bin=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
n=0
for world in "$root"/worlds/*/; do
  name=$(basename "$world")
  SLAMSIM_ROOT=$root "$bin" floorplan "$name" --out "$work/$name" >/dev/null
  cmp "$work/$name.pgm" "$world/floorplan.pgm"
  diff <(sed 's/^image: .*//' "$work/$name.yaml") <(sed 's/^image: .*//' "$world/floorplan.yaml")
  n=$((n + 1))
done
echo "$n passed, 0 failed"
