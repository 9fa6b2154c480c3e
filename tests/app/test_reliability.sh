#!/usr/bin/env bash
# Reliability under bad input, damaged files, full disks and signals: each class of failure gives a
# one-line error and a documented exit code (never 134/139), loses nothing and overwrites no input.
set -u
G=$(readlink -f "$1"); SRC=$(readlink -f "$2"); T=$(mktemp -d); fails=0; passes=0; PY=/usr/bin/python3
check() { if eval "$2"; then passes=$((passes+1)); else echo "FAIL: $1"; fails=$((fails+1)); fi; }
run() { "$G" "$@" >"$T/o" 2>"$T/e"; echo $?; }
bad() {  # description, expected exit, expected substring, args...
  local d="$1" want_rc="$2" want="$3"; shift 3
  local rc; rc=$(timeout 60 "$G" "$@" >"$T/o" 2>"$T/e"; echo $?)
  check "$d: exit $want_rc (got $rc)" "[ $rc -eq $want_rc ]"
  check "$d: one line" "[ \$(grep -cv '^granflux simulate: \(wrote\|warning\)' \"$T/e\") -eq 1 ]"
  check "$d: names '$want'" "grep -qF -- \"$want\" \"$T/e\""
}
F="$SRC/examples/fig2.toml"
"$G" simulate "$F" -o "$T/run.h5" --set simulation.collisions=400000 >/dev/null 2>&1
"$G" simulate "$F" -o "$T/short.h5" --set simulation.collisions=100000 --set measure.warmup=1e9 >/dev/null 2>&1

# No user string reaches a shell.
(cd "$T" && "$G" compare run.h5 -o c.h5 --png "x';touch PWNED;'.png" >/dev/null 2>&1)
check "a hostile --png name runs nothing" "[ ! -e \"$T/PWNED\" ] && [ -s \"$T/x';touch PWNED;'.png\" ]"

# A plot under an active venv (its python3 first in PATH, without matplotlib): Debian's interpreter draws it.
if $PY -m venv --without-pip "$T/venv" 2>/dev/null; then
  (PATH="$T/venv/bin:$PATH" "$G" compare "$T/run.h5" -o "$T/vc.h5" --png "$T/vc.png" >/dev/null 2>"$T/e"); rc=$?
  check "a plot with another python3 first in PATH (exit $rc)" "[ $rc -eq 0 ] && [ -s \"$T/vc.png\" ]"
fi

# Damaged HDF5 inputs: exit 2 naming the path.
damage() {  # out, python statements on f (h5py.File opened r+)
  cp "$T/short.h5" "$T/$1"; $PY -c "import h5py, numpy as np; f = h5py.File('$T/$1', 'r+'); $2"
}
damage g.h5 "del f['/checkpoint/engine_state']; f.create_group('/checkpoint/engine_state')"
R="--set simulation.collisions=200000 --set measure.warmup=1e9"
bad "a group where the engine state was" 2 "/checkpoint/engine_state" simulate "$F" -o "$T/b.h5" $R --resume "$T/g.h5"
damage s.h5 "d = f['/checkpoint/engine_state'][()]; del f['/checkpoint/engine_state']; f['/checkpoint/engine_state'] = d[:len(d)//2]"
bad "a truncated engine state" 2 "shorter" simulate "$F" -o "$T/b.h5" $R --resume "$T/s.h5"
damage n.h5 "d = f['/checkpoint/engine_state'][()]; d[100] = np.nan; f['/checkpoint/engine_state'][...] = d"
bad "a NaN-poisoned checkpoint" 2 "non-finite" simulate "$F" -o "$T/b.h5" $R --resume "$T/n.h5"
damage i.h5 "d = f['/checkpoint/engine_state'][()]; d[-5] = 1e9; f['/checkpoint/engine_state'][...] = d"
bad "an engine state with an index out of range" 2 "inconsistent" simulate "$F" -o "$T/b.h5" $R --resume "$T/i.h5"
damage t.h5 "del f['/scene'].attrs['text']; f['/scene'].attrs['text'] = 5"
bad "a scene attribute that is not text" 2 "/scene" simulate "$F" -o "$T/b.h5" $R --resume "$T/t.h5"
cp "$T/run.h5" "$T/m.h5"; $PY -c "import h5py; f = h5py.File('$T/m.h5', 'r+'); d = f['/checkpoint/measure/state'][()]; d[len(d)//2] = float('nan'); f['/checkpoint/measure/state'][...] = d"
bad "damaged measurement blocks" 2 "non-finite" compare "$T/m.h5" -o "$T/b.h5"
cp "$T/run.h5" "$T/allnan.h5"; $PY -c "import h5py; f = h5py.File('$T/allnan.h5', 'r+'); f['/checkpoint/measure/state'][...] = float('nan')"
bad "measurement blocks all NaN, ranked" 2 "non-finite" closures --against "$T/allnan.h5"
damage_run() {  # out, python statements on f (h5py.File of a copy of run.h5 opened r+)
  cp "$T/run.h5" "$T/$1"; $PY -c "import h5py, numpy as np; f = h5py.File('$T/$1', 'r+'); $2"
}
shorten() { echo "d = f['$1'][()]; del f['$1']; f['$1'] = d[:-3]"; }
damage_run shortT.h5 "$(shorten /observables/T/value)"
bad "a T profile shorter than its stripes" 2 "/observables/T/value" compare "$T/shortT.h5" -o "$T/b.h5"
damage_run nanq.h5 "f['/observables/q_x/error'][3] = np.nan"
bad "a NaN error bar, ranked" 2 "/observables/q_x/error" closures --against "$T/nanq.h5"
damage_run negerr.h5 "f['/observables/n/error'][0] = -1e-3"
bad "a negative error bar" 2 "negative error" fit "$T/negerr.h5" -o "$T/b.h5"
damage_run shift.h5 "f['/observables/stripes/centres'][...] = f['/observables/stripes/centres'][()] + 0.5"
bad "shifted stripe centres" 2 "/observables/stripes/centres" compare "$T/shift.h5" -o "$T/b.h5"
damage_run glob.h5 "f['/observables/global/pressure/value'][0] = np.inf"
bad "a non-finite global" 2 "/observables/global/pressure/value" compare "$T/glob.h5" -o "$T/b.h5"
damage_run ts.h5 "$(shorten /simulation/timeseries/wall_energy_left)"
[ -d "$(dirname "$G")/../python/granflux" ] && check "a short time series refused by Python's reader (InputError naming it)" "$PY -c 'import sys; sys.path.insert(0, \"$(dirname "$G")/../python\"); import granflux
try:
    granflux.load_run(\"$T/ts.h5\")
except granflux.InputError as e:
    sys.exit(0 if \"wall_energy_left\" in str(e) else 1)
sys.exit(1)'"
head -c 3000 "$T/run.h5" >"$T/cut.h5"
bad "a truncated file" 2 "cut.h5" compare "$T/cut.h5" -o "$T/b.h5"
echo "not hdf5" >"$T/text.h5"
bad "a file that is not HDF5" 2 "text.h5" fit "$T/text.h5" -o "$T/b.h5"

# Resume only the same dynamics.
bad "resume with another seed" 2 "simulation.seed" simulate "$F" -o "$T/b.h5" --resume "$T/short.h5" --set simulation.seed=2 --set measure.warmup=1e9
bad "resume with another alpha" 2 "system.alpha" simulate "$F" -o "$T/b.h5" --resume "$T/short.h5" --set system.alpha=0.8 --set measure.warmup=1e9

# Outputs: never an input, checked before the run, one writer at a time.
cp "$F" "$T/s.toml"; cp "$T/run.h5" "$T/keep.h5"
bad "solve onto its scene" 2 "overwrite the input" solve "$T/s.toml" -o "$T/s.toml"
check "the scene is intact" "cmp -s \"$F\" \"$T/s.toml\""
bad "fit onto its run" 2 "overwrite the input" fit "$T/keep.h5" -o "$T/keep.h5"
bad "compare onto its run" 2 "overwrite the input" compare "$T/keep.h5" -o "$T/keep.h5"
check "the run is intact" "cmp -s \"$T/run.h5\" \"$T/keep.h5\""
ln -s "$T/nowhere/r.h5" "$T/dangling.h5"; ln -s "$T/keep.h5" "$T/link.h5"
bad "an output that is a dangling symbolic link" 2 "symbolic link" solve "$F" -o "$T/dangling.h5"
bad "an output that is a link to another file" 2 "symbolic link" simulate "$F" -o "$T/link.h5" --set simulation.collisions=1000
check "... which stays as it was" "cmp -s \"$T/run.h5\" \"$T/keep.h5\" && [ -L \"$T/link.h5\" ]"
start=$(date +%s)
bad "an output directory that does not exist" 2 "-o" simulate "$F" -o "$T/no/such/dir/r.h5" --set simulation.collisions=100000000
check "... refused before the run" "[ \$(( \$(date +%s) - start )) -lt 5 ]"
"$G" simulate "$F" -o "$T/busy.h5" --set simulation.collisions=2000000000 >/dev/null 2>&1 &
pid=$!; for i in $(seq 100); do [ -e "$T/busy.h5.lock" ] && break; sleep 0.1; done; sleep 0.2  # the first holds the lock
bad "a second writer of one output" 2 "another granflux process" simulate "$F" -o "$T/busy.h5" --set simulation.collisions=1000
kill -TERM $pid; wait $pid
{ cat "$F"; for i in $(seq 700); do echo "# padding line $i ......................................................................................"; done; } >"$T/big.toml"
bad "a scene too large for its file" 2 "bytes" simulate "$T/big.toml" -o "$T/b.h5"

# Ranges that make no sense, and options validated as scene values are.
bad "a box too large for the cell grid" 2 "system.Ly" simulate "$F" -o "$T/b.h5" --set system.Ly=1e15
bad "N too small for a collision" 2 "system.N" simulate "$F" -o "$T/b.h5" --set system.N=1
bad "a sample interval beyond the run" 2 "simulation.sample_interval" simulate "$F" -o "$T/b.h5" --set simulation.sample_interval=1e12 --set simulation.collisions=1000
bad "a sample interval longer than the time limit" 2 "simulation.sample_interval" simulate "$F" -o "$T/b.h5" --set simulation.time=10 --set simulation.sample_interval=20
bad "a sample interval the clock cannot resolve" 2 "simulation.sample_interval" simulate "$F" -o "$T/b.h5" --set simulation.sample_interval=1e-300
bad "--tol 0" 2 "solver.tol" solve "$F" -o "$T/b.h5" --tol 0
bad "--tol -1" 2 "solver.tol" solve "$F" -o "$T/b.h5" --tol -1
bad "--wall-layer wider than the box" 2 "--wall-layer" compare "$T/run.h5" -o "$T/b.h5" --wall-layer 100
bad "--wall-layer negative" 2 "--wall-layer" compare "$T/run.h5" -o "$T/b.h5" --wall-layer -1
bad "--threads negative" 2 "--threads" sweep "$T/none.toml" --threads -5

# A run that cannot go on keeps what it measured and says why (exit 1, JSON and file).
rc=$(run simulate "$F" -o "$T/col.h5" --set simulation.tc=0 --set system.alpha=0.3 --set simulation.collisions=5000000 --json)
check "inelastic collapse: exit 1, JSON with the cause, a file" "[ $rc -eq 1 ] && $PY -c 'import json,h5py,sys; j=json.load(open(\"$T/o\")); f=h5py.File(\"$T/col.h5\"); sys.exit(0 if j[\"stopped\"].startswith(\"failed\") and \"collapse\" in j[\"error\"] and \"/simulation/timeseries/time\" in f else 1)'"

# Signals are answered even when no sample boundary comes.
"$G" simulate "$F" -o "$T/long.h5" --set simulation.sample_interval=1e6 --set simulation.collisions=2000000000 >/dev/null 2>&1 &
pid=$!; sleep 1; kill -INT $pid; t0=$(date +%s); ( sleep 20; kill -9 $pid 2>/dev/null ) & watchdog=$!; wait $pid; rc=$?; kill $watchdog 2>/dev/null
check "SIGINT inside a long sample interval: exit 130 within 10 s" "[ $rc -eq 130 ] && [ \$(( \$(date +%s) - t0 )) -lt 10 ]"
check "... the file says where it stopped" "$PY -c 'import h5py,sys; s=h5py.File(\"$T/long.h5\")[\"/simulation\"].attrs[\"stopped\"]; s=s.decode() if isinstance(s, bytes) else s; sys.exit(0 if \"within a sample interval\" in s else 1)'"

# Out of memory: a one-line message, not an abort (AddressSanitizer needs more address space than the
# limit leaves, so the sanitizer build skips it).
if [ "${3:-plain}" != sanitize ]; then
  rc=$( (ulimit -v 600000; "$G" simulate "$F" -o "$T/b.h5" --set system.N=30000000 --set system.Ly=3000000 >/dev/null 2>"$T/e"; echo $?) )
  check "out of memory: exit 1 with a message (got $rc)" "[ $rc -eq 1 ] && grep -q 'out of memory' \"$T/e\" && [ \$(wc -l <\"$T/e\") -eq 1 ]"
else
  echo "skip: out of memory under a memory limit (AddressSanitizer build)"
fi

# Sweeps: points with different keys, and points whose scene changed are run again.
cp "$F" "$T/base.toml"
printf '[sweep]\nscene = "base.toml"\nrun = ["solve"]\n[[points]]\n"system.alpha" = 0.9\n[[points]]\n"system.Ly" = 30.0\n' >"$T/pts.toml"
rc=$(run sweep "$T/pts.toml")
check "[[points]] with different keys gather (exit $rc)" "[ $rc -eq 0 ] && $PY -c 'import h5py,sys; f=h5py.File(\"$T/pts.h5\"); sys.exit(0 if len(f[\"/points\"]) == 2 else 1)'"
run sweep "$T/pts.toml" >/dev/null
check "an unchanged sweep recomputes nothing" "grep -q '0 run now, 2 from earlier' \"$T/e\""
sed -i 's/^Ly = 25.0/Ly = 26.0/' "$T/base.toml"
run sweep "$T/pts.toml" >/dev/null
check "an edited base scene reruns its points" "grep -q '2 run now, 0 from earlier' \"$T/e\""
sed -i 's/"system.Ly" = 30.0/"system.Ly" = 31.0/' "$T/pts.toml"
run sweep "$T/pts.toml" >/dev/null
check "an edited point reruns that point only" "grep -q '1 run now, 1 from earlier' \"$T/e\""
check "the table names each varying key's values in full" "grep -q 'system.alpha' \"$T/o\" && grep -q 'system.Ly' \"$T/o\" && grep -q 'P theory' \"$T/o\""
done1=$(ls -d "$T"/pts.d/point_00001 2>/dev/null || ls -d "$T"/*/point_00001 | head -1)
sed -i 's/^\([a-z_.]*\) .*/\1 nan/' "$done1/done"
bad "a damaged point summary" 2 "point_00001/done" sweep "$T/pts.toml"

# A full disk: exit 1, no file that looks complete, the previous checkpoint kept.
mkdir -p "$T/full"
if mount -t tmpfs -o size=1m tmpfs "$T/full" 2>/dev/null; then
  fill() { rm -f "$T/full/fill"; head -c $(( $(df -B1 --output=avail "$T/full" | tail -1) - $1 )) /dev/zero >"$T/full/fill" 2>/dev/null; }
  fill 8000
  bad "solve onto a full disk" 1 "disk full" solve "$F" -o "$T/full/a.h5"
  check "... leaves no file" "[ \"\$(ls \"$T/full\")\" = fill ]"
  rm -f "$T/full/fill"
  cp "$T/short.h5" "$T/full/r.h5.checkpoint"
  fill 20000
  bad "simulate onto a full disk" 1 "disk full" simulate "$F" -o "$T/full/r.h5" --set simulation.checkpoint_every=1 --set simulation.collisions=400000
  check "... keeps the previous checkpoint and writes no result" "cmp -s \"$T/full/r.h5.checkpoint\" \"$T/short.h5\" && [ ! -e \"$T/full/r.h5\" ]"
  umount "$T/full"
else
  echo "skip: full-disk cases (mounting a small tmpfs is not allowed here)"
fi
rm -rf "$T"
echo "reliability: $passes passed, $fails failed"
[ $fails -eq 0 ]
