#!/usr/bin/python3
"""End-to-end tests of the memory budget of the mesh readers (meshio): a .vtp whose zlib data
decompress to gigabytes, files declaring 2^28 faces, and files whose declared counts need more
than a small --max-memory, each refused quickly and small with one line naming the estimate and
the limit, by every command that reads a mesh; and small meshes still read within a small limit.

Run by ctest with the path of the vamir executable as the first argument."""
import os
import struct
import subprocess
import time
import unittest
import zlib
from cli_support import TempDirTest, main, run
import cli_support

# The refusals must be fast and small; the bounds leave room for a loaded machine.
MAX_SECONDS = 5.0
MAX_RSS_KB = cli_support.REFUSAL_MAX_RSS_KB
FACES_2_28 = 1 << 28


def measured(*args):
    """Runs vamir; returns (returncode, stderr, seconds, peak RSS in kB of that process alone)."""
    start = time.monotonic()
    with open(os.devnull, "wb") as null:
        p = subprocess.Popen([cli_support.executable, *map(str, args)], stdout=null,
                             stderr=subprocess.PIPE)
        try:
            _, status, usage = os.wait4(p.pid, 0)
        finally:
            stderr = p.stderr.read().decode("utf-8", "replace")
            p.stderr.close()
    p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, stderr, time.monotonic() - start, usage.ru_maxrss


def zlib_blocks(total, block=1 << 20):
    """VTK's vtkZLibDataCompressor layout (UInt64 header) of `total` zero bytes: every full block
    is the same zlib stream, so gigabytes take a few megabytes."""
    blocks = (total + block - 1) // block
    last = total - (blocks - 1) * block
    full = zlib.compress(b"\0" * block, 9)
    end = zlib.compress(b"\0" * last, 9)
    header = struct.pack("<QQQ", blocks, block, 0 if last == block else last)
    header += struct.pack("<Q", len(full)) * (blocks - 1) + struct.pack("<Q", len(end))
    return header + full * (blocks - 1) + end


def vtp(piece_attributes, points_array, field_data=b"", appended=b""):
    return (b'<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" '
            b'byte_order="LittleEndian" header_type="UInt64" '
            b'compressor="vtkZLibDataCompressor">\n<PolyData>\n' + field_data +
            b"<Piece " + piece_attributes + b">\n<Points>\n" + points_array +
            b"</Points>\n</Piece>\n</PolyData>\n"
            b'<AppendedData encoding="raw">\n_' + appended + b"\n</AppendedData>\n</VTKFile>\n")


def zlib_points_vtp(points):
    """A .vtp of `points` zero points, compressed, and no cells."""
    return vtp(b'NumberOfPoints="%d"' % points,
               b'<DataArray type="Float64" NumberOfComponents="3" format="appended" '
               b'offset="0"/>\n', appended=zlib_blocks(24 * points))


def zlib_names_vtp(size):
    """A one-triangle .vtp whose material_names decompress to `size` bytes."""
    names = (b'<FieldData>\n<Array type="String" Name="material_names" NumberOfTuples="2" '
             b'format="appended" offset="0"/>\n</FieldData>\n')
    return vtp(b'NumberOfPoints="0"', b"", field_data=names, appended=zlib_blocks(size))


def ply_header(vertices, faces):
    return (b"ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\n"
            b"property float y\nproperty float z\nelement face %d\n"
            b"property list uchar int vertex_indices\nend_header\n" % (vertices, faces))


def vtk_header(cells):
    return (b"# vtk DataFile Version 4.2\nbig\nBINARY\nDATASET POLYDATA\nPOINTS 0 double\n"
            b"POLYGONS %d %d\n" % (cells, 4 * cells))


class MeshBudget(TempDirTest):
    def write(self, name, head, size=None):
        """`head`, then zeros up to `size` bytes: a sparse file where the file system allows."""
        path = self.path(name)
        with open(path, "wb") as f:
            f.write(head)
            if size is not None:
                f.truncate(size)
        if os.stat(path).st_blocks * 512 > 64 << 20:
            self.skipTest("the file system does not hold sparse files")
        return path

    def refused(self, path, *args):
        code, stderr, seconds, rss_kb = measured(*args)
        self.assertEqual(code, 1, stderr)
        lines = stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, stderr)
        line = lines[0]
        self.assertIn(path + ": ", line)
        self.assertIn("estimated peak memory", line)
        self.assertIn("(--max-memory)", line)
        self.assertLess(seconds, MAX_SECONDS, line)
        self.assertLess(rss_kb, MAX_RSS_KB, line)
        return line

    def fractions(self):
        """A 3D problem whose materials include shell1 (regions and truths are 3D here)."""
        path = self.path("s.vti")
        if not os.path.exists(path):
            self.assertEqual(run("generate", "spheres", "--res", "6", "-o", path).returncode, 0)
        return path

    def every_reader(self, path, limit):
        """Every command that reads a mesh, given `path`; returns the stderr lines."""
        fractions = self.fractions()
        out = self.path("out.vti")
        lines = [
            self.refused(path, "stats", path, "--max-memory", limit),
            self.refused(path, "score", fractions, path, "--max-memory", limit),
            self.refused(path, "score", fractions, "--region", "shell1=" + path, "--max-memory",
                         limit),
            self.refused(path, "render", path, "-o", self.path("p.png"), "--max-memory", limit),
            self.refused(path, "generate", "mesh", "--from", path, "-o", out, "--max-memory",
                         limit),
        ]
        self.assertFalse(os.path.exists(out))
        return lines

    def test_zlib_points_decompressing_to_6_gib(self):
        path = self.write("zlib.vtp", zlib_points_vtp(FACES_2_28))
        self.assertLess(os.path.getsize(path), 11 << 20)
        for line in self.every_reader(path, "1G"):
            self.assertIn("declaring 268435456 points", line)
            self.assertIn("above the limit of 1.0 GiB", line)

    def test_zlib_header_declaring_4_gib_of_names(self):
        path = self.write("names.vtp", zlib_names_vtp(4 << 30))
        self.assertLess(os.path.getsize(path), 11 << 20)
        line = self.refused(path, "stats", path, "--max-memory", "1G")
        self.assertIn("decompressing 4294967296 bytes of material_names", line)

    def test_files_of_2_28_faces_refused_before_reading(self):
        files = {
            "big.stl": (b"\0" * 80 + struct.pack("<I", FACES_2_28), 84 + 50 * FACES_2_28),
            "big.ply": (ply_header(0, FACES_2_28), len(ply_header(0, FACES_2_28)) +
                        13 * FACES_2_28),
            "big.vtk": (vtk_header(FACES_2_28), len(vtk_header(FACES_2_28)) + 16 * FACES_2_28),
        }
        for name, (head, size) in files.items():
            with self.subTest(name=name):
                path = self.write(name, head, size)
                line = self.refused(path, "score", self.fractions(), "--region", "shell1=" + path,
                                    "--max-memory", "1G")
                self.assertIn("the file's %d bytes" % size, line)
                if name != "big.stl":  # STL holds no materials: not a reconstruction
                    self.refused(path, "stats", path, "--max-memory", "1G")
                os.remove(path)

    def test_declared_counts_above_the_limit(self):
        # Files of 8 to 17 MB that hold what they declare, within a 64 MiB limit by their size,
        # refused by what reading their items would hold.
        n = 1 << 20
        files = {
            "many.stl": (b"\0" * 80 + struct.pack("<I", n // 4), 84 + 50 * (n // 4),
                         "declaring 262144 triangles"),
            "many.ply": (ply_header(0, n), len(ply_header(0, n)) + 13 * n,
                         "declaring 1048576 'face' elements"),
            "many.vtk": (vtk_header(n), len(vtk_header(n)) + 16 * n, "declaring 1048576 POLYGONS"),
            # Charged a chunk of 65536 vertices at a time: 8 MiB + 8 x 7.5 MiB exceeds 64 MiB.
            "many.obj": (b"v 0 0 0\n" * n, None, "reading 524288 vertices"),
        }
        for name, (head, size, named) in files.items():
            with self.subTest(name=name):
                path = self.write(name, head, size)
                self.assertLess(os.path.getsize(path), 64 << 20)
                line = self.refused(path, "generate", "mesh", "--from", path, "-o",
                                    self.path("m.vti"), "--max-memory", "64M")
                self.assertIn(named, line)
                self.assertIn("above the limit of 64.0 MiB", line)

    def test_truth_surface_over_the_limit(self):
        fractions = self.fractions()
        mesh = self.path("o.vtp")
        self.assertEqual(run("reconstruct", fractions, "-o", mesh).returncode, 0)
        path = self.write("zlib.vtp", zlib_points_vtp(FACES_2_28))
        for command in (("score", fractions, mesh), ("reconstruct", fractions, "-o", mesh),
                        ("compare", fractions)):
            with self.subTest(command=command[0]):
                self.refused(path, *command, "--truth", "shell1=" + path, "--max-memory", "1G")

    def test_small_meshes_within_a_small_limit(self):
        fractions = self.fractions()
        for name in ("o.vtp", "o.vtk", "o.ply", "o.obj"):
            with self.subTest(name=name):
                mesh = self.path(name)
                r = run("reconstruct", fractions, "-o", mesh)
                self.assertEqual(r.returncode, 0, r.stderr)
                for args in (("stats", mesh), ("score", fractions, mesh)):
                    r = run(*args, "--max-memory", "16M")
                    self.assertEqual(r.returncode, 0, r.stderr)
                r = run("stats", mesh, "--max-memory", "4K")
                self.assertEqual(r.returncode, 1, r.stderr)
                self.assertIn("above the limit of 4.0 KiB (--max-memory)", r.stderr)


if __name__ == "__main__":
    main()
