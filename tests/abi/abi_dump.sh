#!/usr/bin/env bash
# Dumps the public ABI of a libepcontact.so that carries DWARF (the debug copy tests/abi builds) into a small,
# diffable text file: abi-dumper keeps the symbols the public headers declare; the step below makes the opaque
# handles opaque and drops every type no public symbol reaches; Data::Dumper rewrites the rest with one-space
# indentation and sorted keys (abi-compliance-checker reads the result as it reads abi-dumper's own).
#   abi_dump.sh LIBRARY PUBLIC_HEADER_DIR OUTPUT VERSION_LABEL
set -euo pipefail
library=$1 headers=$2 output=$3 label=$4
for tool in abi-dumper ctags perl; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool not found (Debian: abi-dumper universal-ctags perl)"; exit 1; }
done
raw=$(mktemp "${TMPDIR:-/tmp}/epc-abi-XXXXXX")
trap 'rm -f "$raw"' EXIT
abi-dumper "$library" -o "$raw" -lver "$label" -public-headers "$headers" -skip-cxx -quiet >/dev/null
perl -MData::Dumper -e '
  $Data::Dumper::Indent = 1; $Data::Dumper::Sortkeys = 1;
  local $/; open(my $in, "<", $ARGV[0]) or die "$ARGV[0]: $!"; my $dump = eval(<$in>) or die "unreadable dump";
  my $types = $dump->{TypeInfo};
  # Structs the public header only declares (the opaque handles) become what abi-dumper writes for a declaration:
  # name and kind, no members. Their contents are private, yet DWARF has them when a .cpp file defines them.
  for my $t (values %$types) {
    next unless $t->{PrivateABI} && ($t->{Type} // "") =~ /^(Struct|Class|Union)$/;
    %$t = (Name => $t->{Name}, PrivateABI => 1, Type => $t->{Type});
  }
  # Then keep only the types reachable from the exported functions (their parameters, returns and members).
  my (%keep, @todo, $visit);
  $visit = sub {
    my ($node) = @_;
    return unless ref $node eq "HASH";
    for my $key (keys %$node) {
      my $value = $node->{$key};
      if (!ref $value && $key =~ /^(type|Return|BaseType)$/) { push @todo, $value }
      elsif ($key eq "Base" && ref $value eq "HASH") { push @todo, keys %$value }
      else { $visit->($value) }
    }
  };
  $visit->($dump->{SymbolInfo});
  while (defined(my $id = pop @todo)) { next if $keep{$id}++ || !$types->{$id}; $visit->($types->{$id}) }
  delete $types->{$_} for grep { !$keep{$_} } keys %$types;
  print Dumper($dump);' "$raw" >"$output"
grep -q "'epc_get_api'" "$output" || { echo "FAIL: the dump of $library has no epc_get_api (no DWARF?)"; exit 1; }
