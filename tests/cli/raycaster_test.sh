#!/usr/bin/env bash
# sensors.raycaster: embree (the default) and mujoco (mj_ray, the reference) give byte-identical
# outputs: every file of a run with every sensor recorded, of a SLAM run and of a run with people
# walking past the robot. run.json differs only in the echoed choice, metrics.json only in its
# timing block (report.html shows both).
set -eu
bin=$1
scenarios=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
compare_runs() {
  local a=$1 b=$2
  (cd "$a" && find . -type f ! -name run.json ! -name metrics.json ! -name report.html | sort) >"$work/files_a"
  (cd "$b" && find . -type f ! -name run.json ! -name metrics.json ! -name report.html | sort) >"$work/files_b"
  cmp "$work/files_a" "$work/files_b"
  [ "$(wc -l <"$work/files_a")" -gt 3 ]
  while read -r f; do cmp "$a/$f" "$b/$f"; done <"$work/files_a"
  python3 - "$a" "$b" <<'PY'
import json, sys
a, b = sys.argv[1], sys.argv[2]
ra, rb = (json.load(open(f"{d}/run.json")) for d in (a, b))
assert ra["config"]["sensors"].pop("raycaster") == "embree"
assert rb["config"]["sensors"].pop("raycaster") == "mujoco"
assert ra == rb, "run.json differs beyond sensors.raycaster"
ma, mb = (json.load(open(f"{d}/metrics.json")) for d in (a, b))
ma.pop("timing"); mb.pop("timing")
assert ma == mb, "metrics.json differs beyond timing"
PY
}
# The camera casts its depth too (color: false), so every ray-cast stream is compared and no
# OpenGL context is made.
all=(--set duration=6 --set "expect={}" --set sensors.rgbd.color=false --record-sensors)
"$bin" run "$scenarios/all_sensors.yaml" "${all[@]}" --out "$work/all_embree" >/dev/null
"$bin" run "$scenarios/all_sensors.yaml" "${all[@]}" \
  --set sensors.raycaster=mujoco --out "$work/all_mujoco" >/dev/null
compare_runs "$work/all_embree" "$work/all_mujoco"
"$bin" run "$scenarios/living_room_slam.yaml" --set duration=40 --set "expect={}" --out "$work/slam_embree" >/dev/null
"$bin" run "$scenarios/living_room_slam.yaml" --set duration=40 --set "expect={}" --set sensors.raycaster=mujoco \
  --out "$work/slam_mujoco" >/dev/null
compare_runs "$work/slam_embree" "$work/slam_mujoco"
# People and a cart walking past: moving geoms tested per ray, behind their bodies' spheres.
people=(--set duration=20 --set "expect={}" --record-sensors)
"$bin" run "$scenarios/office_corridor_people.yaml" "${people[@]}" --out "$work/people_embree" >/dev/null
"$bin" run "$scenarios/office_corridor_people.yaml" "${people[@]}" --set sensors.raycaster=mujoco \
  --out "$work/people_mujoco" >/dev/null
compare_runs "$work/people_embree" "$work/people_mujoco"
echo "3 passed, 0 failed"
