#!/usr/bin/env bash
# The function table epc_api is append-only and each group of entries is marked with the version that added it:
# every entry must sit below a "/* since X.Y.Z */" marker, markers must not decrease down the struct, and none may
# name a version later than the header's own. (api_table.c checks the order of ABI 1's entries.)
#   table_markers.sh HEADER
set -euo pipefail
header=$1
major=$(sed -n 's/^#define EPC_VERSION_MAJOR \([0-9]*\).*/\1/p' "$header")
minor=$(sed -n 's/^#define EPC_VERSION_MINOR \([0-9]*\).*/\1/p' "$header")
patch=$(sed -n 's/^#define EPC_VERSION_PATCH \([0-9]*\).*/\1/p' "$header")
awk -v current=$((major * 10000 + minor * 100 + patch)) '
  function number(v,  p) { split(v, p, "."); return p[1] * 10000 + p[2] * 100 + p[3] }
  /typedef struct epc_api \{/ { inside = 1; next }
  inside && /\} epc_api;/ { inside = 0; done = 1 }
  !inside { next }
  match($0, /\/\* since [0-9]+\.[0-9]+\.[0-9]+ \*\//) {
    v = substr($0, RSTART + 9, RLENGTH - 12)
    if (number(v) < last) { printf "FAIL line %d: marker %s after %s: markers must not decrease\n", NR, v, lastv; bad = 1 }
    if (number(v) > current) { printf "FAIL line %d: marker %s is later than the header version\n", NR, v; bad = 1 }
    last = number(v); lastv = v; markers++
  }
  /\(\*[a-z_0-9]+\)/ {
    entries++
    if (!markers) { printf "FAIL line %d: table entry before any \"since\" marker: %s\n", NR, $0; bad = 1 }
  }
  END {
    if (!done) { print "FAIL: no typedef struct epc_api { ... } epc_api; in the header"; exit 1 }
    if (bad) exit 1
    printf "table_markers: %d entries under %d version marker(s), the latest %s\n", entries, markers, lastv
  }' "$header"
