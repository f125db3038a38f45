#!/usr/bin/env bash
# The shared library's soname carries the ABI major of the header (libepcontact.so.<EPC_ABI_VERSION>), the soname
# link exists next to the library, and every exported symbol belongs to the version node EPCONTACT_<EPC_ABI_VERSION>.
#   soname.sh LIBRARY HEADER
set -euo pipefail
library=$1 header=$2

abi=$(sed -n 's/^#define EPC_ABI_VERSION \([0-9][0-9]*\).*/\1/p' "$header")
[ -n "$abi" ] || { echo "FAIL: no '#define EPC_ABI_VERSION <n>' in $header"; exit 1; }
soname=$(readelf -d "$library" | sed -n 's/.*Library soname: \[\(.*\)\].*/\1/p')
status=0
if [ "$soname" != "libepcontact.so.$abi" ]; then
  echo "FAIL: soname of $library is '$soname'; EPC_ABI_VERSION $abi needs libepcontact.so.$abi"; status=1
fi
if [ -n "$soname" ] && [ ! -e "$(dirname "$library")/$soname" ]; then
  echo "FAIL: no $soname next to $library (the name the dynamic loader and dlopen users look for)"; status=1
fi
wrong_node=$(nm -D --defined-only "$library" | awk -v node="EPCONTACT_$abi" \
               '$2 == "T" && $NF !~ ("@@" node "$") { print $NF }')
if [ -n "$wrong_node" ]; then
  echo "FAIL: symbols outside the version node EPCONTACT_$abi (capi/epcontact.map must follow the ABI major):"
  echo "$wrong_node"; status=1
fi
[ "$status" -eq 0 ] && echo "soname: $soname, symbols versioned EPCONTACT_$abi, EPC_ABI_VERSION $abi"
exit "$status"
