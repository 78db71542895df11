#!/usr/bin/env bash
# `mpirun -n 2` and `-n 3` (loopback, oversubscribed) give the tables of the serial run byte for
# byte, for independent points, and `-n 3` for a continuation sweep (a branch stays on one rank); an
# error on rank 0 ends the job with one line.
# Skipped (exit 77) where mpirun is absent.
# Usage: mpi_run.sh PDAMP WORK_FOLDER
set -euo pipefail
pdamp=$1; work=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
if ! command -v mpirun > /dev/null; then echo "SKIP: mpirun not found"; exit 77; fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work"; mkdir -p "$work"
for mode in independent up; do
  "$pdamp" run "$here/sdof_study.toml" --no-plot -q -j 2 --set "sweep.mode=\"$mode\"" -o "$work/serial_$mode"
  ranks=(2 3); [[ $mode == up ]] && ranks=(3)  # a continuation branch per rank: 3 branches on 2 workers
  for n in "${ranks[@]}"; do
    mpirun -n "$n" --oversubscribe --mca btl self,vader,tcp "$pdamp" run "$here/sdof_study.toml" --no-plot -q -j 1 \
      --set "sweep.mode=\"$mode\"" -o "$work/mpi${n}_$mode"
    grep -q "\"mpi_ranks\": $n" "$work/mpi${n}_$mode/manifest.json" || { echo "FAIL: not run on $n ranks"; exit 1; }
    same_tables "$work/serial_$mode" "$work/mpi${n}_$mode"
    echo "mpirun -n $n, $mode: identical to the serial run"
  done
done
# Rank 0 refusing the folder (another configuration's results) ends the whole job with its one
# error line, instead of leaving the workers waiting.
if timeout 120 mpirun -n 3 --oversubscribe --mca btl self,vader,tcp "$pdamp" run "$here/sdof_study.toml" --no-plot -q \
    -o "$work/serial_up" --set "sweep.max_cycles=12" 2> "$work/refused.err"; then
  echo "FAIL: an MPI run mixed two cases"; exit 1
fi
grep -q "holds another case.s results" "$work/refused.err" || { echo "FAIL:"; cat "$work/refused.err"; exit 1; }
(( $(grep -c 'pdamp: error' "$work/refused.err") == 1 )) || { echo "FAIL: not one error line"; cat "$work/refused.err"; exit 1; }
echo "PASS"
