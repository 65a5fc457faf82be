#!/usr/bin/env bash
# ssv_option_search: two configurations on hand.off give a header and two rows with sane numbers,
# the same bytes with 1 and 2 threads, and the summary; bad options exit 2 with one message.
# Usage: option_search_test.sh SSV_OPTION_SEARCH SOURCE_DIR. Exit 77 (skip) without the CGAL meshes.
set -euo pipefail
tool=$1
mesh=$2/data/meshes/hand.off
[ -f "$mesh" ] || { echo "skip: $mesh missing (run examples/scripts/setup.sh)"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$tool" "$mesh" --configs 2 --seed 3 --threads 1 >"$tmp/a.tsv" 2>"$tmp/a.err"
"$tool" "$mesh" --configs 2 --seed 3 --threads 2 >"$tmp/b.tsv" 2>/dev/null
cmp "$tmp/a.tsv" "$tmp/b.tsv"
[ "$(wc -l <"$tmp/a.tsv")" -eq 3 ] || { echo "expected 3 lines"; cat "$tmp/a.tsv"; exit 1; }
head -1 "$tmp/a.tsv" | grep -q '^config	ssvs	eps_over_diag	eps1_over_diag	eps2_over_diag	iou	'
# Every row: 1..20 SSVs, 0 < eps/diag < 0.2 and eps = (eps1 + eps2)/2, 0 < IoU <= 1.
awk -F'\t' 'NR > 1 {
  if ($2 < 1 || $2 > 20 || $3 <= 0 || $3 >= 0.2 || $6 <= 0 || $6 > 1) { print "bad row: " $0; bad = 1 }
  d = $3 - ($4 + $5) / 2; if (d < -2e-5 || d > 2e-5) { print "eps != (eps1+eps2)/2: " $0; bad = 1 }
} END { exit bad }' "$tmp/a.tsv"
grep -q 'IoU >= 0.7: ' "$tmp/a.err"
# A different seed draws different options.
"$tool" "$mesh" --configs 2 --seed 4 --threads 2 >"$tmp/c.tsv" 2>/dev/null
# (`!` and `&&` lists do not trip set -e, hence the explicit exits.)
if cmp -s "$tmp/a.tsv" "$tmp/c.tsv"; then echo "seeds 3 and 4 gave the same rows"; exit 1; fi
# Bad input: exit 2 (usage) / 1 (mesh), one message naming the problem.
set +e
"$tool" "$mesh" --configs 0 2>"$tmp/e1"; rc1=$?
"$tool" "$tmp/missing.off" 2>"$tmp/e2"; rc2=$?
set -e
[ $rc1 -eq 2 ] || { echo "--configs 0: exit $rc1, expected 2"; exit 1; }
grep -q -- '--configs: Value 0 not in range 1 to 1000000' "$tmp/e1"
[ $rc2 -eq 1 ] || { echo "missing mesh: exit $rc2, expected 1"; exit 1; }
grep -q 'missing.off' "$tmp/e2"
echo "option_search_test: ok"
