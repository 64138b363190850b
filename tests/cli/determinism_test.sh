#!/usr/bin/env bash
# Same binary + scenario + seed => byte-identical gt.tum, run.json and metrics.json (its
# "timing" object, the wall-clock figures, removed); another seed is recorded as such.
set -eu
bin=$1
scenario=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" run "$scenario" --out "$work/a" >/dev/null
"$bin" run "$scenario" --out "$work/b" >/dev/null
"$bin" run "$scenario" --out "$work/c" --seed 43 >/dev/null
strip_timing() { python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d.pop("timing"); print(json.dumps(d, indent=2))' "$1"; }
cmp "$work/a/gt.tum" "$work/b/gt.tum"
cmp "$work/a/run.json" "$work/b/run.json"
cmp <(strip_timing "$work/a/metrics.json") <(strip_timing "$work/b/metrics.json")
# Only the timing block may differ in the raw metrics file.
costs=(-e wall_time_s -e real_time_factor -e cpu_time_s -e peak_rss_mb)
diff <(grep -v "${costs[@]}" "$work/a/metrics.json") <(grep -v "${costs[@]}" "$work/b/metrics.json")
# SLAM outputs too: the estimate, the map files and the overlay.
slam_scenario="$(dirname "$scenario")/living_room_slam.yaml"
"$bin" run "$slam_scenario" --out "$work/s1" >/dev/null
"$bin" run "$slam_scenario" --out "$work/s2" >/dev/null
for f in estimate.tum map.pgm map.yaml map.png overlay.png gt.tum run.json; do
  cmp "$work/s1/$f" "$work/s2/$f"
done
# ekf_lei too (stateful IMU sampling, the inertial filter), and the sensor recording.
fusion_scenario="$(dirname "$scenario")/office_corridor_slam.yaml"
"$bin" run "$fusion_scenario" --out "$work/f1" --record-sensors >/dev/null
"$bin" run "$fusion_scenario" --out "$work/f2" --record-sensors >/dev/null
for f in estimate.tum map.pgm overlay.png sensors/imu.csv sensors/encoders.csv sensors/log.clf; do
  cmp "$work/f1/$f" "$work/f2/$f"
done
# The graph back end (Ceres, loop closures), with output paths of different lengths.
"$bin" run "$slam_scenario" --set slam.pipeline=graph --out "$work/g1" >/dev/null
"$bin" run "$slam_scenario" --set slam.pipeline=graph --out "$work/graph_second_run" >/dev/null
for f in estimate.tum estimate_online.tum graph.g2o map.pgm overlay.png; do
  cmp "$work/g1/$f" "$work/graph_second_run/$f"
done
cmp <(strip_timing "$work/g1/metrics.json") <(strip_timing "$work/graph_second_run/metrics.json")
# The particle filter (seeded draws, KLD-sampling, particle snapshots) from an uncertain start.
rbpf=(--set "slam={pipeline: gmapping_improved, initial_sigma_xy: 0.1, initial_sigma_theta: 0.05}")
"$bin" run "$slam_scenario" "${rbpf[@]}" --out "$work/p1" >/dev/null
"$bin" run "$slam_scenario" "${rbpf[@]}" --out "$work/p2" >/dev/null
for f in estimate.tum estimate_online.tum particles.csv particles_initial.png particles_final.png \
         map.pgm; do
  cmp "$work/p1/$f" "$work/p2/$f"
done
cmp <(strip_timing "$work/p1/metrics.json") <(strip_timing "$work/p2/metrics.json")
# People and a cart walking through the corridor (mocap bodies placed from the time alone),
# seen by the lidar of a recorded run.
people="$(dirname "$scenario")/office_corridor_people.yaml"
"$bin" run "$people" --set duration=20 --set "expect={}" --record-sensors --out "$work/m1" >/dev/null
"$bin" run "$people" --set duration=20 --set "expect={}" --record-sensors --out "$work/m2" >/dev/null
for f in estimate.tum map.pgm gt.tum run.json sensors/log.clf sensors/slam_inputs.bin; do
  cmp "$work/m1/$f" "$work/m2/$f"
done
cmp <(strip_timing "$work/m1/metrics.json") <(strip_timing "$work/m2/metrics.json")
# The seed is echoed in run.json, so another seed gives another run.json.
! cmp -s "$work/a/run.json" "$work/c/run.json"
echo "1 passed, 0 failed"
