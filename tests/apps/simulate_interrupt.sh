#!/usr/bin/env bash
# SIGINT during `trady simulate`: the run stops, its report and outputs hold what it simulated,
# marked interrupted, and it exits 5. The scenario keeps flying after Complete for a long time.
# Usage: simulate_interrupt.sh TRADY DIR
set -euo pipefail
trady=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
"$trady" scenario show >"$dir/long.yaml"
sed -i 's/^end_time_s: .*/end_time_s: 100000/; s/^terminal_dwell_s: [0-9.]*/terminal_dwell_s: 100000/' "$dir/long.yaml"
grep -q '^terminal_dwell_s: 100000' "$dir/long.yaml"
"$trady" simulate "$dir/long.yaml" --quiet --no-plots --out "$dir/out" >"$dir/stdout" 2>"$dir/stderr" &
pid=$!
sleep 2
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
fail() { echo "simulate_interrupt: $*" >&2; cat "$dir/stdout" "$dir/stderr" >&2; exit 1; }
[[ $rc -eq 5 ]] || fail "exit code $rc, expected 5 (interrupted)"
grep -q "trady: interrupted: stopped on request at t = " "$dir/stderr" || fail "no interrupt message"
for f in events.csv trace.csv summary.json scenario.yaml; do [[ -s "$dir/out/$f" ]] || fail "$f is missing"; done
grep -q '"status": "interrupted"' "$dir/out/summary.json" || fail "summary.json is not marked interrupted"
echo "simulate_interrupt: stopped, $(($(wc -l <"$dir/out/trace.csv") - 1)) trace rows written, marked interrupted"
