#!/usr/bin/env bash
# A result folder holds one case: a rerun with another configuration refuses with one line saying
# what to do; --fresh moves the earlier results to previous.1 and starts over; --restart moves them
# aside and keeps the finished points whose inputs are unchanged, with the tables of a fresh run
# of the changed case. A run in progress is marked, and a second run into its folder refuses.
# Usage: folder_guard.sh PDAMP WORK_FOLDER
set -euo pipefail
pdamp=$1; work=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
rm -rf "$work"; mkdir -p "$work"
run() { "$pdamp" run "$here/sdof_study.toml" --no-plot -j 2 "$@"; }
# The changed case: one more frequency (the points are numbered anew; 3 x 6 of them are unchanged).
changed=(--set "sweep.frequencies=[16.0, 17.0, 18.0, 19.0, 20.0, 21.0, 22.0]")

run -o "$work/out" -q
if run -o "$work/out" -q "${changed[@]}" 2> "$work/refused.err"; then echo "FAIL: mixed two cases"; exit 1; fi
grep -q "holds another case.s results.*--fresh.*--restart" "$work/refused.err" \
  || { echo "FAIL: unclear refusal:"; cat "$work/refused.err"; exit 1; }
(( $(wc -l < "$work/refused.err") == 1 )) || { echo "FAIL: more than one line"; cat "$work/refused.err"; exit 1; }

# --restart: the points whose inputs (case, seed, frequency, amplitude, step) are unchanged are
# kept, the rest computed; the tables are those of a fresh run of the changed case.
run -o "$work/fresh_changed" -q "${changed[@]}"
run -o "$work/out" -v --restart "${changed[@]}" > "$work/restart.log" 2> "$work/restart.err"
grep -q "previous.1; 18 finished point(s) with unchanged inputs are kept" "$work/restart.err" \
  || { echo "FAIL: --restart did not keep the unchanged points:"; cat "$work/restart.err"; exit 1; }
# A run's refinement slots (8 per run, sweep.refine_points) are planned from all its requested
# points, so a run with a new frequency plans them anew: 3 new points and 3 x 8 slots.
(( $(grep -c '^finished point' "$work/restart.log") == 3 + 24 )) \
  || { echo "FAIL: --restart did not compute only the 3 new points and their runs' refinement slots"; exit 1; }
[[ -s $work/out/previous.1/frf.csv ]] || { echo "FAIL: old results not moved aside"; exit 1; }
same_tables "$work/fresh_changed" "$work/out"

# --fresh: the earlier results are moved aside and every point is computed again.
run -o "$work/out" -v --fresh > "$work/fresh.log" 2> "$work/fresh.err"
[[ -s $work/out/previous.2/frf.csv ]] || { echo "FAIL: --fresh did not move the results aside"; exit 1; }
(( $(grep -c '^finished point' "$work/fresh.log") == $(ls "$work/out/points" | wc -l) )) \
  || { echo "FAIL: --fresh did not compute every point"; exit 1; }

# Result files of unknown origin (no manifest) are not mixed with new ones.
mkdir -p "$work/foreign"; echo "x,y" > "$work/foreign/frf.csv"
if run -o "$work/foreign" -q 2> "$work/foreign.err"; then echo "FAIL: wrote beside foreign results"; exit 1; fi
grep -q "without a manifest" "$work/foreign.err" || { echo "FAIL: unclear message"; cat "$work/foreign.err"; exit 1; }

# A run in progress is marked; a second run into the same folder refuses while it lives.
"$pdamp" run "$here/sdof_study.toml" --no-plot -j 2 -o "$work/busy" -q --set "sweep.max_cycles=40" \
  --set "sweep.tolerance=1e-12" &
pid=$!
for _ in $(seq 100); do [[ -e $work/busy/running.json ]] && break; sleep 0.1; done
[[ -e $work/busy/running.json ]] || { echo "FAIL: no running marker"; kill "$pid"; exit 1; }
grep -q "\"pid\": $pid" "$work/busy/running.json" || { echo "FAIL: marker without the pid"; kill "$pid"; exit 1; }
if run -o "$work/busy" -q --set "sweep.max_cycles=40" --set "sweep.tolerance=1e-12" 2> "$work/busy.err"; then
  echo "FAIL: two runs in one folder"; kill "$pid"; exit 1
fi
grep -q "is writing into this folder" "$work/busy.err" || { echo "FAIL: unclear message"; cat "$work/busy.err"; exit 1; }
kill -TERM "$pid"; wait "$pid" || true
[[ ! -e $work/busy/running.json ]] || { echo "FAIL: marker left after the run stopped"; exit 1; }
echo "PASS"
