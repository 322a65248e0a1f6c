#!/usr/bin/python3
"""VTK's vtkYoungsMaterialInterface as the peer of vamir on the corpus of solver runs.

    tests/bench/vtk_youngs_bench.py VAMIR CORPUS_DIR [--out DIR] [--timeout S] [--picture PNG]
    tests/bench/vtk_youngs_bench.py VAMIR CORPUS_DIR --quick FILE.vti

For every CORPUS_DIR/*.vti (or the --quick file) it builds what the filter needs (vtk_youngs.py:
explicit quads / hexahedra, each material's fraction as vamir reads it and its Youngs normal),
runs the filter with the fraction range vtk_youngs.CUT_ALL, timing Update() (best of 3, wall
seconds; the numpy set-up of grid and normals timed on its own), and once with VTK's default
range, and scores each output with vamir's exact metric: each material's pieces written as one
closed, outward-oriented region file and read by `vamir score FILE --region MATERIAL=REGION`.
The same figures are also computed here from the pieces' own areas and tetrahedra (the "own"
figures of the JSON), and the two must agree. It times the filter's first Update() in a fresh
process too (--cold-update). It then times `vamir reconstruct FILE --strategy plic` and
`--strategy explicit --noise-floor 1e-3` (the strategy's seconds from the --report JSON, and
the wall time of the whole command) and prints a Markdown table. Each file's figures are kept
in DIR/<file>.json (a temporary folder without --out); a file whose JSON exists is not run
again. --picture draws VTK's pieces of the first 2D file.

--quick runs one file and checks, exiting 1 on a failure (77 when vtk is missing):
- the filter produced a piece of every material in every mixed cell of two materials;
- sign: in every cell the filter cut for material 0 (fraction in (1e-6, 1 - 1e-6), nonzero
  gradient), the piece's centroid lies from the cell's centre towards increasing fraction;
- volumes: each such piece holds the material's fraction to 1e-9 of the cell;
- vamir's metric on the region files equals the figures computed here (E, e_max to 1e-11 of
  a cell; the shoelace sums round to 2.3e-12 on the corpus), with 0 open edges;
- 2D: in every cell both cut for exactly two materials, VTK's interface segment is the one of
  vamir's PLIC (`vamir reconstruct --strategy plic`) to 1e-6 cells: the same normals, order and
  side;
- straight interfaces made here (x = 2.3 and x + y = 7.4 in 2D, z = 2.4 in 3D): the pieces cut
  the cells exactly there, to 1e-9.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    import vtk  # noqa: F401
except ImportError:
    print("SKIP: the vtk Python module (python3-vtk9) or numpy is not installed")
    sys.exit(77)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk_youngs as vy  # noqa: E402
import vtk_youngs_picture  # noqa: E402

REPEATS = 3
FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


def run_vtk(problem, fraction_range=vy.CUT_ALL, repeats=REPEATS):
    """The filter run `repeats` times: its output and the best wall time of Update()."""
    start = time.perf_counter()
    youngs = vy.youngs_filter(problem, fraction_range)
    setup = time.perf_counter() - start
    warnings = vy.Warnings(youngs)
    best = float("inf")
    for _ in range(repeats):
        youngs.Modified()
        start = time.perf_counter()
        youngs.Update()
        best = min(best, time.perf_counter() - start)
    return youngs.GetOutput(), {"setup": setup, "update": best, "repeats": repeats,
                                "range": list(fraction_range),
                                "warnings": warnings.count // repeats}


def cold_update(path, timeout):
    """The filter's first Update() in a fresh process (this script's --cold-update mode), wall
    seconds. In 3D it is about 100 times the best of 3 of run_file, which comes after measuring
    the default range's output (its pieces split into tetrahedra by vtkDataSetTriangleFilter);
    until then the filter spends its time in vtkOrderedTriangulator (perf: 96% of it in
    libvtkCommonDataModel), for a reason not found."""
    text = subprocess.run(["timeout", str(timeout), sys.executable, os.path.abspath(__file__),
                           "-", "-", "--cold-update", path], check=True, capture_output=True,
                          text=True).stdout
    return float(text.split()[-1])


def own_figures(problem, pieces):
    """E, e_max and the pieces counted here, against the fractions vamir scores against."""
    f = problem.repaired()
    volume = np.stack([p.volume for p in pieces]) / problem.cell_volume
    error = np.abs(volume - f).max(axis=0)
    mixed = (f > vy.MIXED).sum(axis=0) > 1
    present = f > vy.MIXED
    missing = present[:, mixed] & (np.stack([p.count for p in pieces])[:, mixed] == 0)
    return {"e_mixed": float(error[mixed].mean()), "e_max": float(error.max()),
            "mixed_cells": int(mixed.sum()), "pieces": int(sum(p.count.sum() for p in pieces)),
            "missing_pieces": int(missing.sum()),
            "missing_cells": int(missing.any(axis=0).sum())}


def vamir_score(vamir, path, problem, pieces, workdir, timeout):
    """`vamir score` of the pieces, one region file per material."""
    args = [vamir, "score", path, "--json"]
    for m, name in enumerate(problem.names):
        if pieces[m].count.sum() == 0:
            continue
        region = os.path.join(workdir, f"vtk-{name}.vtp")
        vy.write_region(pieces[m], problem.dim, region)
        args += ["--region", f"{name}={region}"]
    start = time.perf_counter()
    text = subprocess.run(["timeout", str(timeout)] + args, check=True, capture_output=True,
                          text=True).stdout
    score = json.loads(text)
    score["wall"] = time.perf_counter() - start
    return score


def vamir_reconstruct(vamir, path, workdir, label, extra, timeout):
    out = os.path.join(workdir, label + ".vtp")
    report = os.path.join(workdir, label + ".json")
    start = time.perf_counter()
    subprocess.run(["timeout", str(timeout), vamir, "reconstruct", path, "-o", out,
                    "--report", report] + extra, check=True, capture_output=True)
    wall = time.perf_counter() - start
    with open(report) as f:
        r = json.load(f)
    return {"seconds": r["seconds"]["evolve"], "wall": wall, "e_mixed": r["e_mixed"],
            "e_max": r["e_max"], "faces": r["faces"], "open_edges": r["open_edges"]}


def run_file(vamir, path, workdir, timeout):
    """Every figure of one file. VTK's defaults run once (their time is not the table's)."""
    problem = vy.read_vti(path)
    result = {"file": os.path.basename(path), "cells": list(problem.cells),
              "materials": problem.names}
    for label, fraction_range, repeats in (("vtk_default", vy.VTK_DEFAULT, 1),
                                           ("vtk", vy.CUT_ALL, REPEATS)):
        output, times = run_vtk(problem, fraction_range, repeats)
        pieces = vy.measure(output, problem)
        result[label] = times
        result[label + "_own"] = own_figures(problem, pieces)
        result[label + "_score"] = vamir_score(vamir, path, problem, pieces, workdir, timeout)
    result["plic"] = vamir_reconstruct(vamir, path, workdir, "plic", ["--strategy", "plic"],
                                       timeout)
    result["explicit"] = vamir_reconstruct(vamir, path, workdir, "explicit",
                                           ["--strategy", "explicit", "--noise-floor", "1e-3"],
                                           timeout)
    result["vtk_cold"] = cold_update(path, timeout)
    return result, problem, pieces


def cut_cells(problem, m, normals):
    """Cells where the filter cuts material m first: its fraction in (1e-6, 1 - 1e-6), no
    earlier material above the filter's lower bound, a nonzero normal."""
    f = problem.fractions
    first = (f[:m] <= vy.CUT_ALL[0]).all(axis=0) if m else np.ones(problem.cell_count, bool)
    return np.flatnonzero(first & (f[m] > vy.MIXED) & (f[m] < 1 - vy.MIXED)
                          & (np.abs(normals).sum(axis=1) > 0))


def cell_centres(problem, cells):
    nx, ny, _ = problem.cells
    ijk = np.stack([cells % nx, (cells // nx) % ny, cells // (nx * ny)], axis=1)
    centre = np.asarray(problem.origin) + (ijk + 0.5) * np.asarray(problem.spacing)
    if problem.dim == 2:
        centre[:, 2] = 0
    return centre


def check_corpus_file(result, problem, pieces):
    name = result["file"]
    own, score = result["vtk_own"], result["vtk_score"]
    two = (problem.repaired() > vy.MIXED).sum(axis=0) == 2
    counts = np.stack([p.count for p in pieces])
    present = problem.repaired() > vy.MIXED
    check(not (present[:, two] & (counts[:, two] == 0)).any(),
          f"{name}: a two-material mixed cell without a piece of one of its materials")
    normals = vy.youngs_normals(problem, 0)
    cells = cut_cells(problem, 0, normals)
    check(len(cells) > 0, f"{name}: no cell where material 0 is cut")
    shift = pieces[0].centroid()[cells] - cell_centres(problem, cells)
    towards = np.einsum("ij,ij->i", shift, normals[cells])
    check((towards < 0).all(), f"{name}: {int((towards >= 0).sum())} of {len(cells)} pieces of "
          f"{problem.names[0]} lie on the side the normal points to (wrong sign)")
    volume = pieces[0].volume[cells] / problem.cell_volume
    worst = float(np.abs(volume - problem.fractions[0][cells]).max())
    check(worst <= 1e-9, f"{name}: a cut piece misses its fraction by {worst:.3g}")
    for key in ("e_mixed", "e_max"):
        check(abs(own[key] - score[key]) <= 1e-11,
              f"{name}: {key} {own[key]:.17g} computed here, {score[key]:.17g} by vamir score")
    check(score["open_edges"] == 0, f"{name}: vamir score finds {score['open_edges']} open edges")
    print(f"{name}: {len(cells)} cut cells of {problem.names[0]} checked; largest volume "
          f"miss {worst:.3g}; E {score['e_mixed']:.3g}, e_max {score['e_max']:.3g}")


def plic_interfaces(path, problem):
    """Per cell, the 2D interface segment of vamir's PLIC output (faces with a material on both
    sides), for the cells holding exactly one; a dict cell -> (2, 2) endpoints."""
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    points = vy.ns.vtk_to_numpy(poly.GetPoints().GetData())[:, :2]
    lines = vy.ns.vtk_to_numpy(poly.GetLines().GetConnectivityArray()).reshape(-1, 2)
    data = poly.GetCellData()
    front, back = (vy.ns.vtk_to_numpy(data.GetArray(a)) for a in ("front_material",
                                                                   "back_material"))
    segments = points[lines[(front >= 0) & (back >= 0)]]
    ij = np.floor((segments.mean(axis=1) - problem.origin[:2]) / problem.spacing[:2]).astype(int)
    return unique_per_cell(segments, ij[:, 0] + problem.cells[0] * ij[:, 1])


def vtk_interfaces(piece, problem):
    """The same for VTK's pieces of one material: the polygon edges inside their cell."""
    conn, offsets, source = piece.polygons
    nxt = np.arange(1, len(conn) + 1)
    nxt[offsets[1:] - 1] = offsets[:-1]
    segments = np.stack([piece.points[conn, :2], piece.points[conn[nxt], :2]], axis=1)
    cell = np.repeat(source, np.diff(offsets))
    nx = problem.cells[0]
    local = ((segments.mean(axis=1) - problem.origin[:2]) / problem.spacing[:2]
             - np.stack([cell % nx, cell // nx], axis=1))
    inside = ((local > 1e-9) & (local < 1 - 1e-9)).all(axis=1)
    return unique_per_cell(segments[inside], cell[inside])


def unique_per_cell(segments, cells):
    cell, count = np.unique(cells, return_counts=True)
    single = set(cell[count == 1].tolist())
    return {int(c): s for c, s in zip(cells, segments) if int(c) in single}


def check_against_plic(result, problem, pieces, workdir):
    """2D: in every cell both cut for two materials, VTK's interface is vamir's PLIC's."""
    name = result["file"]
    f = problem.fractions
    lo, hi = vy.CUT_ALL
    two = ((f > lo) & (f < hi)).sum(axis=0) == 2
    two &= (f > 0).sum(axis=0) == 2
    ours = plic_interfaces(os.path.join(workdir, "plic.vtp"), problem)
    theirs = {}
    for piece in pieces:  # both pieces of a two-material cell hold its interface
        if piece.polygons is not None:
            for c, segment in vtk_interfaces(piece, problem).items():
                theirs.setdefault(c, segment)
    cells = [c for c in np.flatnonzero(two) if c in ours and c in theirs]
    h = problem.spacing[0]
    worst = 0.0
    for c in cells:
        a, b = ours[c], theirs[c]
        worst = max(worst, min(np.abs(a - b).max(), np.abs(a - b[::-1]).max()) / h)
    check(len(cells) == int(two.sum()),
          f"{name}: {int(two.sum()) - len(cells)} two-material cells without one interface "
          "segment in each output")
    check(worst <= 1e-6, f"{name}: VTK's interface is {worst:.3g} cells off vamir's PLIC")
    print(f"{name}: {len(cells)} cells, VTK's interface within {worst:.3g} cells of vamir's PLIC")


def half_space_problem(cells, inside):
    """Two materials split by a half-space of unit-spaced cells: `inside(i, j, k)` is the first
    material's exact fraction of cell (i, j, k)."""
    nx, ny, nz = cells
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    first = inside(i.ravel(), j.ravel(), k.ravel()).astype(float)
    return vy.Problem(["first", "second"], [first, 1 - first], cells, (1, 1, 1), (0, 0, 0))


def diagonal_fraction(s):
    """Area of {u + v < s} within the unit square."""
    s = np.clip(s, 0, 2)
    return np.where(s <= 1, s * s / 2, 1 - (2 - s) ** 2 / 2)


def check_straight_interfaces():
    cases = [
        ("x = 2.3", half_space_problem((6, 5, 1), lambda i, j, k: np.clip(2.3 - i, 0, 1)),
         lambda p: p[:, 0], 2.3),
        ("x + y = 7.4", half_space_problem((8, 8, 1),
                                           lambda i, j, k: diagonal_fraction(7.4 - i - j)),
         lambda p: p[:, 0] + p[:, 1], 7.4),
        ("z = 2.4", half_space_problem((4, 3, 5), lambda i, j, k: np.clip(2.4 - k, 0, 1)),
         lambda p: p[:, 2], 2.4),
    ]
    for label, problem, level, at in cases:
        output, _ = run_vtk(problem)
        pieces = vy.measure(output, problem)
        f = problem.fractions[0]
        # Youngs's normal is exact where the 3^dim neighbourhood lies in the domain (at the
        # boundary the nearest cell standing in outside bends the diagonal one).
        nx, ny, nz = problem.cells
        c = np.arange(problem.cell_count)
        ijk = np.stack([c % nx, (c // nx) % ny, c // (nx * ny)], axis=1)
        interior = ((ijk > 0) & (ijk < np.asarray(problem.cells) - 1))[:, :problem.dim].all(1)
        cut = np.flatnonzero((f > 0) & (f < 1) & interior)
        first = pieces[0]
        # The first material's pieces reach up to the interface and no further, the second's
        # start there: the extreme corner of each piece lies on it.
        reach_first = np.full(problem.cell_count, -np.inf)
        np.maximum.at(reach_first, first.corner_cell, level(first.corner_xyz))
        second = pieces[1]
        reach_second = np.full(problem.cell_count, np.inf)
        np.minimum.at(reach_second, second.corner_cell, level(second.corner_xyz))
        miss = max(np.abs(reach_first[cut] - at).max(), np.abs(reach_second[cut] - at).max())
        volume = np.abs(first.volume[cut] - f[cut]).max()
        check(miss <= 1e-9, f"straight interface {label}: the pieces cut {miss:.3g} off it")
        check(volume <= 1e-9,
              f"straight interface {label}: a piece misses its area by {volume:.3g}")
        check(len(cut) > 0 and (first.count[cut] > 0).all() and (second.count[cut] > 0).all(),
              f"straight interface {label}: a cut cell without a piece of each material")
        print(f"straight interface {label}: {len(cut)} cut cells, off by {miss:.3g}")


def percent(x):
    """A fraction error in percent, as the corpus tables give it; tiny ones in exponent form."""
    v = 100 * x
    return f"{v:.4f}" if v == 0 or v >= 1e-4 else f"{v:.1e}"


def table(results, loads):
    rows = ["| file | cells | mixed | VTK Update s | VTK first Update s | VTK set-up s | "
            "VTK E % | VTK e_max % | "
            "cells missing a material | VTK defaults: E %, e_max %, cells missing a material | "
            "plic s (wall) | plic E % | explicit s (wall) | explicit E % |",
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | "
            "---: | ---: |"]
    for r in results:
        cells = " x ".join(str(n) for n in r["cells"] if n > 1)
        v, s, o = r["vtk"], r["vtk_score"], r["vtk_own"]
        ds, do = r["vtk_default_score"], r["vtk_default_own"]
        p, e = r["plic"], r["explicit"]
        rows.append(f"| `{r['file'][:-4]}` | {cells} | {s['mixed_cells']} | {v['update']:.3f} | "
                    f"{r['vtk_cold']:.3f} | {v['setup']:.3f} | {percent(s['e_mixed'])} | "
                    f"{percent(s['e_max'])} | "
                    f"{o['missing_cells']} | {percent(ds['e_mixed'])}, {percent(ds['e_max'])}, "
                    f"{do['missing_cells']} | {p['seconds']:.3f} ({p['wall']:.2f}) | "
                    f"{percent(p['e_mixed'])} | {e['seconds']:.2f} ({e['wall']:.2f}) | "
                    f"{percent(e['e_mixed'])} |")
    return "\n".join(rows) + "\n\n" + "\n".join(loads)


def uptime():
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("vamir")
    parser.add_argument("corpus")
    parser.add_argument("--quick", help="one file of CORPUS, with the checks")
    parser.add_argument("--out", help="keep each file's figures here (DIR/<file>.json)")
    parser.add_argument("--timeout", type=int, default=900, help="seconds per vamir command")
    parser.add_argument("--picture", help="draw VTK's pieces of the first 2D file as this PNG")
    parser.add_argument("--cold-update", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.cold_update:
        _, times = run_vtk(vy.read_vti(args.cold_update), repeats=1)
        print(times["update"])
        return 0
    loads = ["before: " + uptime()]
    with tempfile.TemporaryDirectory() as scratch:
        out = args.out or scratch
        os.makedirs(out, exist_ok=True)
        files = ([os.path.join(args.corpus, args.quick)] if args.quick
                 else sorted(glob.glob(os.path.join(args.corpus, "*.vti"))))
        results = []
        for path in files:
            stored = os.path.join(out, os.path.basename(path) + ".json")
            if os.path.exists(stored) and not args.quick:
                with open(stored) as f:
                    result = json.load(f)
                if "vtk_cold" not in result:  # figures kept by an earlier version
                    result["vtk_cold"] = cold_update(path, args.timeout)
                    with open(stored, "w") as f:
                        json.dump(result, f, indent=1)
                results.append(result)
                continue
            result, problem, pieces = run_file(args.vamir, path, scratch, args.timeout)
            if args.quick:
                check_corpus_file(result, problem, pieces)
                if problem.dim == 2:
                    check_against_plic(result, problem, pieces, scratch)
            if args.picture and problem.dim == 2:
                vtk_youngs_picture.draw(problem, pieces, args.picture)
                args.picture = None
            with open(stored, "w") as f:
                json.dump(result, f, indent=1)
            results.append(result)
            print(f"{result['file']}: done", file=sys.stderr)
        if args.quick:
            check_straight_interfaces()
    loads.append("after: " + uptime())
    print(table(results, loads))
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
