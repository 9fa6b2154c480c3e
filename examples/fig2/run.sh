#!/usr/bin/env bash
# Paper Fig. 2 end to end: simulate the scene (N = 256, Lx = 20, Ly = 25, alpha = 0.9, v_drive = eps),
# solve the continuum problem, compare (jenkins-richman, garzo-dufty), fit kappa and mu, draw Fig. 2.
#   quick: 4e6 collisions (seconds);  full: 2e8 collisions (about two minutes on one core)
# usage: examples/fig2/run.sh [quick|full] [OUTDIR]   (needs the release build: cmake --preset release)
source "$(dirname "$0")/../figure_common.sh"
if [ "$mode" = quick ]; then coll=4000000; else coll=200000000; fi
scene="$root/examples/fig2.toml"
"$G" simulate "$scene" -o "$out/fig2_run.h5" --set simulation.collisions=$coll
"$G" solve "$scene" -o "$out/fig2_theory.h5" >/dev/null
"$G" compare "$out/fig2_run.h5" --closure jenkins-richman --closure garzo-dufty -o "$out/fig2_compare.h5" \
  --png "$out/fig2_compare.png"
"$G" fit "$out/fig2_run.h5" -o "$out/fig2_fit.h5"
/usr/bin/python3 "$root/scripts/plots/plot_fig2.py" "$out/fig2_run.h5" "$out/fig2.png" >/dev/null
/usr/bin/python3 "$root/scripts/plots/plot_profile.py" "$out/fig2_theory.h5" "$out/fig2_theory.png" >/dev/null
echo "fig2 ($mode): PNG $out/fig2.png (measured Fig. 2), $out/fig2_compare.png (theory vs measurement),"
echo "              $out/fig2_theory.png; HDF5 $out/fig2_run.h5, $out/fig2_theory.h5, $out/fig2_compare.h5, $out/fig2_fit.h5"
