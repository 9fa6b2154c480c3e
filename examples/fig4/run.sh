#!/usr/bin/env bash
# Paper Fig. 4: Lx q_x against x / Lx for a range of Lx at N / Ly = 10.24, alpha = 0.99 (phi0 = 8.04 / Lx,
# from 0.4 down to 0.001 in full mode), measured and theory (jenkins-richman), stripes of Lx / 20; the
# inset (densest point): q from the measured T(x), n(x) with kappa_loc, mu_loc and with kappa0, mu0.
#   quick: Lx = 20, 40, 100, 400 with 2e6 collisions;  full: up to Lx = 8040 with 1e7 collisions
# usage: examples/fig4/run.sh [quick|full] [OUTDIR]
source "$(dirname "$0")/../figure_common.sh"
if [ "$mode" = quick ]; then lengths="20 40 100 400"; coll=2000000
else lengths="20 40 100 400 1000 2000 8040"; coll=10000000; fi
cp "$root/examples/fig2.toml" "$out/fig4_base.toml"
{
  printf '[sweep]\nscene = "fig4_base.toml"\nrun = ["simulate", "solve"]\n'
  for L in $lengths; do
    printf '[[points]]\n"system.Lx" = %s.0\n"system.alpha" = 0.99\n"measure.stripe_width" = %s\n"simulation.collisions" = %s\n' \
      "$L" "$(awk "BEGIN { print $L / 20 }")" "$coll"
  done
} >"$out/fig4_$mode.toml"
"$G" sweep "$out/fig4_$mode.toml" >/dev/null
fit_points "$out/fig4_$mode.d"
/usr/bin/python3 "$root/scripts/plots/plot_fig4.py" "$out/fig4_$mode.h5" "$out/fig4_$mode.png" "$out/fig4_$mode.d/point_00000"
echo "fig4 ($mode): PNG $out/fig4_$mode.png, HDF5 $out/fig4_$mode.h5"
