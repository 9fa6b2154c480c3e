#!/usr/bin/env bash
# Whole-program A/B of `granflux simulate`: two builds alternate on the benchmark scene (phi0 = 0.4,
# alpha = 0.9, Lx = 20, sawtooth walls, no measurement) at N = 256, 4096 and 65536; the figure is the
# ratio B/A of collisions per CPU second, median over ROUNDS alternating pairs (A first, then B).
#   bash bench/simulate_ab.sh OLD_GRANFLUX NEW_GRANFLUX [ROUNDS]   (about 3 min with 5 rounds)
set -euo pipefail
A=$(readlink -f "$1"); B=$(readlink -f "$2"); ROUNDS=${3:-5}; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cat >"$T/scene.toml" <<'SCENE'
[system]
N = 256
Lx = 20.0
Ly = 25.0
alpha = 0.9
SCENE
rate() { "$1" simulate "$T/scene.toml" -o "$T/run.h5" --set system.N=$2 --set system.Ly=$3 \
           --set simulation.collisions=$4 --json 2>/dev/null |
         /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["collisions_per_second"])'; }
printf "%6s %14s %14s %8s %s\n" N "A coll/s" "B coll/s" "B/A" "(medians of $ROUNDS pairs; B/A per pair: min-max)"
for N in 256 4096 65536; do
  Ly=$(/usr/bin/python3 -c "print($N * 3.141592653589793 / (4 * 0.4) / 20.0)")
  coll=$((N < 4096 ? 4000000 : 8000000))
  ra=(); rb=(); q=()
  for r in $(seq "$ROUNDS"); do
    a=$(rate "$A" $N $Ly $coll); b=$(rate "$B" $N $Ly $coll)
    ra+=("$a"); rb+=("$b"); q+=("$(/usr/bin/python3 -c "print($b / $a)")")
  done
  /usr/bin/python3 - "$N" "${ra[*]}" "${rb[*]}" "${q[*]}" <<'PY'
import statistics as s, sys
n, a, b, q = sys.argv[1], *(list(map(float, x.split())) for x in sys.argv[2:])
print(f"{n:>6} {s.median(a):14.4g} {s.median(b):14.4g} {s.median(q):8.3f} ({min(q):.3f}-{max(q):.3f})")
PY
done
