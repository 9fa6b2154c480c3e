#!/usr/bin/env bash
# Snapshots: the H5MD layout read back by an independent reader (h5py), velocities against the time
# series' kinetic energy, a resumed run's snapshots equal to an uninterrupted one's, and the picture and
# the movie of `granflux snapshot` real images.
set -u
G=$(readlink -f "$1"); SRC=$(readlink -f "$2"); T=$(mktemp -d); fails=0; passes=0; PY=/usr/bin/python3
check() { if eval "$2"; then passes=$((passes+1)); else echo "FAIL: $1"; fails=$((fails+1)); fi; }
F="$SRC/examples/fig2.toml"
S="--set simulation.snapshot_every=100 --set simulation.sample_interval=50 --set measure.warmup=1e9"
"$G" simulate "$F" -o "$T/A.h5" --set simulation.collisions=200000 $S >/dev/null 2>&1
"$G" simulate "$F" -o "$T/B1.h5" --set simulation.collisions=100000 $S >/dev/null 2>&1
"$G" simulate "$F" -o "$T/B2.h5" --resume "$T/B1.h5" --set simulation.collisions=200000 $S >/dev/null 2>&1
"$G" simulate "$F" -o "$T/C.h5" --set simulation.collisions=50000 $S --set simulation.snapshot_file=\"$T/C_snapshots.h5\" >/dev/null 2>&1
cat >"$T/layout.py" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
h = f["/h5md"]
assert list(h.attrs["version"]) == [1, 1], "h5md version"
assert "name" in h["author"].attrs and "name" in h["creator"].attrs and "version" in h["creator"].attrs
box = f["/particles/all/box"]
assert int(box.attrs["dimension"]) == 2 and [b.decode() for b in box.attrs["boundary"]] == ["none", "periodic"]
assert np.allclose(box["edges"][()], [20.0, 25.0])
frames = None
for element in ("position", "velocity"):
    g = f["/particles/all/" + element]
    step, time, value = g["step"], g["time"], g["value"]
    assert step.dtype.kind == "i" and time.dtype.kind == "f" and value.dtype.kind == "f"
    assert value.ndim == 3 and value.shape[1] == 256 and value.shape[2] == 2
    assert step.shape == time.shape == (value.shape[0],)
    assert np.all(np.diff(time[()]) > 0) and np.all(np.diff(step[()]) >= 0)
    frames = value.shape[0]
x = f["/particles/all/position/value"][()]
assert np.all(np.abs(x[..., 0]) <= 9.5 + 1e-12) and np.all((x[..., 1] >= 0) & (x[..., 1] < 25.0))
# Velocities against the time series: at each snapshot's time, sum v^2 / (2 N) is the kinetic energy.
ts = f["/simulation/timeseries"]
t, ke = ts["time"][()], ts["kinetic_energy_per_particle"][()]
v = f["/particles/all/velocity/value"][()]
for k, tk in enumerate(f["/particles/all/velocity/time"][()]):
    i = np.flatnonzero(t == tk)
    assert len(i) == 1, f"snapshot {k} at t = {tk} is not at a sample boundary"
    assert abs(0.5 * np.sum(v[k] ** 2) / v.shape[1] / ke[i[0]] - 1) < 1e-10
print(frames)
PY
frames=$($PY "$T/layout.py" "$T/A.h5" 2>"$T/err")
check "H5MD layout, read back by h5py ($(tail -1 "$T/err"))" "[ -n \"$frames\" ] && [ \"$frames\" -ge 3 ]"
check "a resumed run's snapshots equal the uninterrupted run's bit for bit" "$PY -c 'import h5py,numpy as np,sys; a=h5py.File(\"$T/A.h5\"); b=h5py.File(\"$T/B2.h5\"); sys.exit(0 if all(np.array_equal(a[\"/particles/all/\"+e+\"/\"+d][()], b[\"/particles/all/\"+e+\"/\"+d][()]) for e in (\"position\",\"velocity\") for d in (\"step\",\"time\",\"value\")) else 1)'"
check "snapshots into a file of their own" "$PY -c 'import h5py,sys; f=h5py.File(\"$T/C_snapshots.h5\"); r=h5py.File(\"$T/C.h5\"); sys.exit(0 if \"/particles/all/position/value\" in f and \"/h5md\" not in r else 1)'"
"$G" snapshot "$T/A.h5" --index 1 --png "$T/one.png" >/dev/null 2>&1; rc=$?
"$G" snapshot "$T/A.h5" --movie "$T/all.gif" --color density >/dev/null 2>&1; rc2=$?
"$G" snapshot "$T/C.h5" --time 1e9 --png "$T/last.png" >/dev/null 2>&1; rc3=$?
cat >"$T/image.py" <<'PY'
import sys
from PIL import Image
im = Image.open(sys.argv[1])
frames = getattr(im, "n_frames", 1)
colours = len(set(im.convert("RGB").getdata()))
sys.exit(0 if im.size[0] > 300 and im.size[1] > 300 and colours > 50 and frames >= int(sys.argv[2]) else 1)
PY
check "snapshot --png draws a real picture" "[ $rc -eq 0 ] && $PY \"$T/image.py\" \"$T/one.png\" 1"
check "snapshot --movie renders every snapshot" "[ $rc2 -eq 0 ] && $PY \"$T/image.py\" \"$T/all.gif\" $frames"
check "snapshot of a run whose snapshots are in their own file" "[ $rc3 -eq 0 ] && [ -s \"$T/last.png\" ]"
"$G" snapshot "$T/A.h5" --movie "$T/all.mp4" >/dev/null 2>&1; rc=$?
n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$T/all.mp4" 2>/dev/null)
check "snapshot --movie .mp4 (ffmpeg) holds every snapshot ($n frames)" "[ $rc -eq 0 ] && [ \"$n\" = \"$frames\" ]"
"$G" snapshot "$T/A.h5" --index 999 --png "$T/x.png" >/dev/null 2>"$T/e"; rc=$?
check "an index beyond the snapshots: exit 2 naming --index" "[ $rc -eq 2 ] && grep -q -- '--index' \"$T/e\""
"$G" simulate "$F" -o "$T/none.h5" --set simulation.collisions=20000 >/dev/null 2>&1
"$G" snapshot "$T/none.h5" --png "$T/x.png" >/dev/null 2>"$T/e"; rc=$?
check "a run without snapshots: exit 2 saying so" "[ $rc -eq 2 ] && grep -q 'no snapshots' \"$T/e\""
check "a run without snapshots has no H5MD groups" "$PY -c 'import h5py,sys; f=h5py.File(\"$T/none.h5\"); sys.exit(0 if \"/h5md\" not in f and \"/particles\" not in f else 1)'"
rm -rf "$T"
echo "snapshots: $passes passed, $fails failed"
[ $fails -eq 0 ]
