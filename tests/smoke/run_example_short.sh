#!/usr/bin/env bash
# Runs an example shortened. Header lines of the example say how:
#   "# smoke: --set key=value ..."   overrides that shorten the run
#   "# smoke-command: modes"         the sub-command to run (default: run)
# Where /usr/bin/python3 has matplotlib, the plots are checked too (each PNG with its SVG).
# Usage: run_example_short.sh PDAMP EXAMPLE.toml OUTPUT_FOLDER
set -euo pipefail
pdamp=$1; example=$2; out=$3
mapfile -t sets < <(sed -n 's/^# smoke: *//p' "$example" | tr ' ' '\n' | grep -v '^$' || true)
command=$(sed -n 's/^# smoke-command: *//p' "$example" | head -1)
command=${command:-run}
rm -rf "$out"
if [[ $command == run ]]; then
  "$pdamp" check "$example" "${sets[@]}" >/dev/null
  "$pdamp" run "$example" --output "$out" --quiet "${sets[@]}"
  expected=(resolved.toml manifest.json summary.json)
else
  "$pdamp" "$command" "$example" --output "$out"
  expected=(modes.csv)
fi
for f in "${expected[@]}"; do
  [[ -s "$out/$f" ]] || { echo "missing $out/$f"; exit 1; }
done
# Where the plots could be drawn: at least one, each as PNG and as SVG that parses as XML.
if [[ $command == run ]] && /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  /usr/bin/python3 - "$out" <<'PY'
import glob, os, sys
import xml.etree.ElementTree as ET
out = sys.argv[1]
pngs = sorted(glob.glob(os.path.join(out, "*.png")))
if not pngs:
    sys.exit(f"no plot in {out}")
for png in pngs:
    svg = png[:-4] + ".svg"
    if not os.path.isfile(svg):
        sys.exit(f"{png} has no SVG")
    ET.parse(svg)
PY
fi
ls "$out"
