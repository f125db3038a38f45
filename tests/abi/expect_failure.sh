#!/usr/bin/env bash
# Runs a command that must fail cleanly: exit with exactly EXPECTED_STATUS (a crash gives 128 + signal, so it cannot
# pass) and print output matching every one of the extended regular expressions given before `--`.
#   expect_failure.sh EXPECTED_STATUS REGEX... -- COMMAND [ARGS...]
set -uo pipefail
expected=$1; shift
patterns=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do patterns+=("$1"); shift; done
[ "${1:-}" = "--" ] || { echo "usage: expect_failure.sh STATUS REGEX... -- COMMAND..."; exit 2; }
shift
output=$("$@" 2>&1)
status=$?
printf '%s\n' "$output"
if [ "$status" -ne "$expected" ]; then
  echo "FAIL: exit status $status, expected $expected"; exit 1
fi
for pattern in "${patterns[@]}"; do
  grep -Eq -- "$pattern" <<<"$output" || { echo "FAIL: no output line matches: $pattern"; exit 1; }
done
echo "expect_failure: exit $status with the expected message"
