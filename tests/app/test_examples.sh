#!/usr/bin/env bash
# Smoke run of the paper's figure scripts and the learnt-closure study in quick mode: each must
# finish and write its PNG and HDF5 (the study: its held-out rankings, learnt closure ranked).
set -u
SRC="$1"; T=$(mktemp -d); fails=0
for fig in fig2 fig3 fig4 fig5 learn; do
  if bash "$SRC/examples/$fig/run.sh" quick "$T" >"$T/$fig.log" 2>&1; then echo "ok: $fig"; else echo "FAIL: $fig"; tail -5 "$T/$fig.log"; fails=$((fails+1)); fi
done
for f in fig2.png fig2_compare.png fig2_run.h5 fig2_fit.h5 fig3_quick.png fig3_quick.h5 fig4_quick.png fig4_quick.h5 fig5_quick.png \
  learn_quick/learnt.h5 learn_quick/learnt.png learn_quick/summary.txt; do
  [ -s "$T/$f" ] || { echo "FAIL: missing $f"; fails=$((fails+1)); }
done
grep -q "^  learnt .*measured" "$T/learn_quick/summary.txt" 2>/dev/null ||
  { echo "FAIL: the learnt closure is not ranked on the held-out runs"; fails=$((fails+1)); }
rm -rf "$T"
[ $fails -eq 0 ]
