#!/usr/bin/env bash
# SIGINT (or SIGTERM) stops a run: the finished points are kept, every point in progress writes a
# checkpoint at the end of its current cycle, the manifest says "stopped", the exit status is
# 128 + the signal and one line says how to resume; the rerun continues the checkpointed points
# and completes the study with the tables of an uninterrupted run. A second SIGINT stops the
# program at once (no half-written file: the rerun still gives the same tables).
# Usage: stop_on_signal.sh PDAMP WORK_FOLDER
set -euo pipefail
pdamp=$1; work=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
rm -rf "$work"; mkdir -p "$work"
run() { "$pdamp" run "$here/sdof_study.toml" --no-plot -j 2 "$@"; }
run -o "$work/reference" -q

total_saved=0
for sig in INT TERM; do
  out=$work/stopped_$sig
  "$pdamp" run "$here/sdof_study.toml" --no-plot -j 2 -o "$out" -v > "$out.log" 2> "$out.err" &
  pid=$!
  for _ in $(seq 200); do grep -q '^finished point' "$out.log" 2>/dev/null && break; sleep 0.05; done
  kill -"$sig" "$pid"
  status=0; wait "$pid" || status=$?
  expected=$((128 + $(kill -l "$sig")))
  (( status == expected )) || { echo "FAIL: SIG$sig exit status $status, expected $expected"; cat "$out.err"; exit 1; }
  grep -q "stopped by SIG$sig: .* to resume, run the same command again" "$out.err" \
    || { echo "FAIL: no resume line"; cat "$out.err"; exit 1; }
  grep -q '"status": "stopped"' "$out/manifest.json" || { echo "FAIL: manifest not marked stopped"; exit 1; }
  [[ ! -e $out/running.json ]] || { echo "FAIL: running marker left"; exit 1; }
  # The points in progress wrote a checkpoint at the end of their current cycle (run.checkpoint_*
  # defaults: by time only, so nothing else was written in this short run), and continue from it.
  # (None when the signal fell between two points of every worker: rare, so both signals together
  # must have checkpointed some.)
  saved=$(sed -n 's/.*, \([0-9]*\) point(s) in progress checkpointed.*/\1/p' "$out.err")
  saved=${saved:-0}
  total_saved=$((total_saved + saved))
  files=$(ls "$out/points" | grep -c '\.ckpt\.[ab]$' || true)
  (( saved == files )) \
    || { echo "FAIL: stop line says '${saved}' points checkpointed, $files checkpoint files"; cat "$out.err"; exit 1; }
  run -o "$out" > /dev/null 2> "$out.err2"
  (( $(grep -c 'continues from its checkpoint' "$out.err2" || true) == saved )) \
    || { echo "FAIL: the rerun did not continue the $saved checkpointed points"; cat "$out.err2"; exit 1; }
  same_tables "$work/reference" "$out"
  echo "SIG$sig: stopped with $saved checkpoint(s), resumed, identical"
done

(( total_saved > 0 )) || { echo "FAIL: no point in progress wrote a checkpoint when stopped"; exit 1; }

# Two SIGINTs: the second one ends the program at once (killed by the signal, no resume line).
out=$work/twice
"$pdamp" run "$here/sdof_study.toml" --no-plot -j 2 -o "$out" -v > "$out.log" 2> "$out.err" &
pid=$!
for _ in $(seq 200); do grep -q '^finished point' "$out.log" 2>/dev/null && break; sleep 0.05; done
kill -INT "$pid"; sleep 0.01; kill -INT "$pid" 2>/dev/null || true
wait "$pid" || true
run -o "$out" -q
same_tables "$work/reference" "$out"
echo "PASS"
