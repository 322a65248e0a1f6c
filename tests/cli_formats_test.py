#!/usr/bin/python3
"""End-to-end tests of the input formats (.npy, .vdb beside VTK), `vamir stats`, `vamir render`
and `vamir plot`: outputs, exit codes and one-line errors.

Run by ctest with the path of the vamir executable as the first argument. Uses Debian's numpy
(python3-numpy) to write and read .npy files as numpy does, when it is installed."""
import json
import os
import unittest
from cli_support import TempDirTest, main, png_size, run

try:
    import numpy
except ImportError:
    numpy = None

FORMATS = ("vtk", "vti", "vtr", "npy", "vdb")
SPACING = repr(1 / 12)




def geometry(path):
    """The --spacing a .npy file of the unit cube at 12 cells per axis needs."""
    return ["--spacing", SPACING] if path.endswith(".npy") else []


def info(path):
    r = run("info", path, "--json", *geometry(path))
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


class Temp(TempDirTest):
    def leftovers(self):
        return sorted(n for n in os.listdir(self.dir) if ".vamir-" in n or ".tmp" in n)


class Inputs(Temp):
    def generate_all(self, case="spheres", res=12):
        paths = {}
        for ext in FORMATS:
            paths[ext] = self.path(f"{case}.{ext}")
            r = run("generate", case, "--res", res, "-o", paths[ext])
            self.assertEqual(r.returncode, 0, r.stderr)
        return paths

    def test_every_format_reads_the_same_case(self):
        paths = self.generate_all()
        reference = info(paths["vtk"])
        for ext in FORMATS:
            with self.subTest(ext):
                j = info(paths[ext])
                self.assertEqual(j["cells"], [12, 12, 12])
                self.assertEqual(j["mixed_cells"], reference["mixed_cells"])
                for a, b in zip(j["bounds"], reference["bounds"]):
                    for x, y in zip(a, b):
                        self.assertAlmostEqual(x, y, delta=1e-15)
                for m, ref in zip(j["materials"], reference["materials"]):
                    # .vdb holds float32 fog values; the others hold the doubles exactly.
                    tolerance = 1e-7 * ref["volume"] + 1e-12 if ext == "vdb" else 1e-13 * ref["volume"]
                    self.assertAlmostEqual(m["volume"], ref["volume"], delta=tolerance)
                names = [m["name"] for m in j["materials"]]
                if ext == "npy":
                    self.assertEqual(names, [f"material_{i}" for i in range(6)])
                else:
                    self.assertEqual(names, [m["name"] for m in reference["materials"]])

    def test_npy_geometry_note_and_options(self):
        npy = self.path("junction.npy")
        r = run("generate", "junction", "--res", 8, "-o", npy)
        self.assertEqual(r.returncode, 0)
        self.assertIn("--spacing 0.125 --origin 0", r.stderr)
        j = json.loads(run("info", npy, "--json", "--spacing", "0.125", "--origin", "-1,2").stdout)
        self.assertEqual(j["dimension"], 2)
        self.assertEqual(j["bounds"], [[-1, 2, 0], [0, 3, 1]])
        self.assertEqual(run("info", npy, "--spacing", "0,1").returncode, 2)
        self.assertEqual(run("info", npy, "--spacing", "a").returncode, 2)
        vti = self.path("junction.vti")
        run("generate", "junction", "--res", 8, "-o", vti)
        r = run("info", vti, "--spacing", "0.5")
        self.assertEqual(r.returncode, 2)
        self.assertIn(".npy inputs only", r.stderr)
        self.assertEqual(run("generate", "junction", "-o", self.path("x.npy"), "--format", "vtk_ascii").returncode, 2)

    @unittest.skipIf(numpy is None, "python3-numpy is not installed")
    def test_numpy_reads_ours_and_we_read_numpys(self):
        paths = self.generate_all()
        ours = numpy.load(paths["npy"])
        self.assertEqual(ours.shape, (6, 12, 12, 12))
        self.assertEqual(ours.dtype, numpy.dtype("<f8"))
        self.assertTrue(numpy.allclose(ours.sum(axis=0), 1, atol=1e-12))
        reference = info(paths["vti"])
        for name, array in (("f4.npy", ours.astype("<f4")), ("big.npy", ours.astype(">f8")),
                            ("fortran.npy", numpy.asfortranarray(ours))):
            with self.subTest(name):
                numpy.save(self.path(name), array)
                j = info(self.path(name))
                for m, ref in zip(j["materials"], reference["materials"]):
                    tolerance = 1e-6 * ref["volume"] if name == "f4.npy" else 1e-13 * ref["volume"]
                    self.assertAlmostEqual(m["volume"], ref["volume"], delta=tolerance)
        numpy.save(self.path("ints.npy"), (ours * 100).astype("<i4"))
        r = run("info", self.path("ints.npy"))
        self.expect_input_error(r, self.path("ints.npy"))
        self.assertIn("float32 and float64", r.stderr)

    def test_truncated_and_malformed_files_of_every_format(self):
        paths = self.generate_all("bubble", 8)
        for ext, path in paths.items():
            with open(path, "rb") as f:
                data = f.read()
            for what, content in (("cut", data[: len(data) // 2]), ("header", data[:40]),
                                  ("garbage", b"\x00garbage\xff" * 20)):
                with self.subTest(f"{ext} {what}"):
                    bad = self.path(f"{what}.{ext}")
                    with open(bad, "wb") as f:
                        f.write(content)
                    picture = self.path(f"{what}_{ext}.png")
                    r = run("render", bad, "-o", picture, *geometry(bad))
                    self.expect_input_error(r, bad)
                    self.assertFalse(os.path.exists(picture))
                    self.expect_input_error(run("info", bad, *geometry(bad)), bad)
        self.assertEqual(self.leftovers(), [])


class Stats(Temp):
    def test_stats_agree_with_the_metric(self):
        fractions = self.path("spheres.vti")
        mesh = self.path("seed.vtp")
        run("generate", "spheres", "--res", 8, "-o", fractions)
        self.assertEqual(run("seed", fractions, "-o", mesh).returncode, 0)
        r = run("stats", mesh, "--json", "--bins", 5)
        self.assertEqual(r.returncode, 0, r.stderr)
        stats = json.loads(r.stdout)
        score = json.loads(run("score", fractions, mesh, "--json").stdout)
        self.assertEqual(stats["dimension"], 3)
        for m, s in zip(stats["materials"], score["materials"]):
            self.assertEqual(m["name"], s["name"])
            self.assertAlmostEqual(m["volume"], s["reconstructed_volume"], delta=1e-12)
            self.assertEqual(m["open_sides"], 0)
        pairs = {tuple(p["names"]): p for p in stats["interfaces"]}
        self.assertIn(("empty", "shell5"), pairs)
        self.assertGreaterEqual(pairs[("empty", "shell5")]["components"], 1)
        self.assertEqual(len(pairs[("empty", "shell5")]["mean_curvature"]["histogram"]["counts"]), 5)
        for key in ("min_angle_degrees", "aspect_ratio", "edge_length", "valence"):
            self.assertIn(key, stats["quality"])
        text = run("stats", mesh)
        self.assertEqual(text.returncode, 0)
        self.assertIn("empty | shell5", text.stdout)

    def test_bad_meshes(self):
        self.expect_input_error(run("stats", self.path("missing.vtp")), self.path("missing.vtp"))
        self.assertEqual(run("stats", self.path("x.stl")).returncode, 2)


class Pictures(Temp):
    def test_two_and_three_dimensional_pictures_and_plots(self):
        junction, mesh = self.path("junction.vti"), self.path("junction.vtp")
        trace = self.path("trace.csv")
        run("generate", "junction", "--res", 10, "-o", junction)
        r = run("reconstruct", junction, "-o", mesh, "--trace", trace, "--max-sweeps", 30)
        self.assertEqual(r.returncode, 0, r.stderr)
        for name, args in (("j.png", [mesh, "--fractions", junction]),
                           ("j_error.png", [mesh, "--fractions", junction, "--color", "error"]),
                           ("j_alone.png", [mesh]),
                           ("j_fractions.png", [junction])):
            with self.subTest(name):
                r = run("render", *args, "-o", self.path(name))
                self.assertEqual(r.returncode, 0, r.stderr)
                width, height = png_size(self.path(name))
                self.assertEqual(width, height)
        self.assertEqual(png_size(self.path("j.png")), (240, 240))
        # One scale for pictures compared side by side: a scale far above the largest error
        # draws every cell nearer blue, so the picture changes, and the scale is printed.
        r = run("render", mesh, "--fractions", junction, "--color", "error", "--error-scale", 50,
                "-o", self.path("j_scaled.png"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("red 50% (--error-scale)", r.stdout)
        with open(self.path("j_scaled.png"), "rb") as a, open(self.path("j_error.png"), "rb") as b:
            self.assertNotEqual(a.read(), b.read())
        self.assertEqual(run("render", mesh, "--fractions", junction, "--color", "error",
                             "--error-scale", 0, "-o", self.path("x.png")).returncode, 2)
        self.assertEqual(run("render", mesh, "--color", "error", "-o", self.path("x.png")).returncode, 2)
        self.assertEqual(run("render", mesh, "-o", self.path("x.jpg")).returncode, 2)

        spheres, seed = self.path("spheres.vti"), self.path("seed.vtp")
        run("generate", "spheres", "--res", 8, "-o", spheres)
        run("seed", spheres, "-o", seed)
        r = run("render", seed, "-o", self.path("s.png"), "--width", 300, "--height", 200, "--cutaway")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(png_size(self.path("s.png")), (300, 200))
        r = run("render", seed, "-o", self.path("s_error.png"), "--color", "error", "--fractions", spheres)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(run("render", seed, "-o", self.path("x.png"), "--color", "error").returncode, 2)

        r = run("plot", trace, "-o", self.path("trace.png"), "--title", "junction")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(png_size(self.path("trace.png")), (900, 560))
        with open(self.path("bad.csv"), "w") as f:
            f.write("sweep,error\n1,x\n")
        self.expect_input_error(run("plot", self.path("bad.csv"), "-o", self.path("bad.png")), self.path("bad.csv"))
        self.assertFalse(os.path.exists(self.path("bad.png")))
        self.assertEqual(self.leftovers(), [])


if __name__ == "__main__":
    main()
