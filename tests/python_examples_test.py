#!/usr/bin/python3
"""Every script in examples/python/ run as a user runs it, from its own directory, and its
outputs checked.

- reconstruct_and_plot.py: the mesh file reads back with the metric's figures the script
  printed, and the plot is a PNG of the size matplotlib was asked for (its plot part is checked
  only when matplotlib, Debian's python3-matplotlib, is installed; without it the script prints
  the slice's largest errors instead, and those are checked);
- custom_schedule.py: the built-in schedule gives vamir.reconstruct's mesh, the other schedule
  a worse E;
- explicit_vs_levelset.py: one row per method, every E finite and non-negative, no open edges.

A script added to examples/python/ without a check here fails the test.

Usage: python_examples_test.py EXAMPLES_DIR, with PYTHONPATH naming the built module.
"""
import math
import os
import re
import struct
import subprocess
import sys
import tempfile

import vamir

EXAMPLES = os.path.abspath(sys.argv[1])
FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)


def run(script, directory, *args):
    """The script's standard output; a failing script is a failure with its stderr."""
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args], cwd=directory,
                          capture_output=True, text=True, timeout=400,
                          env=dict(os.environ, MPLBACKEND="Agg"))
    check(done.returncode == 0, f"{script} exited {done.returncode}: {done.stderr[-2000:]}")
    return done.stdout


def png_size(path):
    """(width, height) from a PNG's IHDR chunk, or None when the file is not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def has_matplotlib():
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def check_reconstruct_and_plot(directory):
    out = run("reconstruct_and_plot.py", directory, "spheres", "24")
    mesh_path = os.path.join(directory, "spheres.vtp")
    check(os.path.exists(mesh_path), "reconstruct_and_plot.py wrote no spheres.vtp")
    if os.path.exists(mesh_path):
        mesh = vamir.read_reconstruction(mesh_path)
        s = vamir.score(vamir.generate("spheres", res=24), mesh)
        printed = re.search(r"E = ([0-9.]+) % over (\d+) mixed cells.* (\d+) faces, open edges (\d+)",
                            out)
        check(printed is not None, f"reconstruct_and_plot.py printed no score: {out!r}")
        if printed:
            check(abs(float(printed[1]) - 100 * s["e_mixed"]) <= 5e-5,
                  f"printed E {printed[1]} % is not the file's {100 * s['e_mixed']:.6f} %")
            check(int(printed[2]) == s["mixed_cells"] and int(printed[3]) == s["faces"],
                  "printed mixed cells and faces are not the file's")
            check(int(printed[4]) == 0 and s["open_edges"] == 0, "the mesh has open edges")
    plot = os.path.join(directory, "spheres_error.png")
    if not has_matplotlib():
        print("reconstruct_and_plot.py: matplotlib (Debian python3-matplotlib) is not installed, "
              "so the plot is not checked; checking the printed largest errors instead")
        check(len(re.findall(r"cell \(i=\d+, j=\d+\): error", out)) == 5,
              f"without matplotlib the script printed no largest errors: {out!r}")
        return
    size = png_size(plot) if os.path.exists(plot) else None
    # savefig at dpi 120 of matplotlib's default 6.4 x 4.8 inch figure.
    check(size == (768, 576), f"spheres_error.png is not a 768 x 576 PNG: {size}")
    if size:
        # A slice of coloured cells compresses to tens of KB; an empty axis to a few.
        check(os.path.getsize(plot) > 10_000, f"spheres_error.png holds {os.path.getsize(plot)} "
              "bytes, too few for a plotted slice")
        print(f"reconstruct_and_plot.py: spheres_error.png {size[0]} x {size[1]}, "
              f"{os.path.getsize(plot)} bytes")


def check_custom_schedule(directory):
    out = run("custom_schedule.py", directory, "spheres", "16")
    check("the same mesh as vamir.reconstruct: True" in out,
          f"custom_schedule.py: the built-in schedule did not give reconstruct's mesh: {out!r}")
    e = {m[1]: float(m[2]) for m in re.finditer(r"(built-in|geometric)\s*:.*E = ([0-9.]+) %", out)}
    check(set(e) == {"built-in", "geometric"}, f"custom_schedule.py printed {out!r}")
    if len(e) == 2:
        check(e["built-in"] < e["geometric"],
              f"the built-in schedule's E {e['built-in']} % is not below the geometric one's")


def check_explicit_vs_levelset(directory):
    out = run("explicit_vs_levelset.py", directory)
    rows = re.findall(r"^(explicit|levelset|plic)\s+(\S+)\s+(\S+)\s+(\d+)", out, re.M)
    check([r[0] for r in rows] == ["explicit", "levelset", "plic"],
          f"explicit_vs_levelset.py printed {out!r}")
    for name, e, e_max, open_edges in rows:
        check(math.isfinite(float(e)) and 0 <= float(e) <= float(e_max),
              f"{name}: E {e} % is not finite and at most its max {e_max} %")
        check(open_edges == "0", f"{name}: {open_edges} open edges")


CHECKS = {
    "reconstruct_and_plot.py": check_reconstruct_and_plot,
    "custom_schedule.py": check_custom_schedule,
    "explicit_vs_levelset.py": check_explicit_vs_levelset,
}

for script in sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".py")):
    if script not in CHECKS:
        FAILURES.append(f"{script} has no check in python_examples_test.py")
        continue
    with tempfile.TemporaryDirectory() as directory:
        CHECKS[script](directory)

for failure in FAILURES:
    print("FAIL:", failure)
print(f"python_examples_test: {len(CHECKS)} scripts, {len(FAILURES)} failures")
sys.exit(1 if FAILURES else 0)
