#!/usr/bin/env bash
# Paper Fig. 3: q_x / [eps (1 + alpha)^2] against x / Lx for 0.6 <= alpha <= 0.995 at Lx = 20,
# N / Ly = 10.24, v_drive = eps: measured (sweep of simulations) and theory (jenkins-richman).
#   quick: 5 alphas x 2e6 collisions;  full: 9 alphas x 4e7 collisions
# usage: examples/fig3/run.sh [quick|full] [OUTDIR]
source "$(dirname "$0")/../figure_common.sh"
if [ "$mode" = quick ]; then alphas="[0.7, 0.8, 0.9, 0.95, 0.99]"; coll=2000000
else alphas="[0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.97, 0.99, 0.995]"; coll=40000000; fi
cp "$root/examples/fig2.toml" "$out/fig3_base.toml"
cat >"$out/fig3_$mode.toml" <<SWEEP
[sweep]
scene = "fig3_base.toml"
run = ["simulate", "solve"]
[grid]
"system.alpha" = $alphas
"simulation.collisions" = [$coll]
SWEEP
"$G" sweep "$out/fig3_$mode.toml" >/dev/null
/usr/bin/python3 "$root/scripts/plots/plot_fig3.py" "$out/fig3_$mode.h5" "$out/fig3_$mode.png"
echo "fig3 ($mode): PNG $out/fig3_$mode.png, HDF5 $out/fig3_$mode.h5"
