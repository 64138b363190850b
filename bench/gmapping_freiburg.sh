#!/usr/bin/env bash
# The particle filters on the Freiburg logs for docs/RESULTS.md: gmapping, gmapping_improved
# (KLD-sampling when selective resampling triggers, the default), gmapping_improved with
# kld.schedule=alternate, and both filters with online_pose=weighted_mean, on Intel and ACES,
# seeds 0-2, two runs at a time. Prints the
# relations error (Kuemmerle et al. 2009, mean absolute translation) of the final path and of
# the online poses per seed and their mean. Times are not reported here (runs share the cores):
# bench/rbpf_scaling.sh measures speed.
# Usage: bench/gmapping_freiburg.sh [build/bin/slamsim] [carmen dir]
set -euo pipefail
bin=$(realpath "${1:-build/bin/slamsim}")
root=$(cd "$(dirname "$0")/.." && pwd)
data=${2:-${SLAMSIM_CARMEN_DIR:-$root/../shared/data/carmen}}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
variants=("gmapping|gmapping|" "gmapping_improved|gmapping_improved|"
          "gmapping_improved_alternate|gmapping_improved|kld.schedule=alternate"
          "gmapping_mean|gmapping|online_pose=weighted_mean"
          "gmapping_improved_mean|gmapping_improved|online_pose=weighted_mean")
jobs=()
for log in intel aces; do
  for v in "${variants[@]}"; do
    IFS='|' read -r name pipeline set <<<"$v"
    for seed in 0 1 2; do
      jobs+=("$log $name $pipeline $seed ${set:--}")  # "-": no setting (xargs joins lines ending in a blank)
    done
  done
done
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 bash -c '
  log=$0; name=$1; pipeline=$2; seed=$3; set=$4
  extra=(); [ "$set" != "-" ] && extra=(--set "$set")
  "'"$bin"'" dataset "'"$data"'/$log.clf.bz2" --pipeline "$pipeline" --seed "$seed" "${extra[@]}" \
    --out "'"$work"'/$log-$name-$seed" >/dev/null'
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
print("| log | pipeline | final, seeds 0 / 1 / 2 (m) | final mean (m) | online, seeds 0 / 1 / 2 (m) | online mean (m) | particles (mean) | resamplings |")
print("|---|---|---|---|---|---|---|---|")
for log in ("intel", "aces"):
    for name in ("gmapping", "gmapping_improved", "gmapping_improved_alternate",
                 "gmapping_mean", "gmapping_improved_mean"):
        ms = [json.load(open(f"{work}/{log}-{name}-{s}/metrics.json")) for s in (0, 1, 2)]
        final = [m["relations"]["trans_abs_mean_m"] for m in ms]
        online = [m["relations_online"]["trans_abs_mean_m"] for m in ms]
        parts = sum(m["counters"]["particles_mean"] for m in ms) / 3
        res = sum(m["counters"]["resamplings"] for m in ms) / 3
        f = " / ".join(f"{v:.4f}" for v in final)
        o = " / ".join(f"{v:.4f}" for v in online)
        print(f"| {log} | {name} | {f} | {sum(final) / 3:.4f} | {o} | {sum(online) / 3:.4f} | {parts:.1f} | {res:.0f} |")
PY
