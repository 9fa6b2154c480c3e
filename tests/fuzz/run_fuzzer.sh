#!/usr/bin/env bash
# run_fuzzer.sh HARNESS CORPUS SECONDS: runs a libFuzzer harness for SECONDS on a copy of the corpus
# (the checked-in corpus stays as it is) and reports how many inputs it ran; any crash fails.
set -uo pipefail
H=$(readlink -f "$1"); C=$2; S=$3; W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
cp -r "$C/." "$W/"
cd "$W" && "$H" -max_total_time="$S" -max_len=4096 -rss_limit_mb=2048 -print_final_stats=1 "$W" >"$W/log" 2>&1
rc=$?
grep -E "stat::number_of_executed_units|ERROR|Exception|SUMMARY|==[0-9]+==" "$W/log" | head -20
echo "$(basename "$H"): exit $rc, $(grep -c '' <(ls "$W")) corpus files after the run"
exit $rc
