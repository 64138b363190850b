#!/usr/bin/env bash
# Before/after output identity: a change that should not change any result (a refactor, a speed
# fix) is checked by recording every output of a fixed set of runs with the old binary and with
# the new one, and comparing the two records file by file.
#
#   bash bench/output_identity.sh record [--root DIR] BIN OUTDIR
#       runs the set below with the slamsim binary BIN; OUTDIR (new or empty) gets
#       runs/<kind>/<name>/  the run directories,
#       logs/<id>.{stdout,stderr}  what each run printed (not compared: progress and wall time),
#       digests/<id>.txt  per run: the command, its exit code, a sha256 per output file,
#       record.txt  the binary, the trees, the data used and the wall time of the record.
#   bash bench/output_identity.sh compare DIR_A DIR_B
#       prints each run and file whose digest differs; exit 1 if any differs, 0 if identical.
#
# The runs (ids as in digests/):
#   scenario.NAME            `run scenarios/NAME.yaml --record-sensors`, every shipped scenario;
#   dataset.LOG.PIPELINE     `dataset` on the Freiburg logs (intel, aces) with their relations,
#                            every pipeline (those needing an IMU or a 3D lidar are refused: the
#                            refusal, exit code and message, is what is compared);
#   replay.NAME.PIPELINE     `replay` of the recordings of REPLAYED below through their own
#                            pipeline ("own") and every other one (refusals compared as above).
# Exit code 1 (an `expect:` failed) is a result like any other: recorded, never fatal.
#
# What is left out of a digest, and why (before and after are different commits by design):
# - metrics.json's "timing" block (wall clock; tests/cli/output_digest.sh drops it);
# - run.json's versions.git, the commit the binary was built from, and its copy in report.html
#   (the page shows run.json); every other byte of both files is compared.
# Paths that outputs echo (run.json "scenario", metrics.json "log" and "replay_of") are made
# the same in every record by running each command from a fixed directory with relative paths:
# scenarios from the root (scenarios/NAME.yaml), logs from the log directory (intel.clf.bz2),
# replays from OUTDIR/runs (scenario/NAME).
#
# Resources: scenario files come from ROOT (--root, default: this script's checkout); worlds
# and robots come from wherever BIN finds them (the tree it was built from, or $SLAMSIM_ROOT).
# Freiburg logs: $SLAMSIM_CARMEN_DIR, else ../shared/data/carmen beside ROOT, as the tests.
# Cost on d3df091 (2 shared cores): 52 runs, about 16 minutes and 11 GB per record (56 runs and
# 29–38 minutes on 0a89ac6, the cores shared with other work), most of the
# bytes the recorded 3D scans of the survey scenarios; delete runs/ once the digests are compared.
set -euo pipefail
export LC_ALL=C  # one sort order for file lists and digests, whatever the user's locale

script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# output_digest DIR: the tests' definition of "the same run", shared rather than copied.
# shellcheck source=../tests/cli/output_digest.sh
source "$script_dir/../tests/cli/output_digest.sh"

# The pipelines, as slam_core/src/pipelines/PipelineRegistry.cpp names them. Fixed here, not
# asked of BIN (which has no command listing them), so before and after make the same runs; a
# new pipeline is added here when its change lands.
PIPELINES=(lidar_odom ekf_le ekf_lei graph gmapping gmapping_improved lidar_odom_3d)
LOGS=(intel aces)
# Recordings replayed: graph under transport faults, lidar_odom, ekf_lei with an IMU, and the
# survey world with the 3D lidar and no pipeline of its own.
REPLAYED=(living_room_faults living_room_slam office_corridor_slam building_parking)

usage() {
  sed -n '/^#   bash bench/,/^#       prints/s/^# \{0,1\}//p' "${BASH_SOURCE[0]}" >&2
  exit 2
}
die() { echo "output_identity: $*" >&2; exit 2; }

# Globals of a record: bin, root, data, out; count of runs made.
runs_made=0

# digest_dir DIR: output_digest of DIR with the revision taken out of run.json and report.html.
# The revision is replaced in a hard-linked view of DIR (each changed file written anew, so the
# run's own files stay untouched): the hashing itself stays output_digest's.
digest_dir() {
  local dir=$1 view
  view=$(mktemp -d "$out/.view.XXXXXX")
  cp -al "$dir/." "$view/"
  python3 - "$view" <<'PY'
import html, json, os, sys
view = sys.argv[1]
run_json = os.path.join(view, "run.json")
if os.path.isfile(run_json):
    rev = json.load(open(run_json)).get("versions", {}).get("git")
    if rev is not None:
        # The exact key/value text as run.json prints it, and as report.html escapes it.
        old = '"git": ' + json.dumps(rev)
        new = '"git": "<revision>"'
        for name, a, b in (("run.json", old, new),
                           ("report.html", html.escape(old), html.escape(new))):
            path = os.path.join(view, name)
            if not os.path.isfile(path):
                continue
            data = open(path, "rb").read()
            os.remove(path)  # break the hard link before writing: the run's file stays as is
            with open(path, "wb") as f:
                f.write(data.replace(a.encode(), b.encode()))
PY
  if [ -f "$view/metrics.json" ]; then
    # output_digest prints metrics.json's hash (timing removed) as stdin's, "-": name it.
    output_digest "$view" | sed 's|  -$|  ./metrics.json (without "timing")|'
  else
    (cd "$view" && find . -type f | sort | xargs -r sha256sum)
  fi
  rm -rf "$view"
}

# run_case ID CWD RUN_DIR ARGS...: runs BIN ARGS in CWD, writes digests/ID.txt. RUN_DIR is the
# absolute path of the run directory the command writes; where ARGS name it so, the digest's
# command line shows OUT instead (OUTDIR differs between records).
run_case() {
  local id=$1 cwd=$2 run_dir=$3 code=0
  shift 3
  runs_made=$((runs_made + 1))
  (cd "$cwd" && "$bin" "$@") >"$out/logs/$id.stdout" 2>"$out/logs/$id.stderr" || code=$?
  local shown=("$@")
  shown=("${shown[@]//"$run_dir"/OUT}")
  {
    echo "command: slamsim ${shown[*]}"
    echo "exit: $code"
    if [ -d "$run_dir" ]; then
      digest_dir "$run_dir"
    else
      # Nothing written (bad input, a refused pipeline): the message is the output.
      sed 's/^/stderr: /' "$out/logs/$id.stderr"
    fi
  } >"$out/digests/$id.txt"
  echo "$(printf '%3d' "$runs_made") $id: exit $code"
}

record() {
  [ $# -eq 2 ] || usage
  [ -x "$1" ] || die "$1 is not an executable"
  bin=$(realpath "$1")
  out=$(realpath -m "$2")
  data=$(realpath -m "${SLAMSIM_CARMEN_DIR:-$root/../shared/data/carmen}")
  [ -d "$root/scenarios" ] || die "no scenarios/ in $root"
  for log in "${LOGS[@]}"; do
    if [ ! -f "$data/$log.clf.bz2" ] || [ ! -f "$data/$log.relations" ]; then
      die "no $log.clf.bz2 and $log.relations in $data (set SLAMSIM_CARMEN_DIR)"
    fi
  done
  # A record is only ever written whole into a fresh directory: no stale run can mix in.
  if [ -e "$out" ] && [ -n "$(ls -A "$out")" ]; then die "$out exists and is not empty"; fi
  mkdir -p "$out"/{runs/scenario,runs/dataset,runs/replay,logs,digests}
  local start=$SECONDS

  local scenario name
  for scenario in "$root"/scenarios/*.yaml; do
    name=$(basename "$scenario" .yaml)
    run_case "scenario.$name" "$root" "$out/runs/scenario/$name" \
      run "scenarios/$name.yaml" --out "$out/runs/scenario/$name" --record-sensors
  done

  local log pipeline
  for log in "${LOGS[@]}"; do
    for pipeline in "${PIPELINES[@]}"; do
      run_case "dataset.$log.$pipeline" "$data" "$out/runs/dataset/$log.$pipeline" \
        dataset "$log.clf.bz2" --relations "$log.relations" --pipeline "$pipeline" \
        --out "$out/runs/dataset/$log.$pipeline"
    done
  done

  local own
  for name in "${REPLAYED[@]}"; do
    [ -d "$out/runs/scenario/$name" ] || die "scenario $name wrote no run to replay"
    own=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["config"]["slam"]
                      .get("pipeline", "none"))' "$out/runs/scenario/$name/run.json")
    # Relative paths from runs/, so that metrics.json's "replay_of" is the same in every record.
    run_case "replay.$name.own" "$out/runs" "$out/runs/replay/$name.own" \
      replay "scenario/$name" --out "replay/$name.own"
    for pipeline in "${PIPELINES[@]}"; do
      [ "$pipeline" = "$own" ] && continue  # the same run as "own"
      run_case "replay.$name.$pipeline" "$out/runs" "$out/runs/replay/$name.$pipeline" \
        replay "scenario/$name" --pipeline "$pipeline" --out "replay/$name.$pipeline"
    done
  done

  local seconds=$((SECONDS - start))
  {
    echo "binary: $bin"
    echo "root: $root ($(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo 'not git'))"
    echo "carmen: $data"
    echo "SLAMSIM_ROOT: ${SLAMSIM_ROOT:-unset}"
    echo "runs: $runs_made"
    echo "wall_s: $seconds"
  } >"$out/record.txt"
  echo "recorded $runs_made runs in $seconds s wall into $out/digests"
}

compare() {
  [ $# -eq 2 ] || usage
  local d
  for d in "$1" "$2"; do [ -d "$d/digests" ] || die "$d/digests: not a record directory"; done
  python3 - "$1/digests" "$2/digests" <<'PY'
import os, sys

def read(path):
    # "command:", "exit:", "stderr:" lines keyed by their text up to ": ", hash lines by path.
    entries, stderr = {}, []
    for line in open(path, encoding="utf-8"):
        line = line.rstrip("\n")
        if line.startswith("stderr: "):
            stderr.append(line[len("stderr: "):])
        elif line.startswith(("command: ", "exit: ")):
            key, value = line.split(": ", 1)
            entries[key] = value
        elif "  " in line:
            digest, name = line.split("  ", 1)
            entries[name] = digest
        else:  # not a line this script writes: compared as it stands
            entries[line] = "(line)"
    if stderr:
        entries["stderr"] = " | ".join(stderr)
    return entries

dir_a, dir_b = sys.argv[1:]
names_a, names_b = set(os.listdir(dir_a)), set(os.listdir(dir_b))
print(f"A: {dir_a}\nB: {dir_b}")
differing = 0
for name in sorted(names_a | names_b):
    run = name[:-len(".txt")] if name.endswith(".txt") else name
    if name not in names_b or name not in names_a:
        print(f"{run}: only in {dir_a if name in names_a else dir_b}")
        differing += 1
        continue
    a, b = read(os.path.join(dir_a, name)), read(os.path.join(dir_b, name))
    lines = []
    for key in sorted(a.keys() | b.keys()):
        if key not in b:
            lines.append(f"  {key}: only in A")
        elif key not in a:
            lines.append(f"  {key}: only in B")
        elif a[key] != b[key]:
            lines.append(f"  {key}: {a[key]}  !=  {b[key]}")
    if lines:
        differing += 1
        print(f"{run}: differs")
        print("\n".join(lines))
total = len(names_a | names_b)
print(f"{total} runs compared, {differing} differ" + ("" if differing else ": identical"))
sys.exit(1 if differing else 0)
PY
}

[ $# -ge 1 ] || usage
command=$1
shift
root=$(cd "$script_dir/.." && pwd)
case $command in
  record)
    if [ "${1:-}" = "--root" ]; then
      [ $# -ge 2 ] || usage
      root=$(cd "$2" && pwd)
      shift 2
    fi
    record "$@"
    ;;
  compare) compare "$@" ;;
  *) usage ;;
esac
