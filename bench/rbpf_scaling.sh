#!/usr/bin/env bash
# Particle-filter cost against the number of particles, for docs/PERFORMANCE.md: a pipeline
# (default gmapping_improved) on a Freiburg log (default Intel) with particles = 10, 30, 100,
# 300, one run at a time, so the times are single-core figures. Prints, per run: wall time, scans processed per second, the
# log's real-time factor, the peak map memory of all particles together (distinct tiles) and
# per particle, the process's peak RSS, and the wall time as a ratio to N = 30 in the same run.
# Usage: bench/rbpf_scaling.sh [build/bin/slamsim] [log: intel|aces] [pipeline] [carmen dir]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
log=${2:-intel}
root=$(cd "$(dirname "$0")/.." && pwd)
pipeline=${3:-gmapping_improved}
data=${4:-${SLAMSIM_CARMEN_DIR:-$root/../shared/data/carmen}}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for n in 10 30 100 300; do
  "$bin" dataset "$data/$log.clf.bz2" --pipeline "$pipeline" --set particles=$n \
    --out "$work/$pipeline-$n" >/dev/null
done
python3 - "$work" "$log" "$pipeline" <<'PY'
import json, sys
work, log, pipeline = sys.argv[1], sys.argv[2], sys.argv[3]
print(f"| log | pipeline | particles | wall (s) | × N=30 | scans processed / s | × real time "
      f"| particles (mean) | map memory peak (MB) | per particle (MB) | peak RSS (MB) | relations (m) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
base = json.load(open(f"{work}/{pipeline}-30/metrics.json"))["timing"]["wall_time_s"]
for n in (10, 30, 100, 300):
    m = json.load(open(f"{work}/{pipeline}-{n}/metrics.json"))
    t, c = m["timing"], m["counters"]
    wall = t["wall_time_s"]
    print(f"| {log} | {pipeline} | {n} | {wall:.1f} | {wall / base:.2f} | {c['updates'] / wall:.1f} "
          f"| {t['real_time_factor']:.0f} | {c['particles_mean']:.1f} | {c['map_memory_peak_mb']:.1f} "
          f"| {c['map_memory_peak_mb'] / c['particles_mean']:.2f} | {t['peak_rss_mb']:.0f} "
          f"| {m['relations']['trans_abs_mean_m']:.4f} |")
PY
