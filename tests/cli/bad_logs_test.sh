#!/usr/bin/env bash
# Malformed CARMEN logs, relations files and command lines, and relations that do not fit the
# log (another log's, too few of them naming its scans): each must give exit 2, exactly one
# line on stderr containing the expected text, and no output directory (nothing half-written,
# no abort). Logs and relations carry their expected text in a first "# expect: " line.
set -u
bin=$1
tests=$2  # the tests/ folder
source "$(dirname "$0")/rejected_input_checks.sh"
tiny=$tests/data/logs/tiny.clf
for f in "$tests"/cli/bad_logs/*.clf; do
  check "log $(basename "$f")" "$(expected_message "$f")" \
    "$bin" dataset "$f" --out "$work/out"
done
for f in "$tests"/cli/bad_relations/*.relations; do
  check "relations $(basename "$f")" "$(expected_message "$f")" \
    "$bin" dataset "$tiny" --relations "$f" --out "$work/out"
done
check "truncated bzip2" "corrupt or truncated bzip2" \
  "$bin" dataset "$tests/cli/bad_logs/truncated.clf.bz2" --out "$work/out"
check "missing log" "cannot read" "$bin" dataset "$work/none.clf" --out "$work/out"
check "log is a directory" "cannot read" "$bin" dataset "$tests/cli" --out "$work/out"
check "missing relations" "cannot read" "$bin" dataset "$tiny" --relations "$work/none" --out "$work/out"
check "unknown pipeline" "unknown pipeline 'magic'" "$bin" dataset "$tiny" --pipeline magic --out "$work/out"
check "empty pipeline name" "unknown pipeline ''" "$bin" dataset "$tiny" --pipeline "" --out "$work/out"
check "pipeline needing an IMU" "needs an IMU" "$bin" dataset "$tiny" --pipeline ekf_lei --out "$work/out"
check "--set without =" "novalue" "$bin" dataset "$tiny" --set novalue --out "$work/out"
check "--set unknown key" "--set typo=1: typo: unknown key" "$bin" dataset "$tiny" --set typo=1 --out "$work/out"
check "--set nan" "must be a finite number" "$bin" dataset "$tiny" --pipeline graph --set loop_closure.threshold=.nan --out "$work/out"
check "--set negative radius" "loop_closure.search_radius" \
  "$bin" dataset "$tiny" --pipeline graph --set loop_closure.search_radius=-1 --out "$work/out"
check "--set huge count" "loop_closure.max_candidates" \
  "$bin" dataset "$tiny" --pipeline graph --set loop_closure.max_candidates=1e30 --out "$work/out"
# The same relations within the default tolerance are scored: the nearest scan is named.
count=$((count + 1))
if "$bin" dataset "$tiny" --relations "$tests/data/logs/tiny_rounded.relations" \
  --out "$work/scored" >"$work/stdout" 2>"$work/stderr" &&
  grep -qF "tiny_rounded.relations: 1 of 1 used" "$work/stdout" && [ -s "$work/scored/report.html" ]; then
  echo "ok   relations 0.5 ms off within the default tolerance: scored"
else
  echo "FAIL relations 0.5 ms off within the default tolerance:"; cat "$work/stdout" "$work/stderr"
  failures=$((failures + 1))
fi
rm -rf "$work/scored"
check "stamps off by more than the tolerance" "0 of 1 relations name scans" \
  "$bin" dataset "$tiny" --relations "$tests/data/logs/tiny_rounded.relations" --stamp-tolerance 0.0001 \
  --out "$work/out"
check "negative --stamp-tolerance" "--stamp-tolerance -1: must be" \
  "$bin" dataset "$tiny" --stamp-tolerance -1 --out "$work/out"
check "--stamp-tolerance nan" "--stamp-tolerance nan: must be" \
  "$bin" dataset "$tiny" --stamp-tolerance nan --out "$work/out"
check "--min-relations-used above 1" "--min-relations-used 2: must be a fraction" \
  "$bin" dataset "$tiny" --min-relations-used 2 --out "$work/out"
check "--matcher on a pipeline without one" "pipeline ekf_le has no scan-matcher setting" \
  "$bin" dataset "$tiny" --pipeline ekf_le --matcher icp --out "$work/out"
check "unknown --matcher on graph" "front_end.matcher: unknown value 'magic'" \
  "$bin" dataset "$tiny" --pipeline graph --matcher magic --out "$work/out"
check "dataset without --out" "--out" "$bin" dataset "$tiny"
check "run: missing scenario" "cannot read" "$bin" run "$work/none.yaml" --out "$work/out"
check "run: scenario is a directory" "cannot read" "$bin" run "$tests/cli" --out "$work/out"
check "run: negative seed" "--seed" "$bin" run living_room_loop --seed -3 --out "$work/out"
check "run: seed not a number" "--seed" "$bin" run living_room_loop --seed x --out "$work/out"
check "run: unknown option" "--bogus" "$bin" run living_room_loop --bogus --out "$work/out"
check "unknown subcommand" "error" "$bin" fly
summarize_checks
