"""Reconstruct a generated case and plot the metric's per-cell error in one slice.

    PYTHONPATH=build/python python3 examples/python/reconstruct_and_plot.py [CASE] [RES]

Writes CASE.vtp (the mesh, as `vamir reconstruct` writes it) and, when matplotlib is
installed, CASE_error.png (the per-cell error max_i |reconstructed - given fraction| of the
middle z slice, log scale); otherwise prints the slice's largest errors.
"""
import sys

import numpy as np

import vamir

case = sys.argv[1] if len(sys.argv) > 1 else "spheres"
res = int(sys.argv[2]) if len(sys.argv) > 2 else 32

problem = vamir.generate(case, res=res)
mesh = vamir.reconstruct(problem, progress=lambda sweep, e: print(f"\rsweep {sweep}: E ~ {e:.2e}",
                                                                   end="", file=sys.stderr))
print(file=sys.stderr)
mesh.write(f"{case}.vtp")
s = vamir.score(problem, mesh, per_cell=True)
print(f"{case} {res}: E = {100 * s['e_mixed']:.4f} % over {s['mixed_cells']} mixed cells, "
      f"max {100 * s['e_max']:.4f} %, {s['faces']} faces, open edges {s['open_edges']}")

error = s["cell_error"]
plane = error[error.shape[0] // 2] if problem.dimension == 3 else error
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm
except ImportError:
    worst = np.argsort(plane, axis=None)[::-1][:5]
    for j, i in zip(*np.unravel_index(worst, plane.shape)):
        print(f"  cell (i={i}, j={j}): error {100 * plane[j, i]:.4f} %")
else:
    x, y = problem.nodes[0], problem.nodes[1]
    # Cells whose error is round-off (pure cells away from the interface, at 1e-16) are left
    # blank: clamped to the bottom of a log scale they would paint most of the slice its colour.
    round_off = 1e-12
    shown = np.ma.masked_less(plane, round_off)
    plt.pcolormesh(x, y, shown, norm=LogNorm(vmin=round_off), cmap="magma")
    plt.colorbar(label="max |reconstructed - given fraction| (blank: below 1e-12)")
    plt.gca().set_aspect("equal")
    plt.title(f"{case} {res}: per-cell error, middle slice (E = {100 * s['e_mixed']:.3g} %)")
    plt.savefig(f"{case}_error.png", dpi=120)
    print(f"wrote {case}.vtp and {case}_error.png")
