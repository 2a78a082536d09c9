#!/bin/sh
# Compares two folders of closed-loop logs (as `wmr-nmpc-cli reproduce --out DIR` writes them
# in DIR/logs) in every header line and every column but the times: the date of the run and
# the solve_ms and prepare_ms columns, which the clock gives. A refactoring that claims no
# change in behaviour must leave everything else identical, to the last digit. With
# --records, the header lines are left out: for a change that renames metadata keys on
# purpose (docs/log-format.md says which), whose records must still be identical.
# usage: scripts/compare-logs.sh [--records] OLD_DIR NEW_DIR
set -eu
records=0
if [ "${1:-}" = --records ]; then records=1; shift; fi
[ $# -eq 2 ] || { echo "usage: $0 [--records] OLD_DIR NEW_DIR" >&2; exit 2; }
strip() {
  awk -F, -v OFS=, -v records="$records" '
    /^# date:/ { next }
    /^#/ { if (!records) print; next }
    !header { header = 1; for (i = 1; i <= NF; ++i) if ($i == "solve_ms" || $i == "prepare_ms") drop[i] = 1 }
    { for (i in drop) $i = ""; print }
  ' "$1"
}
old=$1 new=$2 differ=0 count=0
for f in "$old"/*.csv; do
  name=$(basename "$f")
  count=$((count + 1))
  if [ ! -f "$new/$name" ]; then echo "missing in $new: $name"; differ=$((differ + 1)); continue; fi
  a=$(mktemp) b=$(mktemp)
  strip "$f" >"$a"
  strip "$new/$name" >"$b"
  if ! cmp -s "$a" "$b"; then
    echo "differs: $name (first difference: line $(cmp "$a" "$b" 2>/dev/null | awk '{print $NF}'))"
    differ=$((differ + 1))
  fi
  rm -f "$a" "$b"
done
echo "$count logs compared, $differ differ"
[ "$differ" -eq 0 ]
