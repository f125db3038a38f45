#!/usr/bin/env bash
# Proves that the ABI guard can fail: abi-compliance-checker must call the committed baseline compatible with
# itself, and incompatible with two doctored copies of it: one without the symbol epc_law_count (a removed
# function), one with two entries of the function table epc_api swapped (an entry moved or inserted). If the
# dump were stripped of what the checker needs, every comparison would pass and this test would say so.
#   abi_guard_selftest.sh BASELINE WORK_DIR
set -euo pipefail
baseline=$(realpath -m "$1") work=$(realpath -m "$2")
mkdir -p "$work"
cd "$work" # abi-compliance-checker writes its logs/ into the current directory

doctor() { # doctor MUTATION OUTPUT
  perl -MData::Dumper -e '
    $Data::Dumper::Indent = 1; $Data::Dumper::Sortkeys = 1;
    my ($mutation, $path) = @ARGV; local $/; open(my $in, "<", $path) or die; my $d = eval(<$in>) or die;
    if ($mutation eq "remove_symbol") {
      for my $lib (values %{$d->{Symbols}}) { delete $lib->{$_} for grep { /^epc_law_count\@/ } keys %$lib }
      for my $id (keys %{$d->{SymbolInfo}}) {
        delete $d->{SymbolInfo}{$id} if ($d->{SymbolInfo}{$id}{ShortName} // "") eq "epc_law_count" }
    } else { # swap the 2nd and 3rd function-table entries (name and type; offsets stay)
      my ($api) = grep { ($_->{Name} // "") eq "struct epc_api" } values %{$d->{TypeInfo}};
      my ($a, $b) = ($api->{Memb}{4}, $api->{Memb}{5});
      ($a->{name}, $b->{name}) = ($b->{name}, $a->{name}); ($a->{type}, $b->{type}) = ($b->{type}, $a->{type});
    }
    print Dumper($d);' "$1" "$baseline" >"$2"
}

compare() { # compare NEW EXPECTED_EXIT WHAT
  set +e
  abi-compliance-checker -l epcontact -old "$baseline" -new "$1" -report-path "$work/$(basename "$1").html" >"$work/$(basename "$1").log" 2>&1
  local verdict=$?
  set -e
  if [ "$verdict" -ne "$2" ]; then
    echo "FAIL: $3: abi-compliance-checker exit $verdict, expected $2"; cat "$work/$(basename "$1").log"; return 1
  fi
  echo "abi_guard_selftest: $3: $(grep -m1 'Binary compatibility' "$work/$(basename "$1").log")"
}

status=0
compare "$baseline" 0 "the baseline against itself" || status=1
doctor remove_symbol "$work/removed_symbol.dump"
compare "$work/removed_symbol.dump" 1 "a removed function" || status=1
doctor swap_entries "$work/swapped_entries.dump"
compare "$work/swapped_entries.dump" 1 "two table entries swapped" || status=1
exit "$status"
