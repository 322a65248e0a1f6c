#!/usr/bin/python3
"""Every strategy on every generated case: runs `vamir generate CASE` and `vamir compare CASE
--json` (one Seed per case, every figure from the metric) and prints the README's tables.

    tests/bench/compare_cases.py build/cli/vamir OUTDIR [CASE ...]   # run, then print
    tests/bench/compare_cases.py --tables OUTDIR [CASE ...]          # print from OUTDIR/*.json

Each case's JSON is kept in OUTDIR/CASE.json, its chart in OUTDIR/CASE-chart.png and, for 2D
cases, the pictures in OUTDIR/render-CASE/. A case whose JSON exists is not run again. Rows of
later runs of single strategies (`vamir compare CASE --strategies NAME --json > OUTDIR/CASE-NAME.json`,
from the same Seed: same D and random seed) replace or join that case's rows by name."""
import glob
import json
import math
import os
import subprocess
import sys

CASES = ["junction", "letter-a", "voronoi", "bubble", "swirler", "sphere-box", "heightfield", "spheres"]
TWO_D = {"junction", "letter-a"}
ORDER = ["explicit", "levelset", "plic", "isosurface", "isosurface-iterated", "discrete"]


def run_case(vamir, outdir, case):
    result = os.path.join(outdir, case + ".json")
    if os.path.exists(result):
        return
    # .vtr holds the rectilinear grids (heightfield) as well as the uniform ones.
    fractions = os.path.join(outdir, case + ".vtr")
    if not os.path.exists(fractions):
        subprocess.run([vamir, "generate", case, "-o", fractions], check=True)
    args = [vamir, "compare", fractions, "--json", "--plot", os.path.join(outdir, case + "-chart.png")]
    if case in TWO_D:
        args += ["--render", os.path.join(outdir, "render-" + case)]
    text = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    with open(result + ".tmp", "w") as f:
        f.write(text)
    os.replace(result + ".tmp", result)


def load_case(outdir, case):
    with open(os.path.join(outdir, case + ".json")) as f:
        data = json.load(f)
    rows = data["strategies"]
    for row_file in sorted(glob.glob(os.path.join(outdir, case + "-*.json"))):
        if os.path.getsize(row_file) == 0:
            continue
        with open(row_file) as f:
            extra = json.load(f)
        assert extra["seed"]["subdivisions"] == data["seed"]["subdivisions"], row_file
        for row in extra["strategies"]:
            names = [r["name"] for r in rows]
            if row["name"] in names:
                rows[names.index(row["name"])] = row
            else:
                rows.append(row)
    # In the order `vamir compare` registers the strategies.
    rows.sort(key=lambda r: ORDER.index(r["name"]) if r["name"] in ORDER else len(ORDER))
    return data


def percent(x):
    return "%.3g%%" % (100 * x) if x >= 1e-12 else "< 1e-10%"


def components(row):
    parts = [m.get("components") for m in row["materials"]]
    if any(p is None for p in parts):
        return "-"
    return " ".join(str(p) for p in parts) if len(parts) <= 8 else "%d..%d" % (min(parts), max(parts))


def print_case(case, data):
    rows = data["strategies"]
    mixed = data["seed"]["mixed_cells"]
    print(f"**{case}** ({mixed} mixed cells)\n")
    print("| method | E | max | mean all cells | defect | open | mismatch | angle deg | faces | pieces per material | seconds |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print("| %s | %s | %s | %s | %.1e | %d | %.3g | %.2f | %d | %s | %.1f |" % (
            r["name"], percent(r["e_mixed"]), percent(r["e_max"]), percent(r["e_all"]),
            r["partition_defect"], r["open_edges"], r["interface_mismatch"],
            math.degrees(r["mean_normal_angle"]), r["faces"], components(r), r["seconds"]))
    print()


def print_summary(results):
    names = [r["name"] for r in next(iter(results.values()))["strategies"]]
    print("| case | " + " | ".join(names) + " |")
    print("| --- |" + " --- |" * len(names))
    for case, data in results.items():
        by_name = {r["name"]: r for r in data["strategies"]}
        print(f"| {case} | " + " | ".join(percent(by_name[n]["e_mixed"]) if n in by_name else "-" for n in names) + " |")
    print()


def main():
    argv = sys.argv[1:]
    tables_only = argv and argv[0] == "--tables"
    if tables_only:
        argv = argv[1:]
    else:
        vamir = os.path.abspath(argv.pop(0))
    outdir = argv.pop(0)
    cases = argv or CASES
    os.makedirs(outdir, exist_ok=True)
    results = {}
    for case in cases:
        if not tables_only:
            run_case(vamir, outdir, case)
        path = os.path.join(outdir, case + ".json")
        if os.path.exists(path) and os.path.getsize(path) > 0:
            results[case] = load_case(outdir, case)
    if not results:
        sys.exit("no results in " + outdir)
    print_summary(results)
    for case, data in results.items():
        print_case(case, data)


if __name__ == "__main__":
    main()
