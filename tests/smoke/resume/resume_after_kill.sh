#!/usr/bin/env bash
# A study killed with SIGKILL at random moments, then rerun into the same folder, writes tables
# byte-identical to an uninterrupted run's; the rerun takes every point the killed run had
# announced as finished (they are in the journal before the line is printed) and computes only
# the others: at most the points that were in progress, and those not yet started.
# Usage: resume_after_kill.sh PDAMP WORK_FOLDER [SWEEP_MODE [KILLS]]
set -euo pipefail
pdamp=$1; work=$2; mode=${3:-independent}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
rm -rf "$work"; mkdir -p "$work"
args=("$here/sdof_study.toml" --no-plot -j 2 --set "sweep.mode=\"$mode\"")
run() { "$pdamp" run "${args[@]}" "$@"; }

start=$(date +%s.%N)
run -o "$work/reference" -q
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
total=$(ls "$work/reference/points" | wc -l)
echo "uninterrupted: $total points in $wall s"

for seed in $(seq 11 $((10 + ${4:-4}))); do
  out=$work/killed_$seed
  # The moment of the kill: a fraction in [0.05, 0.85) of the uninterrupted run's time, from the seed.
  delay=$(awk -v s="$seed" -v w="$wall" 'BEGIN { srand(s); printf "%.3f", w * (0.05 + 0.8 * rand()) }')
  "$pdamp" run "${args[@]}" -o "$out" -v > "$out.log1" 2> "$out.err1" &  # $! is pdamp itself
  pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  announced=$(grep -c '^finished point' "$out.log1" || true)
  recorded=$(ls "$out/points" 2>/dev/null | grep -c '\.rec$' || true)
  run -o "$out" -v > "$out.log2" 2> "$out.err2"
  rerun=$(grep -c '^finished point' "$out.log2" || true)
  echo "kill after $delay s: $announced announced, $recorded recorded, $rerun computed again"
  # Nothing announced is lost.
  (( recorded >= announced )) || { echo "FAIL: $announced points announced but only $recorded recorded"; exit 1; }
  if [[ $mode == independent ]]; then
    # The rerun computes exactly the points without a record, and none that has one.
    (( rerun == total - recorded )) || { echo "FAIL: rerun computed $rerun points, expected $((total - recorded))"; exit 1; }
    for p in $(sed -n 's/^finished point \([0-9]*\) .*/\1/p' "$out.log1"); do
      if grep -q "^finished point $p " "$out.log2"; then echo "FAIL: point $p computed again"; exit 1; fi
    done
  fi
  if (( recorded > 0 )); then grep -q "resuming: $recorded of $total points" "$out.err2" \
    || { echo "FAIL: the rerun did not say it resumed $recorded points"; cat "$out.err2"; exit 1; }; fi
  same_tables "$work/reference" "$out"
  [[ ! -e $out/running.json ]] || { echo "FAIL: running marker left after a finished run"; exit 1; }
done

# A rerun of the finished folder computes nothing and writes the same tables.
run -o "$work/reference" -v > "$work/again.log" 2> "$work/again.err"
(( $(grep -c '^finished point' "$work/again.log" || true) == 0 )) || { echo "FAIL: a finished study ran again"; exit 1; }
echo "PASS"
