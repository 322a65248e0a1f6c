#!/usr/bin/python3
"""End-to-end tests of `vamir generate mesh`: the exact fractions of closed surfaces read from
files, reconstructed, and the one-line refusals of open or misoriented surfaces.

Run by ctest with the path of the vamir executable as the first argument."""
import json
import math
import os
import struct
from cli_support import TempDirTest, main, run


# The unit cube: corner v has x, y, z bits 0, 1, 2; each side two outward triangles.
CORNERS = [(v & 1, v >> 1 & 1, v >> 2 & 1) for v in range(8)]
QUADS = [(0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6)]
TRIANGLES = [t for q in QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]




def rotated(points, axis, angle):
    """Rodrigues' rotation of `points` about the unit `axis` through the origin."""
    n = math.sqrt(sum(a * a for a in axis))
    k = [a / n for a in axis]
    c, s = math.cos(angle), math.sin(angle)
    out = []
    for p in points:
        kxp = (k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0])
        kp = sum(a * b for a, b in zip(k, p))
        out.append(tuple(p[i] * c + kxp[i] * s + k[i] * kp * (1 - c) for i in range(3)))
    return out


def write_binary_ply(path, points, triangles):
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\n"
              "property double y\nproperty double z\nelement face %d\n"
              "property list uchar int vertex_indices\nend_header\n" % (len(points), len(triangles)))
    with open(path, "wb") as f:
        f.write(header.encode())
        for p in points:
            f.write(struct.pack("<3d", *p))
        for t in triangles:
            f.write(struct.pack("<B3i", 3, *t))


class GenerateMesh(TempDirTest):
    def test_rotated_cube_from_ply_is_exact_and_reconstructs(self):
        write_binary_ply(self.path("cube.ply"), rotated(CORNERS, (1, 2, 3), 0.7), TRIANGLES)
        r = run("generate", "mesh", "--from", self.path("cube.ply"), "--res", 16, "--padding", 2,
                "-o", self.path("cube.vtk"))
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run("info", self.path("cube.vtk"), "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        info = json.loads(r.stdout)
        self.assertEqual(info["cells"][0], max(info["cells"]))
        self.assertEqual(max(info["cells"]), 16)
        names = [m["name"] for m in info["materials"]]
        self.assertEqual(names, ["background", "cube"])
        self.assertAlmostEqual(info["materials"][1]["volume"], 1.0, delta=1e-12)
        r = run("reconstruct", self.path("cube.vtk"), "-o", self.path("cube.vtp"),
                "--report", self.path("report.json"))
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(self.path("report.json")) as f:
            report = json.load(f)
        self.assertEqual(report["open_edges"], 0)
        self.assertGreater(report["mixed_cells"], 100)
        self.assertLess(report["e_mixed"], 0.05)
        cube = [m for m in report["materials"] if m["name"] == "cube"][0]
        self.assertAlmostEqual(cube["reconstructed_volume"], 1.0, delta=0.01)

    def expect_refused(self, name, triangles):
        write_binary_ply(self.path(name), CORNERS, triangles)
        r = run("generate", "mesh", "--from", self.path(name), "-o", self.path("out.vtk"))
        self.assertEqual(r.returncode, 1, r.stderr)
        lines = r.stderr.strip().split("\n")
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn(name + ": the surface is not closed and consistently oriented at the edge",
                      lines[0])
        self.assertFalse(os.path.exists(self.path("out.vtk")))

    def test_hole_and_flipped_face_are_refused(self):
        self.expect_refused("holed.ply", TRIANGLES[1:])
        flipped = list(TRIANGLES)
        flipped[5] = (flipped[5][0], flipped[5][2], flipped[5][1])
        self.expect_refused("flipped.ply", flipped)

    def test_from_is_only_for_mesh(self):
        self.assertEqual(run("generate", "mesh", "-o", self.path("a.vtk")).returncode, 2)
        write_binary_ply(self.path("cube.ply"), CORNERS, TRIANGLES)
        r = run("generate", "spheres", "--from", self.path("cube.ply"), "-o", self.path("a.vtk"))
        self.assertEqual(r.returncode, 2, r.stderr)


if __name__ == "__main__":
    main()
