#!/usr/bin/env bash
# Soak run of every law (not a CI test; soak.cpp says what it checks): STEPS contact updates per law, default 1e9,
# at low priority. Builds build/tests/soak/epc_soak if needed.
#   bash tests/soak/soak.sh [STEPS] [SEED]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${EPC_BUILD_DIR:-$root/build}
[ -f "$build/CMakeCache.txt" ] || cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target epc_soak -j"$(nproc)" >/dev/null
start=$(date +%s)
nice -n 10 "$build/tests/soak/epc_soak" "${1:-1e9}" "${2:-1}"
echo "soak: $(( $(date +%s) - start )) s"
