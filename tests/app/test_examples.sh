#!/usr/bin/env bash
# Smoke run of the paper's figure scripts in quick mode: each must finish and write its PNG and HDF5.
set -u
SRC="$1"; T=$(mktemp -d); fails=0
for fig in fig2 fig3 fig4 fig5; do
  if bash "$SRC/examples/$fig/run.sh" quick "$T" >"$T/$fig.log" 2>&1; then echo "ok: $fig"; else echo "FAIL: $fig"; tail -5 "$T/$fig.log"; fails=$((fails+1)); fi
done
for f in fig2.png fig2_compare.png fig2_run.h5 fig2_fit.h5 fig3_quick.png fig3_quick.h5 fig4_quick.png fig4_quick.h5 fig5_quick.png; do
  [ -s "$T/$f" ] || { echo "FAIL: missing $f"; fails=$((fails+1)); }
done
rm -rf "$T"
[ $fails -eq 0 ]
