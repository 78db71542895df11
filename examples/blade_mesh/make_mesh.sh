#!/usr/bin/env bash
# Writes the blade's meshes from blade.geo (needs gmsh: scripts/install-deps.sh --peers):
#   blade.msh  Gmsh 4.1 ASCII, in mm (what blade_study.toml reads, units = "mm-t-s")
#   blade.bdf  the same nodes and quadrangles as Nastran bulk data in mm-t-s: gmsh's GRID and
#              CQUAD4 cards (property id = the Gmsh surface, 1 and 2), its CBAR cards of the root
#              curve replaced by an SPC1 clamp (set 1, all six components), and the properties gmsh
#              does not write: MAT1 (steel: E = 210000 MPa, nu = 0.3, rho = 7.85e-9 t/mm^3) and
#              PSHELL 1 and 2 (t = 3 mm).
set -euo pipefail
cd "$(dirname "$0")"
gmsh -2 blade.geo -format msh41 -o blade.msh > /dev/null
tmp=$(mktemp --suffix=.bdf)
trap 'rm -f "$tmp"' EXIT
gmsh -2 blade.geo -format bdf -o "$tmp" > /dev/null
python3 - "$tmp" blade.bdf <<'PY'
import sys
src, dst = sys.argv[1], sys.argv[2]
def card(*fields):
    return "".join(f"{str(f):<8}" for f in fields).rstrip()
grid, quads, root = [], [], []
for line in open(src):
    name = line[:8].strip()
    if name == "GRID":
        grid.append(line.rstrip())
    elif name == "CQUAD4":
        quads.append(line.rstrip())
    elif name == "CBAR":
        for f in (line[24:32], line[32:40]):
            if int(f) not in root:
                root.append(int(f))
out = ["$ Twisted, tapered cantilever blade of examples/blade_mesh (blade.geo), written by make_mesh.sh",
       "$ from gmsh's bulk data. Units: mm, t, s, N, MPa (units = \"mm-t-s\").",
       "$ SPC1 set 1 clamps the root (the node set spc1).",
       "BEGIN BULK",
       card("MAT1", 1, "210000.", "", "0.3", "7.85-9"),
       card("PSHELL", 1, 1, "3.", 1, "", 1),
       card("PSHELL", 2, 1, "3.", 1, "", 1)]
for i in range(0, len(root), 6):
    out.append(card("SPC1", 1, 123456, *root[i:i + 6]))
out += grid + quads + ["ENDDATA"]
open(dst, "w").write("\n".join(out) + "\n")
PY
echo "wrote blade.msh and blade.bdf"
