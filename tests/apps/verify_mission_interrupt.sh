#!/usr/bin/env bash
# SIGINT during the mission's campaign: no new run starts, the finished runs are reported and written.
# Usage: verify_mission_interrupt.sh TRADY DIR
set -euo pipefail
trady=$1
dir=$2
rm -rf "$dir"
mkdir -p "$(dirname "$dir")"
"$trady" verify --runs 100000 --jobs 2 --quiet --out "$dir" >"$dir.stdout" 2>"$dir.stderr" &
pid=$!
sleep 3
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
fail() { echo "verify_mission_interrupt: $*" >&2; cat "$dir.stdout" "$dir.stderr" >&2; exit 1; }
[[ $rc -eq 5 ]] || fail "exit code $rc, expected 5 (interrupted)"
grep -q "interrupted: [0-9]* of 100000 runs finished" "$dir.stderr" || fail "no interrupt message"
[[ -f "$dir/runs.csv" && -f "$dir/report.md" && -f "$dir/report.json" ]] || fail "runs.csv, report.md or report.json is missing"
runs=$(($(wc -l <"$dir/runs.csv") - 1))
[[ $runs -gt 0 && $runs -lt 100000 ]] || fail "runs.csv holds $runs runs"
grep -q "\"runs\": $runs," "$dir/report.json" || fail "report.json does not cover the $runs finished runs"
echo "verify_mission_interrupt: stopped after $runs runs, reported and written"
