#!/usr/bin/env bash
# SIGINT during a model's campaign: no new run starts, the finished runs are reported and written.
# Usage: verify_interrupt.sh TRADY DIR
set -euo pipefail
trady=$1
dir=$2
rm -rf "$dir"
mkdir -p "$(dirname "$dir")"
"$trady" verify cart_pole --spec 'G(!event(fall))' --runs 200000 --jobs 2 --out "$dir" >"$dir.stdout" 2>"$dir.stderr" &
pid=$!
sleep 2
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
fail() { echo "verify_interrupt: $*" >&2; cat "$dir.stdout" "$dir.stderr" >&2; exit 1; }
[[ $rc -eq 5 ]] || fail "exit code $rc, expected 5 (interrupted)"
grep -q "interrupted: [0-9]* of 200000 runs finished" "$dir.stderr" || fail "no interrupt message"
[[ -f "$dir/runs.csv" ]] || fail "runs.csv is missing"
runs=$(($(wc -l <"$dir/runs.csv") - 1))
[[ $runs -gt 0 && $runs -lt 200000 ]] || fail "runs.csv holds $runs runs"
grep -q "campaign of cart_pole: $runs runs" "$dir.stdout" || fail "the report does not cover the $runs finished runs"
echo "verify_interrupt: stopped after $runs runs, reported and written"
