#!/usr/bin/python3
"""End-to-end tests of the distance to the truth (`--truth` in score, compare and reconstruct's
report), of the bundled meshes (data/meshes), of generate mesh's --grid and of binary STL input.

Run by ctest with the path of the vamir executable as the first argument."""
import json
import os
import struct
from cli_support import TempDirTest, main, run

MESHES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "meshes")

# The cube [0.5, 1.5]^3: corner v has x, y, z bits 0, 1, 2; each side two outward triangles.
CORNERS = [(0.5 + (v & 1), 0.5 + (v >> 1 & 1), 0.5 + (v >> 2 & 1)) for v in range(8)]
QUADS = [(0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6)]
TRIANGLES = [t for q in QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


def write_binary_stl(path, points, triangles):
    with open(path, "wb") as f:
        f.write(b"binary STL written by the test".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            f.write(struct.pack("<3f", 0, 0, 0))
            for v in t:
                f.write(struct.pack("<3f", *points[v]))
            f.write(b"\0\0")


def read_off(path):
    with open(path) as f:
        words = f.read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    faces, at = [], 4 + 3 * nv
    for _ in range(nf):
        k = int(words[at])
        faces.append(tuple(int(w) for w in words[at + 1:at + 1 + k]))
        at += 1 + k
    return nv, faces


class BundledMeshes(TempDirTest):
    def test_cow_is_genus_0_and_eight_genus_2_and_both_closed(self):
        for name, genus in (("cow", 0), ("eight", 2)):
            path = os.path.join(MESHES, name + ".off")
            self.assertLess(os.path.getsize(path), 300_000)
            nv, faces = read_off(path)
            edges = {tuple(sorted((f[k], f[(k + 1) % 3]))) for f in faces for k in range(3)}
            self.assertEqual(nv - len(edges) + len(faces), 2 - 2 * genus, name)
            # vamir's reader refuses open or misoriented surfaces (cli_generate_mesh_test.py).
            r = run("generate", "mesh", "--from", path, "--res", 8, "-o", self.path(name + ".vtk"))
            self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(MESHES, "README.md")) as f:
            provenance = f.read()
        for word in ("libcgal-demo", "5.5.1-2", "CC0", "cow.off", "eight.off"):
            self.assertIn(word, provenance)


class Truth(TempDirTest):
    def generate_eight(self, res=16):
        mesh = os.path.join(MESHES, "eight.off")
        r = run("generate", "mesh", "--from", mesh, "--res", res, "-o", self.path("eight.vti"))
        self.assertEqual(r.returncode, 0, r.stderr)
        return mesh

    def test_reconstruct_report_score_and_compare_agree_on_the_distance(self):
        mesh = self.generate_eight()
        r = run("reconstruct", self.path("eight.vti"), "--strategy", "plic", "-o",
                self.path("plic.vtp"), "--report", self.path("report.json"), "--truth", mesh)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("distance to the truth", r.stdout)
        with open(self.path("report.json")) as f:
            truth = json.load(f)["truth"]
        self.assertEqual(len(truth["pairs"]), 1)
        pair = truth["pairs"][0]
        self.assertEqual(pair["materials"], ["background", "eight"])
        self.assertTrue(pair["matched"])
        two = pair["two_sided"]
        self.assertGreater(two["mean"], 0)
        self.assertLessEqual(two["mean"], two["p95"])
        self.assertLessEqual(two["p95"], two["max"])
        self.assertEqual(two["max"], max(pair["to_truth"]["max"], pair["from_truth"]["max"]))
        self.assertAlmostEqual(two["max_cells"] * truth["cell_width"], two["max"], delta=1e-15)
        self.assertLess(two["mean_cells"], 0.1)  # PLIC's planes lie within its cells
        r = run("score", self.path("eight.vti"), self.path("plic.vtp"), "--truth",
                "eight=" + mesh, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(r.stdout)["truth"], truth)
        r = run("compare", self.path("eight.vti"), "--strategies", "plic,discrete", "--truth", mesh,
                "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = {row["name"]: row for row in json.loads(r.stdout)["strategies"]}
        self.assertEqual(rows["plic"]["truth"], truth)
        # The discrete baseline's blocky subcell faces lie farther from the surface than PLIC's.
        self.assertGreater(rows["discrete"]["truth"]["all"]["two_sided"]["mean"], two["mean"])
        r = run("compare", self.path("eight.vti"), "--strategies", "plic", "--truth", mesh)
        self.assertIn("distance to the truth, all pairs, two-sided (cell widths)", r.stdout)

    def test_case_model_truth(self):
        r = run("generate", "spheres", "--res", 12, "-o", self.path("spheres.vti"))
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run("reconstruct", self.path("spheres.vti"), "--strategy", "plic", "-o",
                self.path("plic.vtp"))
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run("score", self.path("spheres.vti"), self.path("plic.vtp"), "--truth", "case:spheres",
                "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        truth = json.loads(r.stdout)["truth"]
        matched = [p["materials"] for p in truth["pairs"] if p["matched"]]
        self.assertIn(["empty", "shell5"], matched)
        self.assertIn(["shell1", "shell2"], matched)
        self.assertEqual(len(matched), 5)

    def test_nested_solids_truth_follows_the_later_wins_partition(self):
        outer = [(2 * x - 1, 2 * y - 1, 2 * z - 1) for x, y, z in CORNERS]
        write_binary_stl(self.path("outer.stl"), outer, TRIANGLES)
        write_binary_stl(self.path("inner.stl"), CORNERS, TRIANGLES)
        r = run("generate", "mesh", "--from", self.path("outer.stl"), "--from",
                self.path("inner.stl"), "--res", 10, "-o", self.path("nested.vti"))
        self.assertEqual(r.returncode, 0, r.stderr)
        info = json.loads(run("info", self.path("nested.vti"), "--json").stdout)
        volumes = {m["name"]: m["volume"] for m in info["materials"]}
        self.assertAlmostEqual(volumes["outer"], 8 - 1, delta=1e-12)
        self.assertAlmostEqual(volumes["inner"], 1, delta=1e-12)
        r = run("reconstruct", self.path("nested.vti"), "--strategy", "plic", "-o",
                self.path("plic.vtp"))
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run("score", self.path("nested.vti"), self.path("plic.vtp"), "--truth",
                self.path("outer.stl"), "--truth", self.path("inner.stl"), "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        pairs = {tuple(p["materials"]): p for p in json.loads(r.stdout)["truth"]["pairs"]}
        self.assertTrue(pairs[("background", "outer")]["matched"])
        self.assertTrue(pairs[("outer", "inner")]["matched"])
        self.assertAlmostEqual(pairs[("outer", "inner")]["true_area"], 6, delta=1e-12)
        # Crossing surfaces are refused with one line naming both.
        shifted = [(x + 0.5, y, z) for x, y, z in CORNERS]
        write_binary_stl(self.path("shifted.stl"), shifted, TRIANGLES)
        r = run("generate", "mesh", "--from", self.path("inner.stl"), "--from",
                self.path("shifted.stl"), "-o", self.path("x.vti"))
        self.expect_input_error(r, "inner.stl and " + self.path("shifted.stl") +
                                ": the surfaces cross or touch")
        self.assertFalse(os.path.exists(self.path("x.vti")))

    def test_refusals(self):
        mesh = self.generate_eight(8)
        r = run("reconstruct", self.path("eight.vti"), "--strategy", "plic", "-o",
                self.path("plic.vtp"))
        self.assertEqual(r.returncode, 0, r.stderr)
        args = ["score", self.path("eight.vti"), self.path("plic.vtp"), "--truth"]
        self.assertEqual(run(*args, "case:nonsense").returncode, 2)
        self.assertEqual(run(*args, "case:voronoi:x").returncode, 2)
        # Not the sites of seed 1 (two regions of other volumes): refused, naming the seed.
        self.expect_input_error(run(*args, "case:voronoi"), "seed 1")
        self.assertEqual(run(*args, "nothing=" + mesh).returncode, 2)
        self.assertEqual(run(*args, "case:spheres", "--truth", mesh).returncode, 2)
        self.expect_input_error(run(*args, "eight=" + self.path("missing.off")), "missing.off")


class GenerateMeshInputs(TempDirTest):
    def test_binary_stl_and_another_problems_grid(self):
        write_binary_stl(self.path("cube.stl"), CORNERS, TRIANGLES)
        r = run("generate", "mesh", "--from", self.path("cube.stl"), "--res", 10, "-o",
                self.path("cube.vti"))
        self.assertEqual(r.returncode, 0, r.stderr)
        info = json.loads(run("info", self.path("cube.vti"), "--json").stdout)
        self.assertAlmostEqual(info["materials"][1]["volume"], 1.0, delta=1e-12)
        r = run("generate", "spheres", "--res", 12, "-o", self.path("spheres.vti"))
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run("generate", "mesh", "--from", self.path("cube.stl"), "--grid",
                self.path("spheres.vti"), "-o", self.path("on_grid.vti"))
        self.assertEqual(r.returncode, 0, r.stderr)
        on_grid = json.loads(run("info", self.path("on_grid.vti"), "--json").stdout)
        spheres = json.loads(run("info", self.path("spheres.vti"), "--json").stdout)
        self.assertEqual(on_grid["cells"], spheres["cells"])
        # The unit cube's part inside the unit cube grid: [0.5, 1]^3.
        self.assertAlmostEqual(on_grid["materials"][1]["volume"], 0.125, delta=1e-12)
        r = run("generate", "mesh", "--from", self.path("cube.stl"), "--grid",
                self.path("spheres.vti"), "--res", 8, "-o", self.path("x.vti"))
        self.assertEqual(r.returncode, 2, r.stderr)


if __name__ == "__main__":
    main()
