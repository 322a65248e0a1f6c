#!/usr/bin/python3
"""The distance to the truth for the README: every strategy on an icosphere of 20480 triangles at
48^3, the bundled meshes (data/meshes: cow, genus 0; eight, genus 2) at 32^3 and 64^3, and every
generated case at its default size (CASES, as in the README's comparison table) against its
model (`--truth case:NAME`). Runs `vamir generate`, `vamir compare --truth ... --json` and, for
the stability check, `vamir score --samples-per-cell` at twice the default density on the
icosphere's explicit and PLIC meshes; then prints the tables.

    tests/bench/truth_table.py build/cli/vamir OUTDIR [NAME,...]  # run what is missing, print
    tests/bench/truth_table.py --tables OUTDIR                    # print from OUTDIR/*.json

NAME,... limits the run to those row groups (icosphere, cow, eight or a case's name).

The level set runs alone with --max-sweeps LEVELSET_STEPS (its default is 400 steps; the table
says so), every other strategy with its defaults. A result whose JSON exists is not run again."""
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = os.path.join(HERE, "..", "..", "data", "meshes")
ORDER = ["explicit", "levelset", "plic", "isosurface", "isosurface-iterated", "discrete"]
FAST = [s for s in ORDER if s != "levelset"]
LEVELSET_STEPS = 20
DEFAULT_DENSITY = 8
# Every case of `vamir generate` at its default size: (name, resolution, dimension).
CASES = [("spheres", 64, 3), ("sphere-box", 64, 3), ("swirler", 64, 3), ("voronoi", 32, 3),
         ("bubble", 64, 3), ("heightfield", 258, 3), ("junction", 20, 2), ("letter-a", 20, 2)]


def icosphere(path, levels=5):
    """An icosahedron subdivided `levels` times onto the unit sphere (20 * 4^levels triangles)."""
    t = (1 + 5 ** 0.5) / 2
    unit = lambda v: tuple(c / math.sqrt(sum(x * x for x in v)) for c in v)
    p = [unit(v) for v in [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
                           (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
         (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                p.append(unit(tuple((x + y) / 2 for x, y in zip(p[a], p[b]))))
                middle[key] = len(p) - 1
            return middle[key]

        f = [g for a, b, c in f for g in
             ((a, mid(a, b), mid(c, a)), (b, mid(b, c), mid(a, b)), (c, mid(c, a), mid(b, c)),
              (mid(a, b), mid(b, c), mid(c, a)))]
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(p), len(f)))
        out.writelines("%.17g %.17g %.17g\n" % v for v in p)
        out.writelines("3 %d %d %d\n" % g for g in f)


def run_json(args, path):
    if os.path.exists(path):
        return
    text = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def inputs(outdir):
    """(name, fraction file, --truth spec, generate arguments) of every row group."""
    ico = os.path.join(outdir, "icosphere.off")
    if not os.path.exists(ico):
        icosphere(ico)
    rows = [("icosphere", 48, ico)]
    for res in (32, 64):
        for mesh in ("cow", "eight"):
            rows.append((mesh, res, os.path.abspath(os.path.join(MESHES, mesh + ".off"))))
    rows += [(name, res, "case:" + name) for name, res, _ in CASES]
    return rows


def run(vamir, outdir, only=None):
    os.makedirs(outdir, exist_ok=True)
    groups = [g for g in inputs(outdir) if only is None or g[0] in only]
    for levelset in (False, True):
        for name, res, truth in groups:
            stem = os.path.join(outdir, "%s-%d" % (name, res))
            # The heightfield's z layers are not uniform: a rectilinear grid file.
            fractions = stem + (".vtr" if name == "heightfield" else ".vti")
            if not os.path.exists(fractions):
                generate = ([vamir, "generate", name, "--res", str(res)] if truth.startswith("case:")
                            else [vamir, "generate", "mesh", "--from", truth, "--res", str(res)])
                subprocess.run(generate + ["-o", fractions], check=True)
            compare = [vamir, "compare", fractions, "--truth", truth, "--json"]
            if levelset:
                run_json(compare + ["--strategies", "levelset", "--max-sweeps", str(LEVELSET_STEPS)],
                         stem + "-levelset.json")
            else:
                run_json(compare + ["--strategies", ",".join(FAST)], stem + ".json")
        if not levelset and groups and groups[0][0] == "icosphere":
            stability(vamir, outdir, groups[0])


def stability(vamir, outdir, group):
    """The icosphere's explicit and PLIC meshes scored at the default and twice its density."""
    name, res, truth = group
    stem = os.path.join(outdir, "%s-%d" % (name, res))
    for strategy in ("explicit", "plic"):
        mesh = "%s-%s.vtp" % (stem, strategy)
        if not os.path.exists(mesh):
            subprocess.run([vamir, "reconstruct", stem + ".vti", "--strategy", strategy, "-o", mesh],
                           check=True, capture_output=True)
        for density in (DEFAULT_DENSITY, 2 * DEFAULT_DENSITY):
            run_json([vamir, "score", stem + ".vti", mesh, "--truth", truth, "--samples-per-cell",
                      str(density), "--json"], "%s-%s-density%d.json" % (stem, strategy, density))


def load_rows(outdir, name, res):
    stem = os.path.join(outdir, "%s-%d" % (name, res))
    rows = []
    for path in (stem + ".json", stem + "-levelset.json"):
        if os.path.exists(path) and os.path.getsize(path) > 0:
            with open(path) as f:
                rows += json.load(f)["strategies"]
    rows.sort(key=lambda r: ORDER.index(r["name"]))
    return rows


def dimension(name):
    return next((d for n, _, d in CASES if n == name), 3)


def print_tables(outdir):
    print("| input | strategy | E | mean | p95 | max (two-sided Hausdorff) | mean, model units | seconds |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for name, res, _ in inputs(outdir):
        for r in load_rows(outdir, name, res):
            d = r["truth"]["all"]["two_sided"]
            label = r["name"] + (" (%d steps)" % LEVELSET_STEPS if r["name"] == "levelset" else "")
            # heightfield's grid is N x N x 10 (its z layers are the case's, not --res).
            size = "%d^2 x 10" % res if name == "heightfield" else "%d^%d" % (res, dimension(name))
            print("| %s %s | %s | %.3g%% | %.3g | %.3g | %.3g | %.3g | %.1f |" % (
                name, size, label, 100 * r["e_mixed"], d["mean_cells"], d["p95_cells"],
                d["max_cells"], d["mean"], r["seconds"]))
    print("\nDistances in cell widths but for the model-unit column, all material pairs pooled, "
          "both directions.\n")
    print("| icosphere 48^3 | samples per cell | mean | p95 | max | change of the largest |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for strategy in ("explicit", "plic"):
        figures = []
        for density in (DEFAULT_DENSITY, 2 * DEFAULT_DENSITY):
            path = os.path.join(outdir, "icosphere-48-%s-density%d.json" % (strategy, density))
            if not os.path.exists(path):
                continue
            with open(path) as f:
                figures.append((density, json.load(f)["truth"]["all"]["two_sided"]))
        for k, (density, d) in enumerate(figures):
            change = ""
            if k == 1:
                base = figures[0][1]
                change = "%.2f%%" % (100 * max(abs(d[key] - base[key]) / base[key]
                                               for key in ("mean", "p95", "max")))
            print("| %s | %d | %.4g | %.4g | %.4g | %s |" % (
                strategy, density, d["mean_cells"], d["p95_cells"], d["max_cells"], change))


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--tables":
        print_tables(sys.argv[2])
    elif len(sys.argv) in (3, 4):
        run(sys.argv[1], sys.argv[2], sys.argv[3].split(",") if len(sys.argv) == 4 else None)
        print_tables(sys.argv[2])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
