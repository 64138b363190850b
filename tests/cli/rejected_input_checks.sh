# Sourced by the tests of rejected inputs (bad scenarios, logs, studies). Sourcing makes a
# scratch folder $work, removed on exit, whose out* entries are the outputs a rejected command
# must not leave behind: point every --out there.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
count=0

# check NAME EXPECTED COMMAND...: COMMAND must exit with 2 and print exactly one line on stderr,
# containing EXPECTED, and write nothing: neither its output folder nor the staging folder
# (out.partial-PID) beside it. The command's stderr stays in $work/stderr for further checks.
check() {
  local name=$1 expected=$2
  shift 2
  count=$((count + 1))
  "$@" >"$work/stdout" 2>"$work/stderr"
  local code=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [ "$code" -ne 2 ]; then
    echo "FAIL $name: exit $code, expected 2"; cat "$work/stderr"; failures=$((failures + 1))
  elif [ "$lines" -ne 1 ]; then
    echo "FAIL $name: $lines lines on stderr, expected one:"; cat "$work/stderr"; failures=$((failures + 1))
  elif ! grep -qF -- "$expected" "$work/stderr"; then
    echo "FAIL $name: message lacks '$expected':"; cat "$work/stderr"; failures=$((failures + 1))
  elif ls "$work" | grep -q '^out'; then
    # Removed, so that the next case is not blamed for it.
    echo "FAIL $name: output was written"; failures=$((failures + 1)); rm -rf "$work"/out*
  else
    echo "ok   $name: $(cat "$work/stderr")"
  fi
}

# The text that a case file's "# expect: " line says its rejection must contain.
expected_message() {
  sed -n 's/^# expect: //p' "$1" | head -n 1
}

# check_case_files SUBCOMMAND DIR: each DIR/*.yaml, run as `$bin SUBCOMMAND FILE` (the caller
# sets bin to the slamsim binary), must be rejected with its expected message, which must also
# name the file and the line of the offending key.
check_case_files() {
  local subcommand=$1 dir=$2 f
  for f in "$dir"/*.yaml; do
    check "$(basename "$f")" "$(expected_message "$f")" "$bin" "$subcommand" "$f" --out "$work/out"
    if ! grep -q "$(basename "$f"):[0-9]" "$work/stderr"; then
      echo "FAIL $(basename "$f"): message lacks file:line"; failures=$((failures + 1))
    fi
  done
}

# The tally, as the script's last command: its status is the test's.
summarize_checks() {
  echo "$((count - failures)) passed, $failures failed"
  [ "$failures" -eq 0 ]
}
