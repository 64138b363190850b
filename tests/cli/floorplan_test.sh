#!/usr/bin/env bash
# The committed floor plans are what `slamsim floorplan` makes from the current MJCF: one per
# world at the default slice height, or one per level listed in the world's levels.yaml.
set -eu
bin=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
n=0
check() {  # world, floor-plan stem, slice-height option
  local name=$1 stem=$2
  shift 2
  SLAMSIM_ROOT=$root "$bin" floorplan "$name" "$@" --out "$work/$name-$stem" >/dev/null
  cmp "$work/$name-$stem.pgm" "$root/worlds/$name/$stem.pgm"
  diff <(sed 's/^image: .*//' "$work/$name-$stem.yaml") \
       <(sed 's/^image: .*//' "$root/worlds/$name/$stem.yaml")
  n=$((n + 1))
}
for world in "$root"/worlds/*/; do
  name=$(basename "$world")
  if [ -f "$world/levels.yaml" ]; then
    # Lines like "  - {name: L1, height: 3.2, floorplan: floorplan_L1}".
    while read -r height stem; do
      check "$name" "$stem" --height "$height"
    done < <(sed -n 's/.*height: \([0-9.]*\), floorplan: \([A-Za-z0-9_]*\)}.*/\1 \2/p' \
               "$world/levels.yaml")
  else
    check "$name" floorplan
  fi
done
[ "$n" -ge 6 ]
echo "$n passed, 0 failed"
