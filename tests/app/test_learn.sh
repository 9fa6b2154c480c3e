#!/usr/bin/env bash
# granflux learn from the command line: a closure learnt from three short runs names its base, basis
# and fit in the file; it solves as learnt:FILE; closures --against ranks it on a run it was not
# learnt from and refuses one it was; alpha outside its range and bad options are one-line errors.
set -u
G=$(readlink -f "$1"); SRC=$(readlink -f "$2"); T=$(mktemp -d); fails=0; passes=0
check() { if eval "$2"; then passes=$((passes+1)); else echo "FAIL: $1"; fails=$((fails+1)); fi; }
S="$SRC/examples/fig2.toml"
for a in 0.8 0.9 0.95 0.85; do
  "$G" simulate "$S" --set system.alpha=$a --set simulation.collisions=400000 --set measure.warmup=1000 \
    -o "$T/a$a.h5" >/dev/null 2>>"$T/log"
done
"$G" learn "$T/a0.8.h5" "$T/a0.9.h5" "$T/a0.95.h5" -o "$T/l.h5" --json >"$T/l.json" 2>>"$T/log"; rc=$?
check "learn from 3 runs (exit 0)" "[ $rc -eq 0 ]"
check "the file names base, basis, ranges and each fit's chi2/dof" "/usr/bin/python3 -c '
import h5py, json, sys
f = h5py.File(\"$T/l.h5\"); a = f[\"/learnt\"].attrs; s = f[\"/learnt/summary\"].attrs
j = json.load(open(\"$T/l.json\"))
ok = a[\"base\"] in (b\"garzo-dufty\", \"garzo-dufty\") and \"Legendre\" in str(a[\"basis\"])
ok = ok and all(k + \".chi2_dof\" in s for k in (\"pstar\", \"zeta\", \"transport\"))
ok = ok and j[\"alpha_lo\"] == 0.8 and j[\"alpha_hi\"] == 0.95 and j[\"runs\"] == 3
sys.exit(0 if ok else 1)'"
"$G" solve "$S" --closure "learnt:$T/l.h5" -o "$T/s.h5" >/dev/null 2>>"$T/log"; rc=$?
check "solve with learnt:FILE (exit 0)" "[ $rc -eq 0 ]"
"$G" closures --against "$T/a0.85.h5" --closure "learnt:$T/l.h5" --json >"$T/rank.json" 2>>"$T/log"; rc=$?
check "closures --against a held-out run ranks the learnt closure beside the published ones" \
  "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import json,sys; n=[c[\"closure\"] for c in json.load(open(\"$T/rank.json\"))]; sys.exit(0 if \"learnt:$T/l.h5\" in n and \"garzo-dufty\" in n else 1)'"
one_line() {  # exit 2, one line on stderr containing $2
  local out rc; out=$("$G" "${@:3}" 2>&1 >/dev/null); rc=$?
  check "$1" "[ $rc -eq 2 ] && [ \$(printf '%s\n' \"\$out\" | wc -l) -eq 1 ] && [[ \"\$out\" == *'$2'* ]]"
}
one_line "a run the closure was learnt from is refused" "judged only on runs it was not learnt from" \
  closures --against "$T/a0.9.h5" --closure "learnt:$T/l.h5"
one_line "alpha outside the learnt range is refused" "outside the range [0.8, 0.95]" \
  solve "$S" --closure "learnt:$T/l.h5" --set system.alpha=0.6 -o "$T/s2.h5"
one_line "one run cannot be cross-validated" "at least 2" learn "$T/a0.8.h5" -o "$T/l2.h5"
one_line "the output may not be a run" "would overwrite the input" \
  learn "$T/a0.8.h5" "$T/a0.9.h5" -o "$T/a0.9.h5"
one_line "--max-anisotropy must be positive" "--max-anisotropy 0" \
  learn "$T/a0.8.h5" "$T/a0.9.h5" -o "$T/l3.h5" --max-anisotropy 0
one_line "learnt closures cannot be the base" "--base" \
  learn "$T/a0.8.h5" "$T/a0.9.h5" -o "$T/l3.h5" --base "learnt:$T/l.h5"
[ -e "$T/l2.h5" ] || [ -e "$T/l3.h5" ] && { echo "FAIL: a refused learn left a file"; fails=$((fails+1)); }
echo "learn: $passes passed, $fails failed"
[ $fails -eq 0 ] && rm -rf "$T"
[ $fails -eq 0 ]
