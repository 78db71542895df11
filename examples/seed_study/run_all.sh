#!/usr/bin/env bash
# The seed study: three runs of examples/seed_study.toml, then the figures and the claims table.
#   examples/seed_study/run_all.sh [OUTPUT_FOLDER] [--set key=value ...]
# OUTPUT_FOLDER defaults to results/seed_study; the --set settings go to every run (the smoke
# test shortens the sweep so). PDAMP names the program (default: pdamp on the PATH, else the
# release build next to this checkout). A rerun resumes what a stopped run finished.
#   validation/  0.4 N, 50 % fill, with and without particles
#   fill/        1.6 N, fill ratios 0, 30, 50, 70 and 90 %
#   density/     1.6 N, 50 % fill, ball densities 400 to 18 000 kg/m^3
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
pdamp=${PDAMP:-}
if [[ -z $pdamp ]]; then
  if command -v pdamp >/dev/null; then pdamp=pdamp; else pdamp=$root/build/release/pdamp; fi
fi
out=results/seed_study
if [[ $# -gt 0 && $1 != --* ]]; then out=$1; shift; fi
case_file=$here/../seed_study.toml
quiet=${SEED_STUDY_QUIET:+--quiet}
start=$(date +%s)
run() {
  local name=$1; shift
  echo "== $name"
  "$pdamp" run "$case_file" --output "$out/$name" --no-plot $quiet "$@"
}
run validation --set excitation.amplitude=0.4 --set 'study.fill_ratio=[0.0,0.5]' "$@"
run fill "$@"
run density --set 'study.fill_ratio=[0.5]' --set 'study.density=[400.0,2500.0,7800.0,11300.0,18000.0]' "$@"
echo "== runs finished in $(( $(date +%s) - start )) s"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  /usr/bin/python3 "$here/plot_seed_study.py" "$out"
else
  echo "run_all.sh: /usr/bin/python3 has no matplotlib: no figures (the tables are in $out/)" >&2
  /usr/bin/python3 "$here/plot_seed_study.py" "$out" --no-figures
fi
