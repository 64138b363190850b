#!/usr/bin/env bash
# slamsim replay: a recorded run's SLAM inputs through a pipeline again, without physics.
# - graph with transport faults (delays, drops): the live run's estimates, map, graph and SLAM
#   metrics, byte for byte;
# - lidar_odom on the same recording equals lidar_odom's own live run (the sensors do not
#   depend on the pipeline);
# - lidar_odom_3d: estimates, map.pcd and its distance to the world's surfaces, byte for byte;
# - bad input: no recording, a cut recording, a pipeline whose stream is missing: exit 2.
set -eu
slamsim=$1
scenarios=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
same_outputs() {  # LIVE REPLAY FILES...
  local live=$1 replay=$2
  shift 2
  for f in "$@"; do cmp "$live/$f" "$replay/$f" || fail "$replay/$f differs from $live/$f"; done
  python3 - "$live/metrics.json" "$replay/metrics.json" <<'PY' || fail "slam metrics differ"
import json, sys
a, b = (json.load(open(p))["slam"] for p in sys.argv[1:])
assert a == b, (a, b)
PY
}

# graph on the faults scenario: delayed and dropped messages arrive in the recorded order.
"$slamsim" run "$scenarios/living_room_faults.yaml" --record-sensors --out "$work/faults" \
  > "$work/live.log" 2>&1 || { cat "$work/live.log"; fail "live run"; }
"$slamsim" replay "$work/faults" --out "$work/faults_replay" > "$work/replay.log" 2>&1 ||
  { cat "$work/replay.log"; fail "replay"; }
same_outputs "$work/faults" "$work/faults_replay" estimate.tum estimate_online.tum map.pgm \
  graph.g2o gt.tum
grep -q "through graph" "$work/replay.log" || fail "the replay did not name its pipeline"

# Another pipeline on the faults recording: lidar_odom's own live run of that scenario.
"$slamsim" replay "$work/faults" --pipeline lidar_odom --out "$work/other" > /dev/null 2>&1 ||
  fail "replay with another pipeline"
"$slamsim" run "$scenarios/living_room_faults.yaml" --set slam.pipeline=lidar_odom \
  --out "$work/other_live" > /dev/null 2>&1 || true
same_outputs "$work/other_live" "$work/other" estimate.tum estimate_online.tum map.pgm

# lidar_odom_3d: the 3D scans, their truth and the map scored against the world alone.
"$slamsim" run "$scenarios/building_parking.yaml" --set duration=5 --set 'expect={}' \
  --set slam.pipeline=lidar_odom_3d --record-sensors --out "$work/3d" > /dev/null 2>&1 ||
  fail "live lidar_odom_3d"
"$slamsim" replay "$work/3d" --out "$work/3d_replay" > /dev/null 2>&1 || fail "3D replay"
same_outputs "$work/3d" "$work/3d_replay" estimate.tum estimate_online.tum map.pcd

# Bad input: one message, exit 2, nothing written.
bad() {  # EXPECTED OUT ARGS...
  local want=$1 out=$2 code=0
  shift 2
  "$slamsim" replay "$@" --out "$out" > "$work/bad.log" 2>&1 || code=$?
  [ "$code" = 2 ] || { cat "$work/bad.log"; fail "exit $code, not 2, for: $*"; }
  grep -q -- "$want" "$work/bad.log" || { cat "$work/bad.log"; fail "no '$want' for: $*"; }
  [ ! -e "$out" ] || fail "outputs left for: $*"
}
"$slamsim" run "$scenarios/living_room_slam.yaml" --set duration=2 --set 'expect={}' \
  --out "$work/unrecorded" > /dev/null 2>&1
"$slamsim" run "$scenarios/living_room_slam.yaml" --set duration=2 --set 'expect={}' \
  --record-sensors --out "$work/lo" > /dev/null 2>&1  # lidar and wheels, no IMU
bad "has no sensors/slam_inputs.bin" "$work/b1" "$work/unrecorded"
bad "is not a run directory" "$work/b2" "$work/nowhere"
bad "pipeline ekf_lei needs an IMU" "$work/b3" "$work/lo" --pipeline ekf_lei
bad "unknown pipeline" "$work/b4" "$work/lo" --pipeline nope
bad "set voxel=-1: voxel: must be in" "$work/b5" "$work/lo" --set voxel=-1
head -c 50000 "$work/lo/sensors/slam_inputs.bin" > "$work/cut.bin"
mv "$work/cut.bin" "$work/lo/sensors/slam_inputs.bin"
bad "ends early" "$work/b6" "$work/lo"
echo "replay: graph with faults, lidar_odom on its recording, lidar_odom_3d, bad input: ok"
