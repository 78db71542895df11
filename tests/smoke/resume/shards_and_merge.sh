#!/usr/bin/env bash
# `pdamp run --shard i/3` for i = 1..3 (each into its own folder, and all three into one shared
# folder), then `pdamp merge`, gives the tables of one uninterrupted run byte for byte; a merge
# with a shard missing refuses and says what is missing.
# Usage: shards_and_merge.sh PDAMP WORK_FOLDER
set -euo pipefail
pdamp=$1; work=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
rm -rf "$work"; mkdir -p "$work"
run() { "$pdamp" run "$here/sdof_study.toml" --no-plot -q -j 2 "$@"; }

run -o "$work/reference"
total=$(ls "$work/reference/points" | wc -l)
sum=0
for i in 1 2 3; do
  run -o "$work/shard_$i" --shard "$i/3"
  [[ ! -e $work/shard_$i/frf.csv ]] || { echo "FAIL: a shard wrote the tables"; exit 1; }
  n=$(ls "$work/shard_$i/points" | wc -l); sum=$((sum + n))
  echo "shard $i/3: $n points"
  run -o "$work/shared" --shard "$i/3"
done
(( sum == total )) || { echo "FAIL: the shards ran $sum points, the study has $total"; exit 1; }

if "$pdamp" merge "$work/shard_1" "$work/shard_3" -o "$work/partial" -q --no-plot 2> "$work/partial.err"; then
  echo "FAIL: a merge with a shard missing succeeded"; exit 1
fi
grep -q "points are missing" "$work/partial.err" || { echo "FAIL: unclear message:"; cat "$work/partial.err"; exit 1; }
(( $(wc -l < "$work/partial.err") == 1 )) || { echo "FAIL: more than one error line"; cat "$work/partial.err"; exit 1; }

"$pdamp" merge "$work/shard_1" "$work/shard_2" "$work/shard_3" -o "$work/merged" -q --no-plot
same_tables "$work/reference" "$work/merged"
"$pdamp" merge "$work/shared" -q --no-plot
same_tables "$work/reference" "$work/shared"
# The merged folder is a complete result folder: a rerun into it computes nothing.
run -o "$work/merged" -v > "$work/again.log"
(( $(grep -c '^finished point' "$work/again.log" || true) == 0 )) || { echo "FAIL: merged folder ran again"; exit 1; }
echo "PASS"
