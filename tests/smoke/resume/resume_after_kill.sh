#!/usr/bin/env bash
# A study killed with SIGKILL at random moments, then rerun into the same folder, writes tables
# byte-identical to an uninterrupted run's; the rerun takes every point the killed run had
# announced as finished (they are in the journal before the line is printed) and computes only
# the others: at most the points that were in progress, and those not yet started.
# With checkpoints every N cycles (CHECKPOINT_CYCLES > 0): the killed run's checkpoints of each
# point come every N cycles without a gap, a point in progress continues from its newest one (the
# rerun says so: it repeats less than N cycles of it), a point with a checkpoint always continues,
# and no finished point is computed again (continuation sweeps included: a branch continues from
# the state its last finished frequency left). A damaged checkpoint is refused with one line.
# Usage: resume_after_kill.sh PDAMP WORK_FOLDER [SWEEP_MODE [KILLS [CHECKPOINT_CYCLES]]]
set -euo pipefail
pdamp=$1; work=$2; mode=${3:-independent}; every=${5:-0}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
rm -rf "$work"; mkdir -p "$work"
base=("$here/sdof_study.toml" --no-plot -j 2 --set "sweep.mode=\"$mode\"")
# Checkpoints by count only (none by time), or none at all; the reference takes none (writing
# them must not change a bit).
args=("${base[@]}" --set "run.checkpoint_cycles=$every" --set "run.checkpoint_minutes=0")
run() { "$pdamp" run "${args[@]}" "$@"; }

# check_checkpoints FOLDER: the checkpoint lines of the killed run (log1) against the rerun's
# resume lines (err2) and the points recorded before the rerun (FOLDER.before).
refused_once=0 continued=0
check_checkpoints() {
  local out=$1 p c last resumed
  # Every N cycles, no gap (cycle 0: a continuation point's start state).
  awk -v n="$every" '/^checkpoint of point/ { p = $4; c = $7
      if (c != 0 && c != last[p] + n) { print "FAIL: point " p " checkpoint at cycle " c " after " last[p]; bad = 1 }
      last[p] = c }
    END { exit bad }' "$out.log1"
  # A point with a checkpoint that had not finished continues from the newest one.
  for p in $(sed -n 's/^checkpoint of point \([0-9]*\) .*/\1/p' "$out.log1" | sort -u); do
    grep -qx "p$(printf %08d "$p").rec" "$out.before" && continue
    last=$(sed -n "s/^checkpoint of point $p at cycle \([0-9]*\)$/\1/p" "$out.log1" | tail -1)
    # A start state (cycle 0) is written just before the previous point's record: killed between
    # the two, the branch continues at the previous point, and this state waits for its turn.
    if (( last == 0 )) && ! grep -qx "p$(printf %08d $((p - 1))).rec" "$out.before"; then continue; fi
    resumed=$(sed -n "s/^pdamp: point $p (.*) continues from its checkpoint at cycle \([0-9]*\) .*/\1/p" "$out.err2")
    [[ -n $resumed ]] || { echo "FAIL: point $p had a checkpoint (cycle $last) but started again"; cat "$out.err2"; exit 1; }
    # The newest: the last one announced, or the next one if the kill fell between its write and its line.
    (( resumed == last || resumed == last + every )) \
      || { echo "FAIL: point $p continued from cycle $resumed, its newest checkpoint was at $last"; exit 1; }
    echo "  point $p continued from cycle $resumed (checkpoints every $every cycles)"
    continued=$((continued + 1))
  done
  # No finished point computed again.
  for p in $(sed -n 's/^finished point \([0-9]*\) .*/\1/p' "$out.log2"); do
    if grep -qx "p$(printf %08d "$p").rec" "$out.before"; then echo "FAIL: finished point $p computed again"; exit 1; fi
  done
}

# refuse_damaged FOLDER: a copy of the killed folder with its checkpoints cut short is refused
# with one line naming the file; nothing is computed.
refuse_damaged() {
  local copy=$1.damaged f
  rm -rf "$copy"; cp -r "$1" "$copy"
  for f in "$copy"/points/*.ckpt.*; do head -c 100 "$f" > "$f.cut"; mv "$f.cut" "$f"; done
  # The file named is the first of a point not finished: a finished point's checkpoint left by a
  # kill between its record and the removal of its checkpoint is removed, not read.
  local g; f=
  for g in $(ls "$copy"/points/*.ckpt.*); do [[ -e ${g%.ckpt.*}.rec ]] || { f=$g; break; }; done
  [[ -n $f ]] || return 0  # only finished points' leftovers: nothing to refuse (tried after the next kill)
  bash "$here/../expect_error.sh" "$(basename "$f"): damaged checkpoint: truncated.*--fresh" \
    "$pdamp" run "${args[@]}" -o "$copy" -q
  refused_once=1
}

start=$(date +%s.%N)
"$pdamp" run "${base[@]}" --set "run.checkpoint_cycles=0" --set "run.checkpoint_minutes=0" -o "$work/reference" -q
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
total=$(ls "$work/reference/points" | wc -l)
echo "uninterrupted: $total points in $wall s"

for seed in $(seq 11 $((10 + ${4:-4}))); do
  out=$work/killed_$seed
  # The moment of the kill: a fraction in [0.05, 0.85) of the uninterrupted run's time, from the seed.
  delay=$(awk -v s="$seed" -v w="$wall" 'BEGIN { srand(s); printf "%.3f", w * (0.05 + 0.8 * rand()) }')
  "$pdamp" run "${args[@]}" -o "$out" -v > "$out.log1" 2> "$out.err1" &  # $! is pdamp itself
  pid=$!
  if (( every > 0 )); then
    # With checkpoints: a random moment after the first one (else the kill may fall into the fill
    # of a case, when no point is in progress), a fraction in [0, 0.4) of the run's time.
    for _ in $(seq 400); do grep -q '^checkpoint of point' "$out.log1" 2>/dev/null && break; sleep 0.05; done
    delay=$(awk -v s="$seed" -v w="$wall" 'BEGIN { srand(s); printf "%.3f", w * 0.4 * rand() }')
  fi
  sleep "$delay"
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  announced=$(grep -c '^finished point' "$out.log1" || true)
  recorded=$(ls "$out/points" 2>/dev/null | grep -c '\.rec$' || true)
  ls "$out/points" 2>/dev/null > "$out.before" || true
  if (( every > 0 && refused_once == 0 )) && ls "$out"/points/*.ckpt.* > /dev/null 2>&1; then refuse_damaged "$out"; fi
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
  (( every == 0 )) || check_checkpoints "$out"
  if ls "$out"/points/*.ckpt.* > /dev/null 2>&1; then echo "FAIL: checkpoints left after a finished run"; exit 1; fi
  same_tables "$work/reference" "$out"
  [[ ! -e $out/running.json ]] || { echo "FAIL: running marker left after a finished run"; exit 1; }
done

if (( every > 0 )); then
  (( continued > 0 && refused_once == 1 )) \
    || { echo "FAIL: no kill left a checkpoint to continue from ($continued continued)"; exit 1; }
fi

# A rerun of the finished folder computes nothing and writes the same tables (the checkpoint
# intervals, which differ from the reference's, are not part of the case's identity).
run -o "$work/reference" -v > "$work/again.log" 2> "$work/again.err"
(( $(grep -c '^finished point' "$work/again.log" || true) == 0 )) || { echo "FAIL: a finished study ran again"; exit 1; }
echo "PASS"
