#!/usr/bin/env bash
# The ABI guard: compares the public ABI of the library just built with the committed baseline of its ABI major,
# tests/abi/baseline/epcontact-abi<EPC_ABI_VERSION>.dump, and fails on any binary or source incompatibility
# (abi-compliance-checker). An incompatible change therefore needs EPC_ABI_VERSION bumped, which makes this test
# look for a new baseline: create it with tests/abi/update_baseline.sh (see tests/abi/README.md).
#   abi_check.sh DEBUG_LIBRARY PUBLIC_HEADER_DIR BASELINE_DIR WORK_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
library=$(realpath -m "$1") headers=$(realpath -m "$2") baselines=$(realpath -m "$3") work=$(realpath -m "$4")
header=$headers/epcontact.h
abi=$(sed -n 's/^#define EPC_ABI_VERSION \([0-9][0-9]*\).*/\1/p' "$header")
version=$(sed -n 's/^#define EPC_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9]*\).*/\2/p' "$header" | paste -sd.)
baseline=$baselines/epcontact-abi$abi.dump
if [ ! -f "$baseline" ]; then
  echo "FAIL: no ABI baseline for EPC_ABI_VERSION $abi: $baseline is missing."
  echo "      After bumping EPC_ABI_VERSION, run tests/abi/update_baseline.sh <build-dir> and commit the new dump."
  exit 1
fi
command -v abi-compliance-checker >/dev/null || { echo "FAIL: abi-compliance-checker not found"; exit 1; }
mkdir -p "$work"
cd "$work" # abi-compliance-checker writes its logs/ into the current directory
"$here/abi_dump.sh" "$library" "$headers" "$work/current.dump" "$version"

set +e
abi-compliance-checker -l epcontact -old "$baseline" -new "$work/current.dump" \
  -report-path "$work/compat_report.html" >"$work/checker.log" 2>&1
verdict=$?
set -e
grep -E "compatibility|problems" "$work/checker.log" || true
case $verdict in
  0) echo "abi_check: compatible with the ABI $abi baseline ($(basename "$baseline"))" ;;
  1) echo "FAIL: incompatible with the ABI $abi baseline. The problems:"
     # The XML report lists each problem with the type or symbol it affects; the HTML one is in $work.
     abi-compliance-checker -l epcontact -old "$baseline" -new "$work/current.dump" -xml -stdout -quiet 2>/dev/null |
       grep -E '<(type|symbol) name=|<change|<problem id=' | grep -v '<affected' | sed 's/^ */  /' | head -n 60
     echo "Report: $work/compat_report.html"
     echo "Either restore compatibility, or bump EPC_ABI_VERSION (capi/include/epcontact/epcontact.h and"
     echo "capi/epcontact.map) and create the new baseline with tests/abi/update_baseline.sh (tests/abi/README.md)." ;;
  *) echo "FAIL: abi-compliance-checker could not compare (exit $verdict):"; cat "$work/checker.log" ;;
esac
exit $(( verdict == 0 ? 0 : 1 ))
