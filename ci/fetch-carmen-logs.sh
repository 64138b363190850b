#!/usr/bin/env bash
# Fetches the Intel Research Lab and ACES logs with their ground-truth relations from the
# Freiburg SLAM evaluation pages (CC-BY 3.0; see Kuemmerle et al. 2009) into DIR (default
# ../shared/data/carmen beside the source tree), checks their sha256 and compresses the logs.
# Tests and `slamsim dataset` look there, or wherever SLAMSIM_CARMEN_DIR points.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-${SLAMSIM_CARMEN_DIR:-$root/../shared/data/carmen}}
base=http://ais.informatik.uni-freiburg.de/slamevaluation/datasets
mkdir -p "$dir"
fetch() {  # name, log url, relations url, sha256 of the decompressed log
  local name=$1 log_url=$2 rel_url=$3 sum=$4
  if [ -f "$dir/$name.clf.bz2" ] && [ -f "$dir/$name.relations" ]; then
    echo "$name: already in $dir"; return
  fi
  curl -fsSL "$log_url" -o "$dir/$name.clf.part"
  curl -fsSL "$rel_url" -o "$dir/$name.relations.part"
  echo "$sum  $dir/$name.clf.part" | sha256sum -c -
  bzip2 -c "$dir/$name.clf.part" >"$dir/$name.clf.bz2"
  mv "$dir/$name.relations.part" "$dir/$name.relations"
  rm -f "$dir/$name.clf.part"
  echo "$name: fetched into $dir"
}
fetch intel "$base/intel.clf" "$base/intel.relations" \
  8db0ad6231b48bad4118e6a2dc78e83213b2c306be3b4ed80a90969891abfe7b
fetch aces "$base/aces.clf" "$base/aces.relations" \
  1b6a069ebbfe261f2bae8bfe1ee91426932d2b964e8c2c0927b15663a4297390
