#!/usr/bin/env bash
# `slamsim dataset` on the Freiburg logs, relations metric (mean absolute translational error):
# lidar_odom (no loop closure) must beat the published scan-matching baseline of Kuemmerle et
# al. (Intel < 0.220 m, ACES < 0.173 m); graph (loop closure) must reach Cartographer's figures
# of Hess et al. 2016, Table II (Intel <= 0.0229 m, ACES <= 0.0375 m), with the relations found
# beside the log; gmapping_improved (particle filter, 30 particles, seed 0) must beat the
# original OpenSLAM GMapping's final path on this kind of machine (ROS defaults: Intel 0.039 m,
# ACES 0.050 m), and with online_pose=weighted_mean (which changes nothing but the online poses)
# its online poses must reach Intel 0.070 m and ACES 0.060 m. Every run scores every relation,
# each stamp matched exactly. Bad input, the other log's relations among it, gives exit 2 and
# no output.
# Logs: $SLAMSIM_CARMEN_DIR, else ../shared/data/carmen beside the source tree.
set -u
bin=$1
root=$2
data=${SLAMSIM_CARMEN_DIR:-$root/../shared/data/carmen}
if [ ! -f "$data/intel.clf.bz2" ]; then
  echo "no Freiburg logs in $data (run ci/fetch-carmen-logs.sh or set SLAMSIM_CARMEN_DIR)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passed=0
# pipeline:log:final path bar[:online bar:--set]
for spec in lidar_odom:intel:0.220 lidar_odom:aces:0.173 graph:intel:0.0229 graph:aces:0.0375 \
            gmapping_improved:intel:0.039:0.070:online_pose=weighted_mean \
            gmapping_improved:aces:0.050:0.060:online_pose=weighted_mean; do
  IFS=: read -r pipeline name bar online_bar set <<<"$spec"
  out="$work/$pipeline-$name"
  extra=()
  [ -n "$set" ] && extra=(--set "$set")
  if ! "$bin" dataset "$data/$name.clf.bz2" --pipeline "$pipeline" "${extra[@]}" --out "$out" >"$out.txt"; then
    echo "FAIL $pipeline $name: exit $?"; failures=$((failures + 1)); continue
  fi
  cat "$out.txt"
  if python3 - "$out/metrics.json" "$bar" "$out/estimate.tum" "$online_bar" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
bar = float(sys.argv[2])
r = m["relations"]
lines = sum(1 for _ in open(sys.argv[3]))
match = m["relations_match"]
ok = (r["missing"] == 0 and match["used"] == match["in_file"] and match["max_stamp_offset_s"] == 0
      and r["trans_abs_mean_m"] <= bar and lines == m["scans"])
print(f"  {m['pipeline']}: relations {r['trans_abs_mean_m']:.4f} +- {r['trans_abs_std_m']:.4f} m (bar {bar}), {lines} poses")
if sys.argv[4]:
    online = m["relations_online"]["trans_abs_mean_m"]
    ok = ok and online <= float(sys.argv[4])
    print(f"  {m['pipeline']}: online relations {online:.4f} m (bar {sys.argv[4]})")
sys.exit(0 if ok else 1)
PY
  then passed=$((passed + 1)); else echo "FAIL $pipeline $name above the bar"; failures=$((failures + 1)); fi
done

bad() {  # description, expected text, command...
  local what=$1 text=$2
  shift 2
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local code=$?
  if [ "$code" -ne 2 ] || [ "$(wc -l <"$work/err.txt")" -ne 1 ] || ! grep -qF -- "$text" "$work/err.txt" || [ -e "$work/bad" ]; then
    echo "FAIL $what (exit $code):"; cat "$work/err.txt"; failures=$((failures + 1))
  else
    echo "ok   $what: $(cat "$work/err.txt")"; passed=$((passed + 1))
  fi
}
printf 'ODOM 0 0 0 0 0 0 1.0 host 0\nFLASER 180 1 2 3\n' >"$work/broken.clf"
bad "missing log" "cannot read" "$bin" dataset "$work/none.clf" --out "$work/bad"
bad "malformed log" "broken.clf:2" "$bin" dataset "$work/broken.clf" --out "$work/bad"
bad "unknown pipeline" "unknown pipeline" "$bin" dataset "$data/aces.clf.bz2" --pipeline magic --out "$work/bad"
bad "unknown matcher" "matcher" "$bin" dataset "$data/aces.clf.bz2" --matcher magic --out "$work/bad"
bad "pipeline needing an IMU" "needs an IMU" "$bin" dataset "$data/aces.clf.bz2" --pipeline ekf_lei --out "$work/bad"
bad "bad particle count" "particles" "$bin" dataset "$data/aces.clf.bz2" --pipeline gmapping --set particles=0 --out "$work/bad"
bad "bad KLD schedule" "kld.schedule" "$bin" dataset "$data/aces.clf.bz2" --pipeline gmapping_improved --set kld.schedule=often --out "$work/bad"
bad "bad online pose" "online_pose" "$bin" dataset "$data/aces.clf.bz2" --pipeline gmapping_improved --set online_pose=mean --out "$work/bad"
bad "KLD key on gmapping" "kld" "$bin" dataset "$data/aces.clf.bz2" --pipeline gmapping --set kld.epsilon=0.1 --out "$work/bad"
bad "bad pipeline setting" "loop_closure.threshold" "$bin" dataset "$data/aces.clf.bz2" --pipeline graph --set loop_closure.threshold=2 --out "$work/bad"
bad "missing relations" "cannot read" "$bin" dataset "$data/aces.clf.bz2" --relations "$work/none" --out "$work/bad"
bad "relations of another log" "intel.relations: 0 of 2984 relations name scans of" \
  "$bin" dataset "$data/aces.clf.bz2" --relations "$data/intel.relations" --out "$work/bad"
bad "--matcher on a pipeline without one" "pipeline gmapping has no scan-matcher setting" \
  "$bin" dataset "$data/aces.clf.bz2" --pipeline gmapping --matcher icp --out "$work/bad"
echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
