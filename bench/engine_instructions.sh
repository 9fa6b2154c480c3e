#!/usr/bin/env bash
# Work and cache misses per collision of the event engine, counted by callgrind (deterministic, so
# unaffected by a busy host): instructions per collision at N = 256 ... 65536 with the misses of a
# 512 KB cache (the L2 of this machine's processor), then at N = 65536 the misses of a simulated
# last-level cache of 2, 4, 8 and 16 MB, i.e. how much cache the engine needs before its cost stops
# depending on the memory's latency; last N = 65536 without the look-ahead prefetch (its
# instructions are the price of hiding misses). Scene of bench_engine_throughput.
# usage: bench/engine_instructions.sh [COLLISIONS]   (needs the release build and valgrind; ~6 min)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$root/build/release/bench/bench_engine_instructions"
M="${1:-200000}"
[[ -x "$bin" ]] || { echo "engine_instructions.sh: $bin not built (cmake --build build/release)" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "engine_instructions.sh: valgrind not found (apt-get install valgrind)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# run N LL_BYTES [LOOK_AHEAD]: prints N, MB, look-ahead, then per collision Ir, D1 read+write misses, LL misses
run() {
  local out="$tmp/cg.$1.$2.${3:-x}"
  local line
  line=$(valgrind --tool=callgrind --cache-sim=yes --D1=32768,8,64 --LL="$2",16,64 \
    --toggle-collect='measured*' --callgrind-out-file="$out" "$bin" "$1" "$M" ${3:-} 2>/dev/null)
  awk -v line="$line" -v n="$1" -v ll="$2" '
    /^events:/ { for (k = 2; k <= NF; ++k) name[k - 1] = $k }
    /^totals:/ { for (k = 2; k <= NF; ++k) v[name[k - 1]] = $k }
    END {
      split(line, f, " "); m = f[2]; bytes = f[6]; la = f[8]
      printf "%7d %7.1f %4d %6.2f %9.0f %9.2f %9.2f\n", n, bytes / 1e6, la, ll / 1048576,
             v["Ir"] / m, (v["D1mr"] + v["D1mw"]) / m, (v["DLmr"] + v["DLmw"]) / m
    }' "$out"
}
echo "# $M collisions after 20 per disk; per collision: instructions, L1 misses (32 KB), LL misses"
printf "%7s %7s %4s %6s %9s %9s %9s\n" N MB LA LL_MB Ir/coll D1miss LLmiss
for n in 256 4096 32768 65536; do run "$n" $((512 << 10)); done
for ll in 2 4 8 16; do run 65536 $((ll << 20)); done
run 65536 $((4 << 20)) 0
