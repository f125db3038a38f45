#!/usr/bin/env bash
# Creates the ABI baseline of the current ABI major, tests/abi/baseline/epcontact-abi<EPC_ABI_VERSION>.dump, from a
# configured build tree (it builds the debug copy of the library there first). Commit the dump it writes.
#
#   tests/abi/update_baseline.sh BUILD_DIR           after bumping EPC_ABI_VERSION: records the new ABI
#   tests/abi/update_baseline.sh --force BUILD_DIR   overwrites the baseline of the current ABI: only while that
#                                                    ABI has never been released (see tests/abi/README.md)
set -euo pipefail
force=0
if [ "${1:-}" = "--force" ]; then force=1; shift; fi
[ $# -eq 1 ] || { sed -n '2,8p' "$0"; exit 2; }
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
headers=$here/../../capi/include/epcontact
header=$headers/epcontact.h
abi=$(sed -n 's/^#define EPC_ABI_VERSION \([0-9][0-9]*\).*/\1/p' "$header")
version=$(sed -n 's/^#define EPC_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9]*\).*/\2/p' "$header" | paste -sd.)
baseline=$here/baseline/epcontact-abi$abi.dump

if [ -f "$baseline" ] && [ "$force" -eq 0 ]; then
  echo "update_baseline: $baseline exists. It records the first release of ABI $abi, which every later build of"
  echo "ABI $abi must stay compatible with: an incompatible change needs EPC_ABI_VERSION bumped instead."
  echo "Pass --force only if ABI $abi has never been released."
  exit 1
fi
cmake --build "$build" --target epcontact_abi_debug
library=$(find "$build/tests/abi/abi-debug" -name "libepcontact.so.$abi" | head -n 1)
[ -n "$library" ] || { echo "update_baseline: no libepcontact.so.$abi under $build/tests/abi/abi-debug"; exit 1; }
mkdir -p "$here/baseline"
"$here/abi_dump.sh" "$library" "$headers" "$baseline" "$version"
echo "update_baseline: wrote $baseline ($(wc -c <"$baseline") bytes) from epcontact $version; commit it."
