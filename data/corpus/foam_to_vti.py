#!/usr/bin/python3
"""Converts volume fraction fields of an OpenFOAM case on one uniform hex block into a
vamir fraction file.

    foam_to_vti.py CASE TIME NX NY NZ LX LY LZ OUT.vti MATERIAL=FIELD [MATERIAL=FIELD ...]

FIELD is a volScalarField of TIME written in ASCII (e.g. alpha.water), or 1-FIELD for the
complement (the second phase of a two-phase run). The cell centres (CASE/0/C, written by
`postProcess -func writeCellCentres -time 0`) are checked to form the lattice
i + NX*(j + NY*k) of the block (0,0,0)-(LX,LY,LZ) (metres, after blockMesh's scale); NZ = 1 is a 2D run (one cell thick) and gives a
file with one point along z. The values are copied as the solver wrote them.
"""

import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vti_io import write_vti  # noqa: E402


def internal_field(path, ncells, components=1):
    """The internalField of an ASCII OpenFOAM field file, as float64 (ncells, components)."""
    with open(path) as f:
        text = f.read()
    start = text.index("internalField")
    head = text[start:start + 200]
    m = re.match(r"internalField\s+uniform\s+([^;]+);", head)
    if m:
        value = np.array(m.group(1).strip("() ").split(), dtype=np.float64)
        return np.tile(value, (ncells, 1))
    m = re.match(r"internalField\s+nonuniform\s+List<\w+>\s+(\d+)\s*\(", head)
    if not m:
        raise ValueError(f"{path}: cannot parse internalField (is the format ascii?)")
    n = int(m.group(1))
    if n != ncells:
        raise ValueError(f"{path}: {n} cells, expected {ncells}")
    body_start = start + m.end()
    body_end = text.index("\n)", body_start)
    body = text[body_start:body_end].replace("(", " ").replace(")", " ")
    values = np.array(body.split(), dtype=np.float64)
    if values.size != n * components:
        raise ValueError(f"{path}: {values.size} numbers, expected {n * components}")
    return values.reshape(n, components)


def main(argv):
    if len(argv) < 11:
        sys.exit(__doc__)
    case, time = argv[1], argv[2]
    nx, ny, nz = (int(v) for v in argv[3:6])
    lx, ly, lz = (float(v) for v in argv[6:9])
    out = argv[9]
    pairs = [a.split("=", 1) for a in argv[10:]]
    ncells = nx * ny * nz

    centres = internal_field(os.path.join(case, "0", "C"), ncells, 3)
    c = centres.reshape(nz, ny, nx, 3)
    hx, hy, hz = lx / nx, ly / ny, lz / nz
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    # the centres are written with the case's writePrecision (6 digits): compare loosely
    err = max(np.abs(c[..., 0] - (i + 0.5) * hx).max(),
              np.abs(c[..., 1] - (j + 0.5) * hy).max(),
              np.abs(c[..., 2] - (k + 0.5) * hz).max())
    if err > 1e-2 * min(hx, hy, hz):
        sys.exit(f"{case}: the cell centres are not the lattice i + nx*(j + ny*k) "
                 f"(deviation {err:g})")
    origin = (0.0, 0.0, 0.0)
    spacing = (hx, hy, hz if nz > 1 else 1.0)

    fractions = []
    for material, field in pairs:
        complement = field.startswith("1-")
        name = field[2:] if complement else field
        values = internal_field(os.path.join(case, time, name), ncells)[:, 0]
        if complement:
            values = 1.0 - values
        fractions.append((material, values.reshape(nz, ny, nx)))
    write_vti(out, fractions, spacing, origin)
    print(f"  wrote {out}: {nx} x {ny} x {nz} cells, spacing {spacing[0]:.6g}, "
          f"materials {', '.join(m for m, _ in pairs)}")


if __name__ == "__main__":
    main(sys.argv)
