#!/usr/bin/env bash
# A dlopen user must not depend on epcontact at link time: no NEEDED entry naming epcontact (readelf -d) and no
# undefined epc_* symbol (nm -D --undefined-only); epc_get_api is resolved with dlsym at run time.
#   no_link_dependency.sh FILE...
set -euo pipefail
status=0
for file in "$@"; do
  needed=$(readelf -d "$file" | sed -n 's/.*(NEEDED).*\[\(.*\)\].*/\1/p' | paste -sd' ')
  if grep -q epcontact <<<"$needed"; then
    echo "FAIL: $(basename "$file") needs epcontact at link time: $needed"; status=1
  fi
  undefined=$(nm -D --undefined-only "$file" | awk '$NF ~ /^epc_/ { print $NF }' | paste -sd' ')
  if [ -n "$undefined" ]; then
    echo "FAIL: $(basename "$file") has undefined epcontact symbols: $undefined"; status=1
  fi
  [ "$status" -eq 0 ] && echo "no_link_dependency: $(basename "$file") needs only: $needed"
done
exit "$status"
