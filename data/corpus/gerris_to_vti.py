#!/usr/bin/python3
"""Converts a Gerris `OutputSimulation { format = text }` file of a uniform (non-adaptive)
run into a vamir fraction file.

    gerris_to_vti.py IN.txt NX NY [NZ] X0 Y0 [Z0] H OUT.vti TRACER MATERIAL [COMPLEMENT]

IN.txt has one line per leaf cell: x y z and the variables (its header names them). The
cell centres must form the NX x NY (x NZ) lattice of spacing H whose lower corner is
(X0, Y0[, Z0]) in Gerris coordinates; the file's origin is put at 0. The TRACER column
becomes material MATERIAL, and 1 - TRACER material COMPLEMENT (if given), as written.
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vti_io import write_vti  # noqa: E402


def main(argv):
    args = argv[1:]
    if len(args) not in (9, 10, 12, 13):
        sys.exit(__doc__)
    three_d = len(args) >= 12
    path = args[0]
    if three_d:
        nx, ny, nz = (int(v) for v in args[1:4])
        corner = np.array([float(v) for v in args[4:7]])
        rest = args[7:]
    else:
        nx, ny, nz = int(args[1]), int(args[2]), 1
        corner = np.array([float(args[3]), float(args[4]), 0.0])
        rest = args[5:]
    h, out, tracer, material = float(rest[0]), rest[1], rest[2], rest[3]
    complement = rest[4] if len(rest) > 4 else None

    with open(path) as f:
        header = f.readline().split()
    columns = {}
    for token in header[1:]:
        if ":" in token:
            number, name = token.split(":", 1)
            columns[name] = int(number) - 1
    data = np.loadtxt(path, comments="#", dtype=np.float64, ndmin=2)
    if data.shape[0] != nx * ny * nz:
        sys.exit(f"{path}: {data.shape[0]} cells, expected {nx * ny * nz} "
                 "(adaptive refinement, or the wrong level?)")
    idx = []
    for axis in range(3 if three_d else 2):
        t = (data[:, axis] - corner[axis]) / h - 0.5
        r = np.rint(t)
        if np.abs(t - r).max() > 1e-2:
            sys.exit(f"{path}: the cell centres are not on the lattice of spacing {h:g}")
        idx.append(r.astype(np.int64))
    i, j = idx[0], idx[1]
    k = idx[2] if three_d else np.zeros_like(i)
    if (i.min() < 0 or i.max() >= nx or j.min() < 0 or j.max() >= ny
            or k.min() < 0 or k.max() >= nz):
        sys.exit(f"{path}: cells outside the {nx} x {ny} x {nz} lattice")
    flat = i + nx * (j + ny * k)
    if np.unique(flat).size != flat.size:
        sys.exit(f"{path}: a lattice cell appears twice")
    values = np.empty(nx * ny * nz)
    values[flat] = data[:, columns[tracer]]
    fractions = [(material, values.reshape(nz, ny, nx))]
    if complement:
        fractions.append((complement, (1.0 - values).reshape(nz, ny, nx)))
    write_vti(out, fractions, (h, h, h if three_d else 1.0))
    print(f"  wrote {out}: {nx} x {ny} x {nz} cells, spacing {h:g}, "
          f"materials {', '.join(m for m, _ in fractions)}")


if __name__ == "__main__":
    main(sys.argv)
