#!/usr/bin/env bash
# The plots of a small study: a seed ensemble (study.seed) of four cases on the SDOF of the
# resume tests (two counts x two diameters, two seeds, six frequencies; about 10 s). Every plot
# is written as PNG and SVG; the SVG is well-formed XML with the axes each figure draws (two for
# an FRF family: amplitude and phase; three for the reductions; two for the energy split), a
# curve per case with the linear baseline, and text in readable units.
# Usage: plots.sh PDAMP WORK_FOLDER. Exit 77 (skipped) without /usr/bin/python3 and matplotlib.
set -euo pipefail
pdamp=$1; work=$2
here=$(cd "$(dirname "$0")" && pwd)
if ! /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  echo "SKIP: /usr/bin/python3 has no matplotlib (apt install python3-matplotlib)"; exit 77
fi
rm -rf "$work"; mkdir -p "$work"
"$pdamp" run "$here/resume/sdof_study.toml" --output "$work/out" --quiet --set run.seed=1 \
  --set 'study.seed=[3, 8]' --set 'study.diameter=[0.0018, 0.002]' --set 'study.count=[0, 40]'
/usr/bin/python3 - "$work/out" <<'PY'
import os, sys
import xml.etree.ElementTree as ET
out = sys.argv[1]
# figure -> number of axes
expected = {"frf_count_1": 2, "frf_count_2": 2, "frf_diameter_1": 2, "frf_diameter_2": 2,
            "reduction_count": 3, "reduction_diameter": 3, "energy_split": 2}
for name, axes in expected.items():
    for ext in ("png", "svg"):
        path = os.path.join(out, f"{name}.{ext}")
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            sys.exit(f"FAIL: {path} missing or empty")
    with open(os.path.join(out, name + ".png"), "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            sys.exit(f"FAIL: {name}.png is not a PNG")
    root = ET.parse(os.path.join(out, name + ".svg")).getroot()
    groups = [g.get("id", "") for g in root.iter("{http://www.w3.org/2000/svg}g")]
    n_axes = sum(1 for g in groups if g.startswith("axes_"))
    if n_axes != axes:
        sys.exit(f"FAIL: {name}.svg has {n_axes} axes, expected {axes}")
    text = " ".join("".join(t.itertext()) for t in root.iter("{http://www.w3.org/2000/svg}text"))
    if name.startswith("frf_"):
        # amplitude panel: the baseline and one curve per case (two per figure); phase: one per case
        lines = sum(1 for g in groups if g.startswith("line2d_"))
        if lines < 1 + 2 + 2:
            sys.exit(f"FAIL: {name}.svg draws {lines} lines, expected at least 5")
        for want in ("empty structure (linear)", "excitation 2 N", "not settled", "phase", "mean of 2 seeds"):
            if want not in text:
                sys.exit(f"FAIL: {name}.svg lacks the text '{want}'")
    if name == "frf_diameter_2" and not ("1.8 mm" in text and "2 mm" in text and "40 particles" in text):
        sys.exit(f"FAIL: {name}.svg: legend or title not in mm / particles: {text[:300]}")
    if name.startswith("reduction_") and "peak reduction [dB]" not in text:
        sys.exit(f"FAIL: {name}.svg has no peak reduction axis")
    if name == "energy_split" and not ("normal damping" in text and "% of input" in text):
        sys.exit(f"FAIL: energy_split.svg lacks the mechanisms or the share of the input")
print("plots:", ", ".join(sorted(expected)), "as PNG and SVG")
PY
