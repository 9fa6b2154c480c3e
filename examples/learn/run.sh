#!/usr/bin/env bash
# A closure learnt from the Fig. 2 geometry (train.toml: 5 alpha x 3 Lx) and judged on boxes it never
# saw (held_out.toml: other Lx, other N at the same lambda, an alpha between the learnt ones), beside
# jenkins-richman, garzo-dufty and elastic-enskog, with measured and with exact-flux walls.
#   quick: 1e6 collisions per run (about a minute on 2 cores);  full: 4e6 collisions per run
# usage: examples/learn/run.sh [quick|full] [OUTDIR]   (needs the release build: cmake --preset release)
source "$(dirname "$0")/../figure_common.sh"
if [ "$mode" = quick ]; then coll=1000000; else coll=4000000; fi
w="$out/learn_$mode"
mkdir -p "$w"
# The sweeps' base scene is a copy of fig2.toml with this mode's collisions; the sweep files are
# copied beside it so that their relative scene path and default workdirs land in $w.
sed "s/^collisions = .*/collisions = $coll/" "$root/examples/fig2.toml" >"$w/fig2.toml"
for s in train held_out; do
  sed 's|^scene = .*|scene = "fig2.toml"|' "$here/$s.toml" >"$w/$s.toml"
  "$G" sweep "$w/$s.toml" --threads 2 >"$w/$s.txt"
done
train=("$w"/train.d/point_*/run.h5)
held=("$w"/held_out.d/point_*/run.h5)
# learnt.h5: mu learnt only where it can be told apart from kappa (--mu auto); learnt_mu.h5: mu
# learnt regardless, for its prediction of the heat flux (kappa and mu then trade off).
"$G" learn "${train[@]}" -o "$w/learnt.h5" --png "$w/learnt.png" --json >"$w/learnt.json"
"$G" learn "${train[@]}" -o "$w/learnt_mu.h5" --mu learnt --json >"$w/learnt_mu.json"
L=(--closure "learnt:$w/learnt.h5" --closure "learnt:$w/learnt_mu.h5")
# The aim is judged at alpha = 0.9: the first four held-out points; the fifth (alpha = 0.85) separately.
for b in measured exact-flux; do
  "$G" closures --against "${held[@]:0:4}" "${L[@]}" --boundary $b --json \
    >"$w/held_out_a09_$b.json"
  "$G" closures --against "${held[4]}" "${L[@]}" --boundary $b --json \
    >"$w/held_out_a085_$b.json"
done
# T0 and the wall pressure with exact-flux walls: the learnt closure's theory against each held-out run.
for r in "${held[@]}"; do
  d="$(dirname "$r")"
  "$G" compare "$r" "${L[@]}" --closure garzo-dufty -o "$d/compare.h5" --json \
    >"$d/compare.json"
done
/usr/bin/python3 "$here/summarise.py" "$w" | tee "$w/summary.txt"
echo "learn ($mode): $w/summary.txt, $w/learnt.png, $w/learnt.h5, held-out rankings $w/held_out_*.json"
