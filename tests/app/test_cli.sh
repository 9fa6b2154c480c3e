#!/usr/bin/env bash
# Command-line contract: exit codes, one-line errors naming the key, JSON keys, HDF5 without NaN.
set -u
G=$(readlink -f "$1"); SRC=$(readlink -f "$2"); T=$(mktemp -d); fails=0; passes=0
check() { if eval "$2"; then passes=$((passes+1)); else echo "FAIL: $1"; fails=$((fails+1)); fi; }

"$G" solve "$SRC/examples/fig2.toml" -o "$T/a.h5" --json >"$T/a.json" 2>"$T/a.err"; rc=$?
check "fig2 solves (exit 0)" '[ $rc -eq 0 ]'
for k in converged pressure T_center T_wall_left T_wall_right n_center n_wall_left error_estimate newton_iterations solver_seconds method closure; do
  check "json has $k" "/usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/a.json\")); sys.exit(0 if \"$k\" in j else 1)'"
done
check "hdf5 profiles finite" "/usr/bin/python3 -c 'import h5py,numpy as np,sys; f=h5py.File(\"$T/a.h5\"); sys.exit(0 if all(np.all(np.isfinite(f[\"/continuum/profiles\"][k][()])) for k in f[\"/continuum/profiles\"]) else 1)'"
check "hdf5 echoes scene" "/usr/bin/python3 -c 'import h5py,sys; t=h5py.File(\"$T/a.h5\")[\"/scene\"].attrs[\"text\"]; t=t.decode() if isinstance(t, bytes) else t; sys.exit(0 if \"N = 256\" in t else 1)'"

bad() {  # description, expected substring, args...
  local d="$1" want="$2"; shift 2
  "$G" "$@" >"$T/o" 2>"$T/e"; local rc=$?
  check "$d: exit 2" "[ $rc -eq 2 ]"
  check "$d: one line" "[ \$(wc -l <\"$T/e\") -eq 1 ]"
  check "$d: names '$want'" "grep -qF -- \"$want\" \"$T/e\""
}
bad "alpha out of range" "system.alpha" solve "$SRC/examples/fig2.toml" -o "$T/b.h5" --set system.alpha=1.2
bad "unknown key" "system.bogus" solve "$SRC/examples/fig2.toml" -o "$T/b.h5" --set system.bogus=1
bad "missing file" "nope.toml" solve "$T/nope.toml"
bad "unknown closure" "closure.name" solve "$SRC/examples/fig2.toml" -o "$T/b.h5" --closure pade
bad "bad method" "solver.method" solve "$SRC/examples/fig2.toml" -o "$T/b.h5" --method euler
bad "bad scan" "--scan" solve "$SRC/examples/fig2.toml" -o "$T/b.h5" --scan system.alpha=1:2

"$G" solve "$SRC/examples/fig2.toml" -o "$T/c.h5" --set system.alpha=0.6 --json >"$T/c.json" 2>/dev/null; rc=$?
check "impossible scene exits 1" '[ $rc -eq 1 ]'
check "failure json says why" "/usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/c.json\")); sys.exit(0 if j[\"converged\"] is False and \"close packing\" in j[\"error\"] else 1)'"
"$G" closures >"$T/cl" 2>&1
check "closures lists labels" "grep -q 'reconstructed' \"$T/cl\" && grep -q 'derived and tested' \"$T/cl\""
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/s.h5" --set simulation.collisions=20000 --json >"$T/s.json" 2>/dev/null; rc=$?
check "simulate runs (exit 0)" '[ $rc -eq 0 ]'
for k in collisions cpu_seconds collisions_per_second time kinetic_energy_per_particle wall_power_left wall_power_right collisional_loss_rate pressure energy_bookkeeping_residual; do
  check "simulate json has $k" "/usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/s.json\")); sys.exit(0 if \"$k\" in j else 1)'"
done
check "simulate time series in hdf5" "/usr/bin/python3 -c 'import h5py,sys; f=h5py.File(\"$T/s.h5\"); sys.exit(0 if len(f[\"/simulation/timeseries/time\"]) > 1 else 1)'"
bad "simulate bad seed" "simulation.seed" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --set simulation.seed=-1
bad "simulate unknown key" "simulation.steps" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --set simulation.steps=5
bad "simulate tiny Ly" "system.Ly" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --set system.Ly=1.5 --set system.N=2
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/i.h5" --set simulation.collisions=500000000 >/dev/null 2>&1 &
pid=$!; sleep 1; kill -INT $pid; wait $pid; rc=$?
check "SIGINT stops with 130" '[ $rc -eq 130 ]'
check "SIGINT keeps the file" "/usr/bin/python3 -c 'import h5py,sys; s=h5py.File(\"$T/i.h5\")[\"/simulation\"].attrs[\"stopped\"]; s=s.decode() if isinstance(s, bytes) else s; sys.exit(0 if \"SIGINT\" in s else 1)'"
# A larger budget on resume would move a warm-up forced at half the budget, so the split run uses a
# given warm-up: here one longer than the run (engine and time series only), then one that ends early.
W="--set measure.warmup=1e9"
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/A.h5" --set simulation.collisions=200000 $W >/dev/null 2>&1
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/B1.h5" --set simulation.collisions=100000 $W >/dev/null 2>&1
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/B2.h5" --resume "$T/B1.h5" --set simulation.collisions=200000 $W >/dev/null 2>&1
check "resumed run equals the uninterrupted one bit for bit" "/usr/bin/python3 -c 'import h5py,numpy as np,sys; a=h5py.File(\"$T/A.h5\"); b=h5py.File(\"$T/B2.h5\"); sys.exit(0 if all(np.array_equal(a[k][()], b[k][()]) for k in (\"/checkpoint/engine_state\", \"/simulation/timeseries/kinetic_energy_per_particle\", \"/simulation/timeseries/time\")) else 1)'"
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/C.h5" --set simulation.collisions=200000 --set measure.warmup=500 >/dev/null 2>&1
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/D1.h5" --set simulation.collisions=100000 --set measure.warmup=500 >/dev/null 2>&1
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/D2.h5" --resume "$T/D1.h5" --set simulation.collisions=200000 --set measure.warmup=500 >/dev/null 2>&1
check "resumed while measuring: same profiles bit for bit" "/usr/bin/python3 -c 'import h5py,numpy as np,sys; a=h5py.File(\"$T/C.h5\"); b=h5py.File(\"$T/D2.h5\"); sys.exit(0 if \"/checkpoint/measure/state\" in h5py.File(\"$T/D1.h5\") and all(np.array_equal(a[k][()], b[k][()]) for k in (\"/checkpoint/engine_state\", \"/observables/q_x/value\", \"/observables/q_x/error\", \"/observables/global/T0/value\")) else 1)'"
bad "resume from a file without checkpoint" "checkpoint" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --resume "$T/a.h5"
# Measurements
bad "unknown observer" "measure.observers" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --set measure.observers=bogus
bad "stripe width zero" "measure.stripe_width" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --set measure.stripe_width=0
bad "warm-up word" "measure.warmup" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --set measure.warmup=soon
bad "unknown target" "measure.target" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --set measure.target=kappa
bad "histogram stripe" "measure.histogram_stripes" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --set measure.observers=all --set "measure.histogram_stripes=[40]"
bad "target without its observers" "q_outer" simulate "$SRC/examples/fig2.toml" -o "$T/b.h5" --set 'measure.observers=["n"]' --set measure.target=q_outer
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/m.h5" --set measure.observers=all --set simulation.collisions=600000 --json >"$T/m.json" 2>/dev/null; rc=$?
check "measuring run exits 0" '[ $rc -eq 0 ]'
check "observables: profiles, errors, stripes, finite" "/usr/bin/python3 -c 'import h5py,numpy as np,sys; o=h5py.File(\"$T/m.h5\")[\"/observables\"]; ok=all(np.all(np.isfinite(o[k][\"value\"][()])) and np.all(o[k][\"error\"][()] >= 0) and len(o[k][\"value\"]) == 20 for k in (\"n\",\"T\",\"T_xx\",\"u_x\",\"q_kin\",\"q_int\",\"q_x\",\"zeta\",\"p_xx\")); ok = ok and len(o[\"stripes/edges\"]) == 21 and \"units\" in o[\"q_x\"].attrs and \"pdf_vx\" in o[\"histograms\"] and o.attrs[\"blocks\"] > 8; sys.exit(0 if ok else 1)'"
check "json reports the checks and warm-up" "/usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/m.json\")); sys.exit(0 if \"energy_balance_stripes\" in j[\"checks\"] and j[\"warmup\"] and j[\"measure_blocks\"] > 8 else 1)'"
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/t.h5" --set measure.target=q_outer --set measure.target_rel_error=0.05 --set simulation.collisions=20000000 --json >"$T/t.json" 2>/dev/null; rc=$?
check "accuracy-targeted run stops when reached" "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/t.json\")); sys.exit(0 if j[\"target_reached\"] and j[\"reached_rel_error\"] < 0.05 and j[\"collisions\"] < 20000000 and j[\"stopped\"] == \"target accuracy reached\" else 1)'"
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/n.h5" --set simulation.collisions=100000 --set 'measure.observers=["n"]' --set measure.warmup=1e9 2>"$T/n.err" >/dev/null; rc=$?
check "a run that ends in its warm-up says so" "[ $rc -eq 0 ] && grep -q 'before the measurement began' \"$T/n.err\""
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/n2.h5" --set simulation.collisions=300000 --set 'measure.observers=["n","T"]' >/dev/null 2>&1
# Coupling: compare, fit, optimise-bc, design, closures --against (on the measured run m.h5)
"$G" compare "$T/m.h5" -o "$T/cmp.h5" --closure jenkins-richman --closure garzo-dufty --png "$T/cmp.png" --json >"$T/cmp.json" 2>/dev/null; rc=$?
check "compare exits 0 and draws its PNG" "[ $rc -eq 0 ] && [ -s \"$T/cmp.png\" ]"
check "compare json and theory in hdf5" "/usr/bin/python3 -c 'import json,h5py,numpy as np,sys; j=json.load(open(\"$T/cmp.json\")); f=h5py.File(\"$T/cmp.h5\"); ok=len(j)==2 and \"chi2_dof_bulk\" in j[0] and np.all(np.isfinite(f[\"/compare/garzo-dufty/T/theory\"][()])); sys.exit(0 if ok else 1)'"
"$G" fit "$T/m.h5" -o "$T/fit.h5" --json >"$T/fit.json" 2>/dev/null; rc=$?
check "fit exits 0 with jackknife errors for three regions" "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/fit.json\")); sys.exit(0 if all(j[\"fits\"][r][\"kappa_error_jackknife\"] > 0 for r in (\"whole\",\"inner\",\"outer\")) and \"garzo-dufty\" in j[\"closures\"] else 1)'"
feed=$(/usr/bin/python3 -c "import json; print(json.load(open('$T/fit.json'))['feed_back'])")
(cd "$T" && eval "${feed/granflux/\"$G\"} -o '$T/feed.h5'" >/dev/null 2>&1); rc=$?
check "the fitted coefficients feed back as the constant closure in one command" "[ $rc -eq 0 ]"
"$G" optimise-bc "$T/m.h5" --family flux-efficiency --per-wall -o "$T/bc.h5" --json >"$T/bc.json" 2>/dev/null; rc=$?
check "optimise-bc fits two wall efficiencies" "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/bc.json\")); sys.exit(0 if j[\"parameters\"][\"eta_left\"][\"error\"] > 0 and \"eta_right\" in j[\"parameters\"] else 1)'"
"$G" design "$SRC/examples/fig2.toml" --target T0=0.01 --json >"$T/des.json" 2>/dev/null; rc=$?
check "design finds a drive" "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/des.json\")); sys.exit(0 if abs(j[\"achieved\"]/0.01-1) < 1e-6 else 1)'"
"$G" closures --against "$T/m.h5" >"$T/rank" 2>&1; rc=$?
check "closures --against ranks" "[ $rc -eq 0 ] && grep -q garzo-dufty \"$T/rank\" && grep -q 'best first' \"$T/rank\""
check "compare json carries the local EOS test" "/usr/bin/python3 -c 'import json,sys; e=json.load(open(\"$T/cmp.json\"))[0][\"eos\"]; sys.exit(0 if e[\"dof\"] > 0 and 0 <= e[\"p_value\"] <= 1 and e[\"amplitude_error\"] > 0 else 1)'"
"$G" closures --against "$T/m.h5" --eos garzo-dufty --json >"$T/rank_eos.json" 2>/dev/null; rc=$?
check "closures --against --eos gives every closure that EOS" "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/rank_eos.json\")); sys.exit(0 if len(j) >= 3 and all(r[\"eos\"][\"from\"] == \"garzo-dufty\" for r in j) else 1)'"
bad "closures --eos not a closure" "--eos nope" closures --against "$T/m.h5" --eos nope
bad "compare with an unknown closure.eos" "closure.eos" compare "$T/m.h5" --set 'closure.eos="nope"'
bad "compare a file without profiles" "/observables" compare "$T/a.h5"
bad "compare with a changed system" "--set system.N" compare "$T/m.h5" --set system.N=100
bad "optimise-bc unknown family" "--family" optimise-bc "$T/m.h5" --family robin
"$G" optimise-bc "$T/m.h5" -o "$T/bcall.h5" --json >"$T/bcall.json" 2>/dev/null; rc=$?
check "optimise-bc compares every family" "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import json,sys; j=json.load(open(\"$T/bcall.json\")); f=j[\"families\"]; sys.exit(0 if j[\"best\"] in f and len(f) == 5 and \"exact-flux\" in f else 1)'"
check "optimise-bc writes a group per family" "/usr/bin/python3 -c 'import h5py,sys; f=h5py.File(\"$T/bcall.h5\"); sys.exit(0 if \"knudsen-layer\" in f[\"/bc\"] and \"/scene\" in f else 1)'"
bad "optimise-bc without bulk data" "cannot be identified" optimise-bc "$T/m.h5" --family temperature --bulk 0.01
bad "fit a run without q" "q_x" fit "$T/n2.h5"
"$G" simulate "$SRC/examples/fig2.toml" -o "$T/eq.h5" --set 'walls.left.kind="elastic"' --set 'walls.right.kind="elastic"' --set system.alpha=1.0 --set simulation.collisions=200000 >/dev/null 2>&1
bad "fit an equilibrium run (no gradients)" "vanish within their errors" fit "$T/eq.h5"
bad "design unknown quantity" "T0 or P" design "$SRC/examples/fig2.toml" --target X=1
bad "design target not a number" "not a number" design "$SRC/examples/fig2.toml" --target T0=abc
# Sweeps: thread pool, resume, MPI (2 ranks) against the thread pool, bad sweep files
cp "$SRC/examples/fig2.toml" "$T/base.toml"
cat >"$T/sw.toml" <<'SWEEP'
[sweep]
scene = "base.toml"
run = ["simulate", "solve"]
[grid]
"system.alpha" = [0.9, 0.95]
"simulation.seed" = [1, 2]
"simulation.collisions" = [150000]
SWEEP
sed 's/^\[grid\]/output = "mpi.h5"\nworkdir = "mpi.d"\n[grid]/' "$T/sw.toml" >"$T/mpi.toml"
"$G" sweep "$T/sw.toml" --threads 2 >"$T/sw.out" 2>"$T/sw.err"; rc=$?
check "sweep runs every point into one file" "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import h5py,sys; f=h5py.File(\"$T/sw.h5\"); ok=len(f[\"/points\"])==4 and \"continuum\" in f[\"/points/point_00003\"] and \"observables\" in f[\"/points/point_00003\"] and len(f[\"/summary/system.alpha\"])==4; sys.exit(0 if ok else 1)'"
"$G" sweep "$T/sw.toml" >/dev/null 2>"$T/sw2.err"
check "a finished sweep recomputes nothing" "grep -q '0 run now, 4 from earlier' \"$T/sw2.err\""
rm -rf "$T/sw.d/point_00002" "$T/sw.d/point_00001/done"
"$G" sweep "$T/sw.toml" >/dev/null 2>"$T/sw3.err"
check "an interrupted sweep continues with the missing points" "grep -q '2 run now, 2 from earlier' \"$T/sw3.err\""
if command -v mpirun >/dev/null; then
  ASAN_OPTIONS=detect_leaks=0 mpirun -x ASAN_OPTIONS --allow-run-as-root --oversubscribe -n 2 "$G" sweep "$T/mpi.toml" >/dev/null 2>"$T/mpi.err"; rc=$?
  check "sweep over 2 MPI ranks equals the thread pool bit for bit" "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import h5py,numpy as np,sys; a=h5py.File(\"$T/sw.h5\")[\"/summary\"]; b=h5py.File(\"$T/mpi.h5\")[\"/summary\"]; bad=[k for k in a if \"seconds\" not in k and \"per_second\" not in k and not np.array_equal(a[k][()], b[k][()])]; sys.exit(0 if not bad and len(a)==len(b) else 1)'"
else
  check "mpirun is installed (scripts/install-deps.sh)" "false"
fi
printf '[sweep]\nscene = "base.toml"\nrun = ["solve"]\nspeed = 1\n[grid]\n"system.alpha" = [0.9]\n' >"$T/bad1.toml"
bad "sweep unknown key" "sweep.speed" sweep "$T/bad1.toml"
printf '[sweep]\nscene = "base.toml"\nrun = ["solve"]\n[grid]\n"system.alpha" = [0.9, 1.5]\n' >"$T/bad2.toml"
bad "sweep point with a bad value" "point 1" sweep "$T/bad2.toml"
"$G" solve --help >/dev/null 2>&1; check "solve --help" '[ $? -eq 0 ]'
"$G" simulate --help >/dev/null 2>&1; check "simulate --help" '[ $? -eq 0 ]'
rm -rf "$T"
echo "cli: $passes passed, $fails failed"
[ $fails -eq 0 ]
