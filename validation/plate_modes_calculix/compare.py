#!/usr/bin/env python3
"""Modal analysis of the cantilever plate of examples/plate_modes.toml: pdamp against CalculiX.

Reads the plate (size, material, mesh, number of modes) from the pdamp case file and, for each
mesh level (the case's mesh and meshes refined 2 and 4 times in each direction), runs
`pdamp modes` and CalculiX with S4 elements on the same mesh; CalculiX S8R runs once, on the
second level. Modes are matched by order; the mode family (bending / torsion / in-plane /
chordwise bending) is read from pdamp's modes.csv and determined independently from CalculiX's
nodal displacements, and the two must agree. Prints the table and writes it as CSV.

Exit status: 0 when, on every level, the first --check modes of pdamp and CalculiX S4 differ by
at most --tolerance percent and the families agree; 1 when not; 2 on a failed run; 77 when
`ccx` is not installed (ctest reports the test as skipped).

Python 3.11 standard library only (tomllib).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

SKIP = 77
HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent


# ---------------------------------------------------------------------------------------------
# The plate, as pdamp reads it
# ---------------------------------------------------------------------------------------------

def read_plate(case: Path) -> dict:
    with case.open("rb") as f:
        doc = tomllib.load(f)
    s = doc["structure"]
    if s.get("kind") != "plate":
        raise SystemExit(f"{case}: structure.kind must be \"plate\"")
    p, m = s["plate"], s["material"]
    if p.get("clamped_edge", "x_min") != "x_min":
        raise SystemExit(f"{case}: this comparison clamps the edge x = 0 (clamped_edge = \"x_min\")")
    return {
        "L": float(p["length"]), "W": float(p["width"]), "h": float(p["thickness"]),
        "nx": int(p["elements_x"]), "ny": int(p["elements_y"]),
        "E": float(m["youngs_modulus"]), "nu": float(m["poisson_ratio"]), "rho": float(m["density"]),
        "modes": int(s.get("modes", {}).get("count", 12)),
    }


# ---------------------------------------------------------------------------------------------
# CalculiX
# ---------------------------------------------------------------------------------------------

def write_ccx_deck(path: Path, plate: dict, nx: int, ny: int, element: str, modes: int) -> None:
    """Flat plate in the x-y plane, x in [0, L], y in [0, W], clamped along x = 0.

    S4: 4-node quadrilaterals on an (nx + 1) x (ny + 1) grid. S8R: 8-node quadrilaterals, corner
    nodes on the even points and mid-side nodes on the odd points of a (2 nx + 1) x (2 ny + 1) grid
    (element centres left out). Node numbers are 1 + i + j (ni), i along x, j along y.
    """
    L, W = plate["L"], plate["W"]
    quadratic = element.startswith("S8")
    ni, nj = (2 * nx + 1, 2 * ny + 1) if quadratic else (nx + 1, ny + 1)
    step = 2 if quadratic else 1

    def nid(i: int, j: int) -> int:
        return 1 + i + j * ni

    def used(i: int, j: int) -> bool:
        return not (quadratic and i % 2 == 1 and j % 2 == 1)

    lines = ["** Cantilever plate for validation/plate_modes_calculix/compare.py",
             f"** {L} x {W} x {plate['h']} m, {nx} x {ny} {element}, clamped along x = 0",
             "*NODE, NSET=NALL"]
    for j in range(nj):
        for i in range(ni):
            if used(i, j):
                lines.append(f"{nid(i, j)}, {L * i / (ni - 1):.12g}, {W * j / (nj - 1):.12g}, 0")
    lines.append(f"*ELEMENT, TYPE={element}, ELSET=EALL")
    e = 1
    for ej in range(ny):
        for ei in range(nx):
            i, j = step * ei, step * ej
            corners = [nid(i, j), nid(i + step, j), nid(i + step, j + step), nid(i, j + step)]
            if quadratic:
                mids = [nid(i + 1, j), nid(i + 2, j + 1), nid(i + 1, j + 2), nid(i, j + 1)]
                corners += mids
            lines.append(f"{e}, " + ", ".join(map(str, corners)))
            e += 1
    lines.append("*NSET, NSET=CLAMPED")
    lines += [f"{nid(0, j)}," for j in range(nj) if used(0, j)]
    lines += [
        "*BOUNDARY", "CLAMPED, 1, 6",
        "*MATERIAL, NAME=STEEL",
        "*ELASTIC", f"{plate['E']:.12g}, {plate['nu']:.12g}",
        "*DENSITY", f"{plate['rho']:.12g}",
        "*SHELL SECTION, ELSET=EALL, MATERIAL=STEEL", f"{plate['h']:.12g}",
        "*STEP",
        "*FREQUENCY", f"{modes}",
        "*NODE PRINT, NSET=NALL", "U",
        "*END STEP",
    ]
    path.write_text("\n".join(lines) + "\n")


def node_coordinates(deck: Path) -> dict[int, tuple[float, float]]:
    coords, on = {}, False
    for line in deck.read_text().splitlines():
        if line.startswith("*"):
            on = line.upper().startswith("*NODE") and not line.upper().startswith("*NODE PRINT")
            continue
        if on and line.strip():
            f = line.split(",")
            coords[int(f[0])] = (float(f[1]), float(f[2]))
    return coords


def parse_ccx_dat(dat: Path) -> tuple[list[float], dict[int, dict[int, tuple[float, float, float]]]]:
    """Frequencies [Hz] from the EIGENVALUE OUTPUT table and the nodal displacements per mode.

    CalculiX 2.20 .dat: after the line "E I G E N V A L U E   O U T P U T" and three heading lines,
    one row per mode: mode number, eigenvalue (rad/time)^2, sqrt of it (rad/time), frequency
    (cycles/time), imaginary part. The *NODE PRINT blocks follow, each headed by
    "E I G E N V A L U E    N U M B E R     k" and "displacements (vx,vy,vz) for set ...".
    """
    text = dat.read_text().splitlines()
    freqs: list[float] = []
    shapes: dict[int, dict[int, tuple[float, float, float]]] = {}
    mode = 1
    i = 0
    while i < len(text):
        line = text[i]
        if "E I G E N V A L U E   O U T P U T" in line:
            i += 1
            while i < len(text) and not re.match(r"^\s*\d+\s+[-+0-9.E]+\s", text[i]):
                i += 1
            while i < len(text) and re.match(r"^\s*\d+\s+[-+0-9.E]+\s", text[i]):
                f = text[i].split()
                freqs.append(float(f[3]))
                i += 1
            continue
        m = re.search(r"E I G E N V A L U E\s+N U M B E R\s+(\d+)", line)
        if m:
            mode = int(m.group(1))
        if line.strip().startswith("displacements"):
            block = shapes.setdefault(mode, {})
            i += 1
            while i < len(text) and not text[i].strip():
                i += 1
            while i < len(text) and re.match(r"^\s*\d+\s+[-+0-9.E]+\s+[-+0-9.E]+\s+[-+0-9.E]+\s*$", text[i]):
                f = text[i].split()
                block[int(f[0])] = (float(f[1]), float(f[2]), float(f[3]))
                i += 1
            continue
        i += 1
    return freqs, shapes


def classify(u: dict[int, tuple[float, float, float]], coords: dict[int, tuple[float, float]],
             W: float) -> str:
    """Family of a plate mode from its nodal translations, as pdamp's fem/classify.cpp names them:
    in-plane (more in-plane than transverse motion), torsion (transverse motion antisymmetric about
    the centre line y = W/2), chordwise bending (symmetric, most of the deflection varies across
    the width), bending (symmetric, beam-like)."""
    key = {(round(x * 1e7), round(y * 1e7)): n for n, (x, y) in coords.items()}
    tn = sum(w * w for _, _, w in u.values())
    ip = sum(a * a + b * b for a, b, _ in u.values())
    if ip > tn:
        return "in-plane"
    sym = 0.0
    for n, (x, y) in coords.items():
        mirror = key.get((round(x * 1e7), round((W - y) * 1e7)))
        if n in u and mirror in u:
            sym += u[n][2] * u[mirror][2]
    if sym < 0:
        return "torsion"
    stations: dict[int, list[float]] = {}
    for n, (x, _) in coords.items():
        if n in u:
            stations.setdefault(round(x * 1e7), []).append(u[n][2])
    mean = dev = 0.0
    for ws in stations.values():
        wbar = sum(ws) / len(ws)
        mean += len(ws) * wbar * wbar
        dev += sum((w - wbar) ** 2 for w in ws)
    return "chordwise bending" if dev > mean else "bending"


def number_families(families: list[str]) -> list[str]:
    count: dict[str, int] = {}
    out = []
    for f in families:
        count[f] = count.get(f, 0) + 1
        out.append(f"{f} {count[f]}")
    return out


def run_ccx(ccx: str, work: Path, name: str, plate: dict, nx: int, ny: int, element: str) -> tuple[list[float], list[str]]:
    deck = work / f"{name}.inp"
    write_ccx_deck(deck, plate, nx, ny, element, plate["modes"])
    env = dict(os.environ, OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
    with (work / f"{name}.log").open("w") as log:
        r = subprocess.run([ccx, "-i", name], cwd=work, stdout=log, stderr=subprocess.STDOUT, env=env)
    dat = work / f"{name}.dat"
    if r.returncode != 0 or not dat.exists():
        print(f"ccx failed on {deck} (exit {r.returncode}); see {work / (name + '.log')}", file=sys.stderr)
        raise SystemExit(2)
    freqs, shapes = parse_ccx_dat(dat)
    if len(freqs) < plate["modes"]:
        print(f"{dat}: {len(freqs)} eigenvalues, expected {plate['modes']}", file=sys.stderr)
        raise SystemExit(2)
    coords = node_coordinates(deck)
    families = [classify(shapes.get(k + 1, {}), coords, plate["W"]) for k in range(len(freqs))]
    return freqs, number_families(families)


# ---------------------------------------------------------------------------------------------
# pdamp
# ---------------------------------------------------------------------------------------------

def run_pdamp(pdamp: str, case: Path, work: Path, name: str, nx: int | None = None,
              ny: int | None = None) -> tuple[list[float], list[str]]:
    if nx is not None:
        text = case.read_text()
        text = re.sub(r"elements_x\s*=\s*\d+", f"elements_x = {nx}", text)
        text = re.sub(r"elements_y\s*=\s*\d+", f"elements_y = {ny}", text)
        case = work / f"{name}.toml"
        case.write_text(text)
    out = work / name
    with (work / f"{name}.log").open("w") as log:
        r = subprocess.run([pdamp, "modes", str(case), "-o", str(out)], stdout=log, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        print(f"pdamp modes failed on {case} (exit {r.returncode}); see {work / (name + '.log')}", file=sys.stderr)
        raise SystemExit(2)
    with (out / "modes.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    return [float(r["frequency_Hz"]) for r in rows], [r["class"] for r in rows]


def family(name: str) -> str:
    return name.rsplit(" ", 1)[0]


# ---------------------------------------------------------------------------------------------

def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pdamp", default=str(REPO / "build/release/pdamp"), help="pdamp executable")
    ap.add_argument("--ccx", default="ccx", help="CalculiX executable (default: ccx on PATH)")
    ap.add_argument("--case", default=str(REPO / "examples/plate_modes.toml"), type=Path)
    ap.add_argument("--work", default=str(Path.cwd() / "plate_modes_calculix"), type=Path,
                    help="folder for decks, logs and results")
    ap.add_argument("--csv", type=Path, help="table as CSV (default: WORK/comparison.csv)")
    ap.add_argument("--tolerance", type=float, default=1.0,
                    help="allowed |pdamp - CalculiX S4| / CalculiX S4 on each mesh, percent (default 1)")
    ap.add_argument("--check", type=int, default=6, help="number of leading modes checked (default 6)")
    ap.add_argument("--refine", default="1,2,4",
                    help="mesh levels, multiples of the case's elements_x and elements_y (default 1,2,4)")
    args = ap.parse_args()

    ccx = shutil.which(args.ccx)
    if ccx is None:
        print(f"SKIP: CalculiX ({args.ccx}) is not installed (Debian: apt-get install calculix-ccx)")
        return SKIP
    if not Path(args.pdamp).is_file():
        print(f"{args.pdamp}: no pdamp executable (build the pdamp_cli target)", file=sys.stderr)
        return 2
    case = args.case.resolve()
    plate = read_plate(case)
    work = args.work.resolve()
    work.mkdir(parents=True, exist_ok=True)
    nx, ny, n = plate["nx"], plate["ny"], plate["modes"]
    levels = [int(r) for r in args.refine.split(",")]
    if levels[0] != 1:
        levels.insert(0, 1)

    # Each mesh level r: pdamp and CalculiX S4 on (r nx) x (r ny); S8R once, on the second level.
    runs = []
    for r in levels:
        tag = f"{r * nx}x{r * ny}"
        if r == 1:
            pf, pc = run_pdamp(args.pdamp, case, work, "pdamp")
        else:
            pf, pc = run_pdamp(args.pdamp, case, work, f"pdamp_{tag}", r * nx, r * ny)
        cf, cc = run_ccx(ccx, work, f"ccx_s4_{tag}", plate, r * nx, r * ny, "S4")
        runs.append({"tag": tag, "pdamp": pf, "pdamp_class": pc, "ccx": cf, "ccx_class": cc})
    r8 = levels[1] if len(levels) > 1 else 1
    s8_tag = f"{r8 * nx}x{r8 * ny}"
    s8, _ = run_ccx(ccx, work, f"ccx_s8r_{s8_tag}", plate, r8 * nx, r8 * ny, "S8R")

    def pct(a: float, b: float) -> float:
        return 100.0 * (a - b) / b

    count = min([n, len(s8)] + [min(len(x["pdamp"]), len(x["ccx"])) for x in runs])
    print(f"Cantilever plate {plate['L'] * 1e3:g} x {plate['W'] * 1e3:g} x {plate['h'] * 1e3:g} mm, "
          f"E = {plate['E']:g}, nu = {plate['nu']:g}, rho = {plate['rho']:g}; clamped along x = 0")
    print(f"pdamp MITC4 vs CalculiX {ccx} (S4 = C3D8I, S8R = C3D20R after expansion); "
          "frequencies in Hz, diff = (pdamp - CalculiX S4)/CalculiX S4 in %")
    head1 = f"{'mode':>4}  {'class (pdamp)':<20}"
    head2 = f"{'':>4}  {'':<20}"
    for x in runs:
        head1 += f" {'pdamp':>9} {'ccx S4':>9} {'diff':>7} "
        head2 += f" {x['tag']:>9} {x['tag']:>9} {'%':>7} "
    head1 += f" {'ccx S8R':>9}"
    head2 += f" {s8_tag:>9}"
    print(head1)
    print(head2)
    header = ["mode", "class_pdamp", "class_ccx_s4"]
    for x in runs:
        header += [f"pdamp_{x['tag']}_hz", f"ccx_s4_{x['tag']}_hz", f"diff_{x['tag']}_pct"]
    header += [f"ccx_s8r_{s8_tag}_hz"]
    rows, failed = [], []
    for k in range(count):
        base = runs[0]
        line = f"{k + 1:>4}  {base['pdamp_class'][k]:<20}"
        row = [k + 1, base["pdamp_class"][k], base["ccx_class"][k]]
        for x in runs:
            d = pct(x["pdamp"][k], x["ccx"][k])
            line += f" {x['pdamp'][k]:>9.2f} {x['ccx'][k]:>9.2f} {d:>+7.3f} "
            row += [f"{x['pdamp'][k]:.6f}", f"{x['ccx'][k]:.6f}", f"{d:.4f}"]
            if k < args.check:
                if abs(d) > args.tolerance:
                    failed.append(f"mode {k + 1} ({base['pdamp_class'][k]}), {x['tag']}: {d:+.3f} % "
                                  f"exceeds {args.tolerance:g} %")
                if family(x["pdamp_class"][k]) != family(x["ccx_class"][k]):
                    failed.append(f"mode {k + 1}, {x['tag']}: pdamp finds {x['pdamp_class'][k]}, "
                                  f"CalculiX {x['ccx_class'][k]}")
        line += f" {s8[k]:>9.2f}"
        row += [f"{s8[k]:.6f}"]
        mismatch = [x["tag"] for x in runs if family(x["pdamp_class"][k]) != family(x["ccx_class"][k])]
        if mismatch:
            line += f"   (CalculiX finds another mode family on {', '.join(mismatch)})"
        print(line)
        rows.append(row)

    out_csv = args.csv or work / "comparison.csv"
    with out_csv.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    print(f"wrote {out_csv}")
    if failed:
        print("FAIL: " + "; ".join(failed))
        return 1
    worst = max(abs(pct(x["pdamp"][k], x["ccx"][k])) for x in runs for k in range(min(args.check, count)))
    print(f"PASS: modes 1-{args.check} agree within {worst:.3f} % on every mesh (tolerance {args.tolerance:g} %), "
          "same mode families")
    return 0


if __name__ == "__main__":
    sys.exit(main())
