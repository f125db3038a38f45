#!/usr/bin/env bash
# libepcontact.so exports the C API and nothing else: every dynamic symbol `nm -D --defined-only` lists must be a
# function named epc_* that the public header declares with EPC_API, and every such declaration must be exported.
# The only other entries allowed are the symbol-version nodes of capi/epcontact.map (EPCONTACT_<n>).
#   exports.sh LIBRARY HEADER
set -euo pipefail
library=$1 header=$2

listing=$(nm -D --defined-only "$library")
status=0
unexpected=$(awk '{ name = $NF; sub(/@.*/, "", name)
                    if ($2 == "A" && name ~ /^EPCONTACT_[0-9]+$/) next   # a version node, not a symbol
                    if ($2 != "T" || name !~ /^epc_[a-z0-9_]+$/) print $2, name }' <<<"$listing")
if [ -n "$unexpected" ]; then
  echo "FAIL: $library exports symbols other than epc_* functions (type, name):"
  echo "$unexpected"
  status=1
fi

exported=$(awk '$2 == "T" { name = $NF; sub(/@.*/, "", name); print name }' <<<"$listing" | sort -u)
# The function name is the last word before the first '(' of each EPC_API declaration.
declared=$(sed -nE 's/^[[:space:]]*EPC_API[^(]*[^a-z0-9_](epc_[a-z0-9_]+)[[:space:]]*\(.*/\1/p' "$header" | sort -u)
missing=$(comm -23 <(echo "$declared") <(echo "$exported"))
undeclared=$(comm -13 <(echo "$declared") <(echo "$exported"))
if [ -n "$missing" ]; then
  echo "FAIL: declared with EPC_API in $(basename "$header") but not exported:"; echo "$missing"; status=1
fi
if [ -n "$undeclared" ]; then
  echo "FAIL: exported but not declared with EPC_API in $(basename "$header"):"; echo "$undeclared"; status=1
fi
[ "$status" -eq 0 ] && echo "exports: $(wc -l <<<"$exported") epc_* functions, all declared, nothing else exported"
exit "$status"
