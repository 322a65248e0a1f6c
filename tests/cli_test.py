#!/usr/bin/python3
"""End-to-end tests of the `vamir` command: exit codes, messages, outputs.

Run by ctest with the path of the vamir executable as the first argument."""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

VAMIR = None


def run(*args, cwd=None):
    return subprocess.run([VAMIR, *map(str, args)], capture_output=True, text=True, cwd=cwd)


def overlap(lo, hi, a, b):
    return max(0.0, min(hi, b) - max(lo, a))


def box_fraction(cell, h, box):
    """Fraction of cell (i, j, k) of size h covered by the axis-aligned box ((x0,y0,z0),(x1,y1,z1))."""
    f = 1.0
    for axis in range(3):
        lo = cell[axis] * h
        f *= overlap(lo, lo + h, box[0][axis], box[1][axis]) / h
    return f


def write_box_case(path, n, box):
    """A legacy VTK fraction file (STRUCTURED_POINTS, ASCII) of a box in empty space."""
    h = 1.0 / n
    cells = [(i, j, k) for k in range(n) for j in range(n) for i in range(n)]
    inside = [box_fraction(c, h, box) for c in cells]
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\nbox case\nASCII\nDATASET STRUCTURED_POINTS\n")
        f.write(f"DIMENSIONS {n + 1} {n + 1} {n + 1}\nORIGIN 0 0 0\nSPACING {h} {h} {h}\n")
        f.write(f"CELL_DATA {n ** 3}\n")
        for name, values in (("empty", [1 - v for v in inside]), ("box", inside)):
            f.write(f"SCALARS {name} double 1\nLOOKUP_TABLE default\n")
            f.write("\n".join(repr(v) for v in values) + "\n")
    return inside


def box_obj(lo, hi, inward=False):
    """OBJ text of an axis-aligned box, outward-oriented (or inward when it bounds a cavity)."""
    corners = [(x, y, z) for z in (lo[2], hi[2]) for y in (lo[1], hi[1]) for x in (lo[0], hi[0])]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in corners]
    for q in quads:
        q = q[::-1] if inward else q
        lines.append("f " + " ".join(str(i + 1) for i in q))
    return "\n".join(lines) + "\n"


def write_regions(tmp, box):
    with open(os.path.join(tmp, "box.obj"), "w") as f:
        f.write(box_obj(*box))
    with open(os.path.join(tmp, "empty.obj"), "w") as f:
        # The domain with the box as a cavity: two components in one file.
        f.write(box_obj((0, 0, 0), (1, 1, 1)))
        inner = box_obj(*box, inward=True).splitlines()
        for line in inner:
            if line.startswith("f "):
                f.write("f " + " ".join(str(int(i) + 8) for i in line.split()[1:]) + "\n")
            else:
                f.write(line + "\n")


class Usage(unittest.TestCase):
    def test_help(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        for command in ("generate", "info", "score"):
            self.assertIn(command, r.stdout)
        self.assertEqual(run("generate", "--help").returncode, 0)

    def test_unknown_option_is_one_line_exit_2(self):
        r = run("info", "--no-such-option", "x.vti")
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)

    def test_bad_value_exit_2(self):
        r = run("generate", "sphere-box", "--res", "-3", "-o", "x.vti")
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        r = run("generate", "no-such-case", "-o", "x.vti")
        self.assertEqual(r.returncode, 2)
        self.assertIn("sphere-box", r.stderr)

    def test_no_subcommand_exit_2(self):
        self.assertEqual(run().returncode, 2)


class GenerateAndInfo(unittest.TestCase):
    def test_sphere_box_exact_volumes(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "s.vti")
            r = run("generate", "sphere-box", "--res", "32", "-o", path)
            self.assertEqual(r.returncode, 0, r.stderr)
            r = run("info", path, "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            info = json.loads(r.stdout)
            self.assertEqual(info["dimension"], 3)
            self.assertEqual(info["cells"], [32, 32, 32])
            volumes = {m["name"]: m["volume"] for m in info["materials"]}
            sphere = 4.0 / 3.0 * math.pi * 0.2 ** 3
            self.assertAlmostEqual(volumes["sphere"], sphere, delta=1e-9)
            self.assertAlmostEqual(volumes["box"], 0.064 - sphere / 8, delta=1e-9)
            self.assertAlmostEqual(sum(volumes.values()), 1.0, delta=1e-12)
            for key in ("mixed_cells", "pure_cells", "max_materials_per_cell"):
                self.assertIn(key, info)
            self.assertEqual(info["mixed_cells"] + info["pure_cells"], 32 ** 3)
            self.assertEqual(info["max_materials_per_cell"], 3)

    def test_absurd_resolution_refused_without_output(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "big.vti")
            r = run("generate", "spheres", "--res", "100000", "-o", path)
            self.assertIn(r.returncode, (1, 2))
            self.assertFalse(os.path.exists(path))
            self.assertEqual(os.listdir(tmp), [])

    def test_every_case_generates(self):
        with tempfile.TemporaryDirectory() as tmp:
            for case, res in (("letter-a", 0), ("junction", 0), ("spheres", 16), ("bubble", 16),
                              ("swirler", 16), ("heightfield", 16), ("voronoi", 8)):
                path = os.path.join(tmp, case + ".vtk")
                r = run("generate", case, "--res", res, "-o", path)
                self.assertEqual(r.returncode, 0, case + ": " + r.stderr)
                r = run("info", path, "--json")
                self.assertEqual(r.returncode, 0, case + ": " + r.stderr)
                total = sum(m["volume"] for m in json.loads(r.stdout)["materials"])
                self.assertGreater(total, 0)


class BadInput(unittest.TestCase):
    def check_rejected(self, path, *words):
        r = run("info", path)
        self.assertEqual(r.returncode, 1, r.stderr)
        message = r.stderr.strip()
        self.assertEqual(len(message.splitlines()), 1, message)
        self.assertIn(os.path.basename(path), message)
        for w in words:
            self.assertIn(w, message)

    def test_missing_file(self):
        self.check_rejected("/nonexistent/none.vti")

    def test_truncated_and_malformed(self):
        with tempfile.TemporaryDirectory() as tmp:
            good = os.path.join(tmp, "good.vtk")
            self.assertEqual(run("generate", "junction", "-o", good, "--format", "vtk_ascii").returncode, 0)
            data = open(good, "rb").read()
            for cut in (10, len(data) // 3, len(data) // 2, len(data) - 40):
                bad = os.path.join(tmp, f"cut{cut}.vtk")
                open(bad, "wb").write(data[:cut])
                self.check_rejected(bad)
            garbage = os.path.join(tmp, "garbage.vti")
            open(garbage, "wb").write(b"<VTKFile type='ImageData'><ImageData WholeExtent='0 99999")
            self.check_rejected(garbage)

    def test_fraction_rules_name_the_cell(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "sum.vtk")
            write_box_case(path, 2, ((0.1, 0.1, 0.1), (0.6, 0.6, 0.6)))
            lines = open(path).read().splitlines()
            box_values = lines.index("SCALARS box double 1") + 2
            lines[box_values + 3] = repr(float(lines[box_values + 3]) + 0.1)  # cell 3 sums to 1.1
            open(path, "w").write("\n".join(lines) + "\n")
            self.check_rejected(path, "cell 3", "sum")


class Score(unittest.TestCase):
    box = ((0.1, 0.15, 0.2), (0.6, 0.7, 0.55))

    def score(self, tmp, box_for_regions):
        write_box_case(os.path.join(tmp, "box.vtk"), 4, self.box)
        write_regions(tmp, box_for_regions)
        r = run("score", os.path.join(tmp, "box.vtk"), "--region", "box=" + os.path.join(tmp, "box.obj"),
                "--region", "empty=" + os.path.join(tmp, "empty.obj"), "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        return json.loads(r.stdout)

    def test_exact_box_scores_zero(self):
        with tempfile.TemporaryDirectory() as tmp:
            s = self.score(tmp, self.box)
            for key in ("e_mixed", "e_max", "e_all", "partition_defect", "open_edges", "mixed_cells"):
                self.assertIn(key, s)
            self.assertLess(s["e_mixed"], 1e-12)
            self.assertLess(s["e_max"], 1e-12)
            self.assertLess(s["partition_defect"], 1e-12)
            self.assertEqual(s["open_edges"], 0)
            volumes = {m["name"]: m for m in s["materials"]}
            self.assertAlmostEqual(volumes["box"]["reconstructed_volume"], 0.5 * 0.55 * 0.35, delta=1e-14)

    def test_shifted_box_gives_closed_form_error(self):
        shift = 0.07
        shifted = ((self.box[0][0] + shift, self.box[0][1], self.box[0][2]),
                   (self.box[1][0] + shift, self.box[1][1], self.box[1][2]))
        n, h = 4, 0.25
        cells = [(i, j, k) for k in range(n) for j in range(n) for i in range(n)]
        given = [box_fraction(c, h, self.box) for c in cells]
        moved = [box_fraction(c, h, shifted) for c in cells]
        errors = [abs(a - b) for a, b in zip(given, moved)]
        mixed = [e for e, g in zip(errors, given) if 1e-6 < g < 1 - 1e-6]
        with tempfile.TemporaryDirectory() as tmp:
            s = self.score(tmp, shifted)
            self.assertEqual(s["mixed_cells"], len(mixed))
            self.assertAlmostEqual(s["e_mixed"], sum(mixed) / len(mixed), delta=1e-12)
            self.assertAlmostEqual(s["e_max"], max(errors), delta=1e-12)
            self.assertAlmostEqual(s["e_all"], sum(errors) / len(errors), delta=1e-12)

    def test_inward_or_repeated_regions_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            case = os.path.join(tmp, "box.vtk")
            write_box_case(case, 2, self.box)
            write_regions(tmp, self.box)
            inward = os.path.join(tmp, "inward.obj")
            with open(inward, "w") as f:
                f.write(box_obj(*self.box, inward=True))
            r = run("score", case, "--region", "box=" + inward)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("inward.obj", r.stderr)
            self.assertIn("outward", r.stderr)
            box = os.path.join(tmp, "box.obj")
            r = run("score", case, "--region", "box=" + box, "--region", "box=" + box)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("twice", r.stderr)

    def test_mesh_of_another_problem_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            box = os.path.join(tmp, "box.vtk")
            write_box_case(box, 2, self.box)
            junction = os.path.join(tmp, "junction.vti")
            self.assertEqual(run("generate", "junction", "-o", junction).returncode, 0)
            mesh = os.path.join(tmp, "junction.vtp")
            self.assertEqual(run("reconstruct", junction, "-o", mesh, "--max-sweeps", 2).returncode, 0)
            r = run("score", box, mesh)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("junction.vtp", r.stderr)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)

    def test_unknown_region_material_exit_2(self):
        with tempfile.TemporaryDirectory() as tmp:
            write_box_case(os.path.join(tmp, "box.vtk"), 2, self.box)
            write_regions(tmp, self.box)
            r = run("score", os.path.join(tmp, "box.vtk"), "--region", "steel=" + os.path.join(tmp, "box.obj"))
            self.assertEqual(r.returncode, 2)
            self.assertIn("box", r.stderr)


if __name__ == "__main__":
    VAMIR = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
