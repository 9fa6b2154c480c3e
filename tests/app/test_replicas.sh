#!/usr/bin/env bash
# Replicated runs from the command line: the same file on 1 and 2 threads, a resumed run and an
# interrupted-then-resumed one equal to the uninterrupted run bit for bit (tests/app/h5_same.py),
# replicas per sweep point, one-line errors; with "mpi", the same file under mpirun -n 2.
set -u
G=$(readlink -f "$1"); SRC=$(readlink -f "$2"); MODE="${3:-quick}"; T=$(mktemp -d); fails=0; passes=0
check() { if eval "$2"; then passes=$((passes+1)); else echo "FAIL: $1"; fails=$((fails+1)); fi; }
same() { /usr/bin/python3 "$SRC/tests/app/h5_same.py" "$1" "$2"; }
if [ "$MODE" = mpi ] && ! command -v mpirun >/dev/null; then echo "replicas (mpi): no mpirun, skipped"; exit 0; fi
S="$SRC/examples/fig2.toml"
W="--set measure.warmup=1000"  # a given warm-up: the automatic one may end at half the budget
run() { "$G" simulate "$S" --replicas 2 $W --set simulation.collisions=600000 "$@" >/dev/null 2>>"$T/log"; }

run -o "$T/t2.h5" --threads 2; rc=$?
check "2 replicas on 2 threads (exit 0)" "[ $rc -eq 0 ]"
if [ "$MODE" = mpi ]; then
  ASAN_OPTIONS=detect_leaks=0 mpirun -x ASAN_OPTIONS --allow-run-as-root --oversubscribe -n 2 \
    "$G" simulate "$S" --replicas 2 $W --set simulation.collisions=600000 -o "$T/mpi.h5" >/dev/null 2>>"$T/log"; rc=$?
  check "mpirun -n 2 (exit 0)" "[ $rc -eq 0 ]"
  check "mpirun -n 2 writes the file of 2 threads, bit for bit" "same '$T/t2.h5' '$T/mpi.h5'"
  ASAN_OPTIONS=detect_leaks=0 mpirun -x ASAN_OPTIONS --allow-run-as-root --oversubscribe -n 2 \
    "$G" simulate "$S" --replicas 3 $W --set simulation.collisions=600000 -o "$T/mpi3.h5" >/dev/null 2>>"$T/log"
  "$G" simulate "$S" --replicas 3 $W --set simulation.collisions=600000 -o "$T/t3.h5" --threads 1 >/dev/null 2>>"$T/log"
  check "3 replicas on 2 ranks equal 3 on one thread" "same '$T/t3.h5' '$T/mpi3.h5'"
  ASAN_OPTIONS=detect_leaks=0 timeout 300 mpirun -x ASAN_OPTIONS --allow-run-as-root --oversubscribe -n 3 \
    "$G" simulate "$S" --replicas 2 $W --set simulation.collisions=600000 -o "$T/mpi23.h5" >/dev/null 2>>"$T/log"; rc=$?
  check "2 replicas on 3 ranks (one idle) equal 2 threads" "[ $rc -eq 0 ] && same '$T/t2.h5' '$T/mpi23.h5'"
  tgt=(simulate "$S" --replicas 2 --set 'measure.target="q_outer"' --set measure.target_rel_error=0.003 --set simulation.collisions=100000000)
  ASAN_OPTIONS=detect_leaks=0 timeout 300 mpirun -x ASAN_OPTIONS --allow-run-as-root --oversubscribe -n 2 \
    "$G" "${tgt[@]}" -o "$T/mpit.h5" >/dev/null 2>>"$T/log"; rc=$?
  "$G" "${tgt[@]}" -o "$T/tt.h5" --threads 2 >/dev/null 2>>"$T/log"
  check "a pooled target over 2 ranks stops where 2 threads do" "[ $rc -eq 0 ] && same '$T/tt.h5' '$T/mpit.h5'"
else
  run -o "$T/t1.h5" --threads 1
  check "the same file on 1 thread as on 2" "same '$T/t2.h5' '$T/t1.h5'"
  check "the file pools both replicas" "/usr/bin/python3 -c 'import h5py,json,sys; f=h5py.File(\"$T/t2.h5\"); j=json.loads(f[\"/simulation\"].attrs[\"summary\"]); sys.exit(0 if j[\"replicas_pooled\"]==2 and \"1\" in f[\"/replicas\"] and \"replica_scatter\" in f[\"/observables/checks\"] else 1)'"
  "$G" simulate "$S" --replicas 2 $W --set simulation.collisions=300000 -o "$T/half.h5" >/dev/null 2>>"$T/log"
  run -o "$T/res.h5" --resume "$T/half.h5"
  check "a finished run resumed to a larger budget equals the straight run" "same '$T/t2.h5' '$T/res.h5'"
  long=(simulate "$S" --replicas 2 $W --set simulation.collisions=2000000)
  "$G" "${long[@]}" -o "$T/int.h5" >/dev/null 2>>"$T/log" & p=$!
  for _ in $(seq 1200); do [ -f "$T/int.h5.checkpoint" ] && break; sleep 0.05; done  # under way
  kill -INT $p 2>/dev/null; wait $p; rc=$?
  check "SIGINT stops the replicas (exit 130)" "[ $rc -eq 130 ]"
  "$G" "${long[@]}" -o "$T/int2.h5" --resume "$T/int.h5" >/dev/null 2>>"$T/log"
  "$G" "${long[@]}" -o "$T/long.h5" >/dev/null 2>>"$T/log"
  check "an interrupted run resumed equals the uninterrupted run" "same '$T/long.h5' '$T/int2.h5'"
  "$G" "${long[@]}" -o "$T/kill.h5" >/dev/null 2>>"$T/log" & p=$!
  for _ in $(seq 1200); do [ -f "$T/kill.h5.checkpoint" ] && break; sleep 0.05; done  # the first one
  kill -KILL $p 2>/dev/null; wait $p 2>/dev/null
  check "a killed run leaves its periodic checkpoint" "[ -f '$T/kill.h5.checkpoint' ] && [ ! -f '$T/kill.h5' ]"
  "$G" "${long[@]}" -o "$T/kill2.h5" --resume "$T/kill.h5.checkpoint" >/dev/null 2>>"$T/log"
  check "resumed from the periodic checkpoint it equals the uninterrupted run" "same '$T/long.h5' '$T/kill2.h5'"
  tgt=(simulate "$S" --replicas 2 --set 'measure.target="q_outer"' --set measure.target_rel_error=0.002 --set simulation.collisions=100000000)
  "$G" "${tgt[@]}" -o "$T/tt.h5" >/dev/null 2>>"$T/log"
  "$G" "${tgt[@]}" -o "$T/ti.h5" >/dev/null 2>>"$T/log" & p=$!
  for _ in $(seq 1200); do [ -f "$T/ti.h5.checkpoint" ] && break; sleep 0.05; done
  kill -INT $p 2>/dev/null; wait $p; rc=$?
  "$G" "${tgt[@]}" -o "$T/ti2.h5" --resume "$T/ti.h5" >/dev/null 2>>"$T/log"
  check "a pooled target run interrupted and resumed stops where the uninterrupted one does" "[ $rc -eq 130 ] && same '$T/tt.h5' '$T/ti2.h5'"
  "$G" compare "$T/t2.h5" --json >"$T/cmp.json" 2>>"$T/log"; rc=$?
  check "compare reads the pooled run" "[ $rc -eq 0 ] && grep -q chi2 '$T/cmp.json'"
  cp "$S" "$T/base.toml"
  printf '[sweep]\nscene = "base.toml"\nrun = ["simulate"]\n[grid]\n"simulation.replicas" = [2]\n"simulation.collisions" = [200000]\n' >"$T/sw.toml"
  "$G" sweep "$T/sw.toml" >/dev/null 2>>"$T/log"; rc=$?
  check "a sweep point runs its replicas" "[ $rc -eq 0 ] && /usr/bin/python3 -c 'import h5py,sys; sys.exit(0 if \"replicas\" in h5py.File(\"$T/sw.d/point_00000/run.h5\") and h5py.File(\"$T/sw.h5\")[\"/summary/sim.replicas_pooled\"][0] == 2 else 1)'"
  col=(simulate "$S" --replicas 4 --set simulation.tc=0 --set simulation.collisions=600000 --set measure.warmup=500)
  "$G" "${col[@]}" --set system.alpha=0.6 -o "$T/col.h5" --json >"$T/col.json" 2>"$T/col.err"; rc=$?
  check "a collapsed replica is reported and the others kept (exit 0)" "[ $rc -eq 0 ] && grep -q 'failed and is left out' '$T/col.err' && /usr/bin/python3 -c 'import h5py,json,sys; j=json.load(open(\"$T/col.json\")); f=h5py.File(\"$T/col.h5\"); bad=[k for k in f[\"/replicas\"] if k != \"pooled\" and \"failure\" in f[\"/replicas\"][k].attrs]; sys.exit(0 if j[\"replicas_failed\"]==1 and j[\"replicas_pooled\"]==3 and len(bad)==1 and len(f[\"/replicas/pooled\"])==3 else 1)'"
  "$G" "${col[@]}" --set system.alpha=0.5 -o "$T/col2.h5" --json >"$T/col2.json" 2>/dev/null; rc=$?
  check "every replica collapsed: exit 1 with the cause" "[ $rc -eq 1 ] && grep -q 'every replica failed' '$T/col2.json'"
  "$G" simulate "$S" -o "$T/bad.h5" --replicas 0 >/dev/null 2>"$T/e"; rc=$?
  check "--replicas 0 is refused (exit 2, one line)" "[ $rc -eq 2 ] && [ \$(wc -l <'$T/e') -eq 1 ] && grep -q replicas '$T/e'"
  "$G" simulate "$S" -o "$T/bad.h5" --resume "$T/t2.h5" >/dev/null 2>"$T/e"; rc=$?
  check "a replicated file does not resume a single run" "[ $rc -eq 2 ] && grep -q simulation.replicas '$T/e'"
fi
[ $fails -eq 0 ] || cat "$T/log"
rm -rf "$T"
echo "replicas ($MODE): $passes passed, $fails failed"
[ $fails -eq 0 ]
