#!/usr/bin/env python3
"""Writes the 200 x 60 x 3 mm steel plate of examples/quickstart.toml as Nastran decks, in mm-t-s
as a pre-processor would: the same 20 x 6 mesh as pdamp's built-in plate (node (i, j) is
GRID j * 21 + i + 1 at (10 i, 10 j, 0) mm), E = 210000 MPa, nu = 0.3, rho = 7.85e-9 t/mm^3,
the edge x = 0 clamped by SPC1 set 1 (selected by the case control).
  plate_200x60x3_quads.bdf  120 CQUAD4
  plate_200x60x3_tria.bdf   240 CTRIA3, each quad split along its diagonal G1-G3
  plate_200x60x3_quads_40x12.bdf  the same plate on a 40 x 12 mesh (480 CQUAD4, 5 mm), for the
                            comparison of ten modes with CalculiX
Run from this folder: python3 write_plate_bdf.py"""

NX, NY, DX, DY = 20, 6, 10.0, 10.0


def field(v):
    """An 8-column field; reals in Nastran's short form (7.85e-9 -> 7.85-9)."""
    s = str(v) if isinstance(v, int) else ("%.6g" % v if v != int(v) else "%d." % int(v))
    if "e" in s:
        mantissa, exponent = s.split("e")
        s = mantissa + ("" if "." in mantissa else ".") + ("%+d" % int(exponent))
    assert len(s) <= 8, s
    return s.ljust(8)


def card(name, *values):
    fields = [name.ljust(8)] + [field(v) if v is not None else " " * 8 for v in values]
    lines, row = [], fields[:9]
    lines.append("".join(row).rstrip())
    rest = fields[9:]
    while rest:
        lines.append(("+" + " " * 7 + "".join(rest[:8])).rstrip())
        rest = rest[8:]
    return "\n".join(lines) + "\n"


def node(i, j):
    return j * (NX + 1) + i + 1


def deck(triangles):
    kind = "CTRIA3 (each quad split along G1-G3)" if triangles else "CQUAD4"
    out = ["$ 200 x 60 x 3 mm steel plate, %d x %d %s, clamped at x = 0. Units: mm, t, s, N, MPa.\n" % (NX, NY, kind),
           "$ Written by tests/data/write_plate_bdf.py.\n",
           "SOL 103\nCEND\nTITLE = PLATE 200X60X3\nSPC = 1\nMETHOD = 10\nDISPLACEMENT = ALL\nBEGIN BULK\n",
           card("EIGRL", 10, None, None, 10),
           "$ material and property\n",
           card("MAT1", 1, 210000.0, None, 0.3, 7.85e-9),
           card("PSHELL", 1, 1, 3.0, 1, None, 1),
           "$ nodes\n"]
    for j in range(NY + 1):
        for i in range(NX + 1):
            out.append(card("GRID", node(i, j), None, i * DX, j * DY, 0.0))
    out.append("$ elements\n")
    eid = 1
    for j in range(NY):
        for i in range(NX):
            g = [node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)]
            if triangles:
                out.append(card("CTRIA3", eid, 1, g[0], g[1], g[2]))
                out.append(card("CTRIA3", eid + 1, 1, g[0], g[2], g[3]))
                eid += 2
            else:
                out.append(card("CQUAD4", eid, 1, *g))
                eid += 1
    out.append("$ clamped edge x = 0\n")
    out.append(card("SPC1", 1, 123456, *[node(0, j) for j in range(NY + 1)]))
    out.append("ENDDATA\n")
    return "".join(out)


if __name__ == "__main__":
    for name, tri in (("plate_200x60x3_quads.bdf", False), ("plate_200x60x3_tria.bdf", True)):
        with open(name, "w") as f:
            f.write(deck(tri))
    NX, NY, DX, DY = 40, 12, 5.0, 5.0
    with open("plate_200x60x3_quads_40x12.bdf", "w") as f:
        f.write(deck(False))
