#!/usr/bin/python3
"""End-to-end tests of `vamir reconstruct` and `vamir compare`: every output, report and trace,
the level-set strategy's saved grids, fields carried onto the mesh, split regions scored back,
and the usage errors, through the command line.

Run by ctest with the path of the vamir executable as the first argument. Uses Debian's VTK
(python3-vtk9) to read the meshes back when it is installed."""
import csv
import json
import os
import shutil
import subprocess
from cli_support import TempDirTest, main, png_size, run

try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError:
    vtkXMLPolyDataReader = None





def load_json(path):
    with open(path) as f:
        return json.load(f)


def write_field_case(path, n):
    """A 2D two-material case (a vertical band) with a temperature field linear in x and y, as
    a legacy VTK file: trilinear interpolation reproduces a linear field exactly inside the
    hull of the cell centres."""
    h = 1.0 / n
    band = (0.3, 0.55)
    cells = [(i, j) for j in range(n) for i in range(n)]
    inside = [max(0.0, min(band[1], (i + 1) * h) - max(band[0], i * h)) / h for i, _ in cells]
    temperature = [2 * (i + 0.5) * h + 3 * (j + 0.5) * h for i, j in cells]
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\nband with a field\nASCII\nDATASET STRUCTURED_POINTS\n")
        f.write(f"DIMENSIONS {n + 1} {n + 1} 1\nORIGIN 0 0 0\nSPACING {h} {h} 1\n")
        f.write(f"CELL_DATA {n * n}\n")
        for name, values in (("vf_outside", [1 - v for v in inside]), ("vf_band", inside),
                             ("temperature", temperature)):
            f.write(f"SCALARS {name} double 1\nLOOKUP_TABLE default\n")
            f.write("\n".join(repr(v) for v in values) + "\n")


class Temp(TempDirTest):
    def generate(self, case, *extra):
        out = self.path(case + ".vti")
        r = run("generate", case, "-o", out, *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        return out

    def assert_usage_error(self, r, *words):
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        for w in words:
            self.assertIn(w, r.stderr)

    def assert_no_outputs(self, *names):
        for name in names:
            self.assertFalse(os.path.exists(self.path(name)), name)


class Reconstruct(Temp):
    def test_junction_report_trace_and_picture(self):
        case = self.generate("junction")
        r = run("reconstruct", case, "-o", self.path("j.vtp"), "--report", self.path("j.json"),
                "--trace", self.path("j.csv"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stderr, "")  # no progress bar when stderr is not a terminal
        report = load_json(self.path("j.json"))
        for key in ("e_mixed", "e_max", "e_all", "partition_defect", "open_edges", "iterations",
                    "mean_normal_angle", "seed_mean_normal_angle", "parameters", "seconds"):
            self.assertIn(key, report)
        self.assertEqual(report["strategy"], "explicit")
        self.assertLess(report["e_mixed"], 1e-4)  # the 0.01%
        self.assertLess(report["e_all"], report["e_mixed"])
        self.assertEqual(report["open_edges"], 0)
        self.assertLess(report["partition_defect"], 1e-9)
        self.assertLess(report["mean_normal_angle"], 0.25 * report["seed_mean_normal_angle"])
        for key in ("alpha", "beta", "tau", "tolerance", "max_sweeps", "random_seed", "D"):
            self.assertIn(key, report["parameters"])
        with open(self.path("j.csv")) as f:
            rows = list(csv.reader(f))
        self.assertEqual(rows[0], ["sweep", "estimated_error"])
        self.assertGreater(len(rows), 2)
        # The metric re-scores the written mesh to the report's numbers.
        s = run("score", case, self.path("j.vtp"), "--json")
        self.assertEqual(s.returncode, 0, s.stderr)
        self.assertAlmostEqual(json.loads(s.stdout)["e_mixed"], report["e_mixed"], delta=1e-15)

        r = run("reconstruct", case, "-o", self.path("j.png"))
        self.assertEqual(r.returncode, 0, r.stderr)
        width, height = png_size(self.path("j.png"))
        self.assertGreater(width, 100)
        self.assertGreater(height, 100)

    def test_same_seed_same_mesh(self):
        case = self.generate("letter-a")
        for name in ("a.vtk", "b.vtk"):
            r = run("reconstruct", case, "-o", self.path(name), "--seed", 7)
            self.assertEqual(r.returncode, 0, r.stderr)
        with open(self.path("a.vtk"), "rb") as a, open(self.path("b.vtk"), "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_every_mesh_format_scores_alike(self):
        case = self.generate("junction")
        errors = []
        for ext in ("vtk", "vtp", "ply", "obj"):
            out = self.path("j." + ext)
            r = run("reconstruct", case, "-o", out, "--max-sweeps", 20)
            self.assertEqual(r.returncode, 0, r.stderr)
            s = run("score", case, out, "--json")
            self.assertEqual(s.returncode, 0, s.stderr)
            errors.append(json.loads(s.stdout)["e_mixed"])
        self.assertTrue(all(abs(e - errors[0]) < 1e-15 for e in errors), errors)

    def test_levelset_saves_one_grid_per_material(self):
        case = self.generate("junction")
        r = run("reconstruct", case, "--strategy", "levelset", "-o", self.path("l.vtp"),
                "--report", self.path("l.json"), "--save-levelsets", self.path("l.vdb"))
        self.assertEqual(r.returncode, 0, r.stderr)
        report = load_json(self.path("l.json"))
        self.assertEqual(report["strategy"], "levelset")
        self.assertEqual(report["open_edges"], 0)
        self.assertLess(report["partition_defect"], 1e-9)
        self.assertLess(report["e_mixed"], 0.01)
        with open(self.path("l.vdb"), "rb") as f:
            self.assertEqual(f.read(4), b"\x20\x42\x44\x56")  # OpenVDB's magic number
        vdb_print = shutil.which("vdb_print")
        if vdb_print:
            listing = subprocess.run([vdb_print, self.path("l.vdb")], capture_output=True, text=True)
            self.assertEqual(listing.returncode, 0, listing.stderr)
            names = [line.split()[0] for line in listing.stdout.splitlines() if line.strip()]
            self.assertEqual(names, ["outside", "first", "second", "both"])

    def test_fields_become_point_data(self):
        if vtkXMLPolyDataReader is None:
            self.skipTest("python3-vtk9 is not installed")
        case = self.path("band.vtk")
        n = 10
        write_field_case(case, n)
        r = run("reconstruct", case, "-o", self.path("band.vtp"), "--fields", "temperature")
        self.assertEqual(r.returncode, 0, r.stderr)
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(self.path("band.vtp"))
        reader.Update()
        mesh = reader.GetOutput()
        values = mesh.GetPointData().GetArray("temperature")
        self.assertIsNotNone(values)
        self.assertIsNotNone(mesh.GetCellData().GetArray("cell_error"))
        lo, hi = 0.5 / n, 1 - 0.5 / n
        for p in range(mesh.GetNumberOfPoints()):
            x, y, _ = mesh.GetPoint(p)
            expected = 2 * min(max(x, lo), hi) + 3 * min(max(y, lo), hi)
            self.assertAlmostEqual(values.GetValue(p), expected, delta=1e-12)

    def split_and_score_back(self, case, materials, *extra):
        regions = self.path("regions-" + case)
        fractions = self.generate(case, *extra)
        r = run("reconstruct", fractions, "-o", self.path(case + ".vtp"), "--report",
                self.path(case + ".json"), "--split-regions", regions)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(regions)), sorted(m + ".ply" for m in materials))
        report = load_json(self.path(case + ".json"))
        args = [f"--region={m}={os.path.join(regions, m + '.ply')}" for m in materials]
        s = run("score", fractions, *args, "--json")
        self.assertEqual(s.returncode, 0, s.stderr)
        back = json.loads(s.stdout)
        for key in ("e_mixed", "e_max", "e_all"):
            self.assertAlmostEqual(back[key], report[key], delta=1e-13)
        self.assertEqual(back["open_edges"], 0)

    def test_split_regions_score_back_to_the_same_numbers(self):
        self.split_and_score_back("sphere-box", ["empty", "box", "sphere"], "--res", 10)

    def test_split_regions_where_thin_parts_pinch(self):
        # The swirler's blades meet the other burner parts along edges only, and the evolution
        # folds faces about some of those edges: every region must still split closed.
        self.split_and_score_back("swirler", ["gas", "burner"], "--res", 16)

    def test_usage_errors_write_nothing(self):
        case = self.generate("junction")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("a.vtp"), "--save-levelsets",
                                    self.path("a.vdb")), "--save-levelsets", "levelset")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("b.vtp"), "--fields", "pressure"),
                                "pressure")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("c.vtp"), "--split-regions",
                                    self.path("regions")), "2D")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("d.stl")), ".stl")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("e.vtp"), "--strategy", "magic"),
                                "magic", "explicit", "levelset")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("f.vtp"), "--spacing", 0.1),
                                "--spacing")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("g.vtp"), "--report",
                                    self.path("missing/g.json")), "missing")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("h.vtp"), "--trace",
                                    self.path("missing/h.csv")), "missing")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("i.vtp"), "--strategy", "levelset",
                                    "--save-levelsets", self.path("i.vti")), ".vdb")
        self.assert_usage_error(run("reconstruct", case, "-o", self.path("j")), "extension")
        self.assert_no_outputs("a.vtp", "a.vdb", "b.vtp", "c.vtp", "regions", "d.stl", "e.vtp", "f.vtp",
                               "g.vtp", "h.vtp", "i.vtp", "i.vti", "j")

    def test_bad_input_exit_1_without_output(self):
        bad = self.path("bad.vtk")
        write_field_case(bad, 4)
        with open(bad) as f:
            text = f.read()
        text = text.replace("vf_band double 1\nLOOKUP_TABLE default\n0.0",
                                        "vf_band double 1\nLOOKUP_TABLE default\n-0.5")
        with open(bad, "w") as f:
            f.write(text)
        r = run("reconstruct", bad, "-o", self.path("bad.vtp"), "--report", self.path("bad.json"))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("bad.vtk", r.stderr)
        self.assert_no_outputs("bad.vtp", "bad.json")


class Compare(Temp):
    def test_explicit_against_levelset_from_one_seed(self):
        case = self.generate("junction")
        r = run("compare", case, "--strategies", "explicit,levelset", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        table = json.loads(r.stdout)
        rows = {s["name"]: s for s in table["strategies"]}
        self.assertEqual(sorted(rows), ["explicit", "levelset"])
        for name, row in rows.items():
            for key in ("e_mixed", "e_max", "e_all", "partition_defect", "open_edges", "faces",
                        "mean_normal_angle", "seconds"):
                self.assertIn(key, row, name)
            self.assertEqual(row["open_edges"], 0, name)
            self.assertEqual([m["components"] for m in row["materials"]], [1, 1, 1, 1], name)
        # The table's numbers are the metric's: each method's mesh re-scored gives them back.
        for name in rows:
            out = self.path(name + ".vtp")
            self.assertEqual(run("reconstruct", case, "--strategy", name, "-o", out).returncode, 0)
            s = json.loads(run("score", case, out, "--json").stdout)
            self.assertAlmostEqual(s["e_mixed"], rows[name]["e_mixed"], delta=1e-15, msg=name)
        text = run("compare", case, "--strategies", "explicit,levelset")
        self.assertEqual(text.returncode, 0, text.stderr)
        self.assertIn("explicit", text.stdout)
        self.assertIn("levelset", text.stdout)


if __name__ == "__main__":
    main(verbosity=2)
