#!/usr/bin/python3
"""End-to-end tests of input hygiene and the memory budget: material names that are not UTF-8 or
empty, paths that are not regular files, OBJ and OFF files without a final newline, geometry
outside the documented range, files declaring 2^28 cells refused fast and small, and absurd
option values refused with one line.

Run by ctest with the path of the vamir executable as the first argument."""
import base64
import json
import os
import struct
import subprocess
import time
import unittest
import zlib
from cli_support import TempDirTest, main, run
import cli_support

# 1024 x 1024 x 256 cells = 2^28, the largest grid limits.h accepts.
BIG = (1024, 1024, 256)
BIG_CELLS = BIG[0] * BIG[1] * BIG[2]
# The refusals must be fast and small; the bounds leave room for a loaded machine (the must-show
# figures, under a second and 200 MB, are measured with /usr/bin/time -v in the README).
MAX_SECONDS = 5.0
MAX_RSS_KB = cli_support.REFUSAL_MAX_RSS_KB

TETRAHEDRON_OBJ = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4"
TETRAHEDRON_OFF = (b"OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                   b"3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3")


def measured(*args, timeout=60):
    """Runs vamir; returns (returncode, stderr, seconds, peak RSS in kB of that process alone)."""
    start = time.monotonic()
    with open(os.devnull, "wb") as null:
        p = subprocess.Popen([cli_support.executable, *map(str, args)], stdout=null,
                             stderr=subprocess.PIPE)
        try:
            _, status, usage = os.wait4(p.pid, 0)  # before the pipe is read: small stderr
        finally:
            stderr = p.stderr.read().decode("utf-8", "replace")
            p.stderr.close()
    p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, stderr, time.monotonic() - start, usage.ru_maxrss


def legacy_header(cells, array="vf_a"):
    nx, ny, nz = cells
    return (f"# vtk DataFile Version 3.0\nbig\nBINARY\nDATASET STRUCTURED_POINTS\n"
            f"DIMENSIONS {nx + 1} {ny + 1} {nz + 1}\nORIGIN 0 0 0\nSPACING 1 1 1\n"
            f"CELL_DATA {nx * ny * nz}\nSCALARS {array} double 1\nLOOKUP_TABLE default\n").encode()


def xml_file(kind, cells, arrays, appended=None, compressor=False, coordinates=""):
    """A VTK XML ImageData ('vti') or RectilinearGrid ('vtr') of `cells` with the given
    DataArray elements (bytes) and raw appended data."""
    nx, ny, nz = cells
    extent = f"0 {nx} 0 {ny} 0 {nz}"
    dataset = "ImageData" if kind == "vti" else "RectilinearGrid"
    geometry = ' Origin="0 0 0" Spacing="1 1 1"' if kind == "vti" else ""
    head = (f'<?xml version="1.0"?>\n<VTKFile type="{dataset}" version="1.0" '
            f'byte_order="LittleEndian" header_type="UInt64"'
            + (' compressor="vtkZLibDataCompressor"' if compressor else "") + ">\n"
            f'<{dataset} WholeExtent="{extent}"{geometry}>\n<Piece Extent="{extent}">\n'
            ).encode()
    body = b"<CellData>\n" + b"".join(arrays) + b"</CellData>\n" + coordinates.encode()
    tail = f"</Piece>\n</{dataset}>\n".encode()
    if appended is not None:
        tail += b'<AppendedData encoding="raw">\n_' + appended + b"\n</AppendedData>\n"
    return head + body + tail + b"</VTKFile>\n"


def rectilinear_coordinates(cells):
    out = "<Coordinates>\n"
    for n in cells:
        out += ('<DataArray type="Float64" format="ascii">'
                + " ".join(str(i) for i in range(n + 1)) + "</DataArray>\n")
    return out + "</Coordinates>\n"


def zlib_array(name, value, tuples, block=1 << 20):
    """A vtkZLibDataCompressor array of `tuples` doubles equal to `value`: every full block is
    the same zlib stream, so 2^28 values take a few megabytes."""
    total = 8 * tuples
    blocks = (total + block - 1) // block
    last = total - (blocks - 1) * block
    full = zlib.compress(struct.pack("<d", value) * (block // 8), 9)
    end = zlib.compress(struct.pack("<d", value) * (last // 8), 9)
    header = struct.pack("<QQQ", blocks, block, 0 if last == block else last)
    header += struct.pack("<Q", len(full)) * (blocks - 1) + struct.pack("<Q", len(end))
    data = base64.b64encode(header) + base64.b64encode(full * (blocks - 1) + end)
    return (f'<DataArray type="Float64" Name="{name}" format="binary">'.encode() + data
            + b"</DataArray>\n")


def pad_to(data, size):
    return data + b"\0" * max(0, size - len(data))


class Temp(TempDirTest):
    def write(self, name, data):
        path = self.path(name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def expect_usage_error(self, r, named):
        self.assertEqual(r.returncode, 2, r.stderr)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertIn(named, lines[0])
        return lines[0]


class MaterialNames(Temp):
    """Names that are not UTF-8, or empty, refused by the readers naming the file and the array
    (they used to be read, and every JSON output then failed naming no file)."""

    def junction(self, name, *extra):
        path = self.path(name)
        r = run("generate", "junction", "-o", path, *extra)
        self.assertEqual(r.returncode, 0, r.stderr)
        return path

    def patched(self, source, old, new, name):
        with open(source, "rb") as f:
            data = f.read()
        self.assertTrue(old in data, source)
        return self.write(name, data.replace(old, new))

    def test_invalid_utf8_in_every_format_with_names(self):
        # A same-length replacement keeps every offset and length field of the files valid
        # (.vdb stores names with their lengths, without the vf_ prefix).
        for ext, fmt in (("vtk", "vtk_ascii"), ("vtk", "vtk_binary"), ("vti", "vti_raw"),
                         ("vti", "vti_base64"), ("vtr", "vtr_ascii"), ("vdb", None)):
            with self.subTest(fmt=fmt or ext):
                source = self.junction(f"j_{fmt}.{ext}", *(["--format", fmt] if fmt else []))
                bad = self.patched(source, b"first", b"\xffirst", f"bad_{fmt}.{ext}")
                for command in (["info", bad, "--json"], ["reconstruct", bad, "-o",
                                                          self.path("o.vtp")]):
                    line = self.expect_input_error(run(*command), bad)
                    self.assertIn("not valid UTF-8", line)
                    self.assertIn("material name", line)
                self.assertFalse(os.path.exists(self.path("o.vtp")))

    def test_multi_component_names(self):
        source = self.junction("m.vti", "--format", "vti_ascii", "--layout", "multi_component")
        bad = self.patched(source, b'ComponentName1="first"', b'ComponentName1="\xc0\xafirst"',
                           "bad.vti")
        line = self.expect_input_error(run("info", bad), bad)
        self.assertIn("material name of component 1 of array 0 is not valid UTF-8", line)

    def test_empty_name(self):
        # Rule 4 of fraction_io.h: every floating-point one-component array is a material named
        # after it, so an array named "" is a material without a name.
        source = self.junction("e.vti", "--format", "vti_ascii")
        with open(source, "rb") as f:
            data = f.read().replace(b'Name="vf_first"', b'Name=""').replace(b'Name="vf_',
                                                                             b'Name="')
        bad = self.write("empty.vti", data)
        line = self.expect_input_error(run("info", bad, "--json"), bad)
        self.assertIn("is empty", line)

    def test_mesh_names(self):
        problem = self.junction("j.vti")
        mesh = self.path("m.obj")
        r = run("reconstruct", problem, "--strategy", "plic", "-o", mesh)
        self.assertEqual(r.returncode, 0, r.stderr)
        bad = self.patched(mesh, b" first", b" \xffirst", "bad.obj")
        line = self.expect_input_error(run("stats", bad, "--json"), bad)
        self.assertIn("not valid UTF-8", line)


class NonRegularFiles(Temp):
    """A directory or a FIFO named like a mesh is refused at once (a FIFO used to
    block forever, a directory to fail with std::bad_alloc)."""

    def test_directory_and_fifo(self):
        os.mkdir(self.path("d.obj"))
        os.mkfifo(self.path("f.obj"))
        os.mkfifo(self.path("f.vtk"))
        os.mkfifo(self.path("f.vdb"))
        problem = self.path("j.vti")
        self.assertEqual(run("generate", "junction", "-o", problem).returncode, 0)
        for name in ("d.obj", "f.obj", "f.vtk"):
            with self.subTest(name=name):
                path = self.path(name)
                r = subprocess.run([cli_support.executable, "stats", path], capture_output=True,
                                   text=True, timeout=20)
                line = self.expect_input_error(r, path)
                self.assertIn("not a regular file", line)
                r = subprocess.run([cli_support.executable, "score", problem, path],
                                   capture_output=True, text=True, timeout=20)
                self.expect_input_error(r, path)
        for name in ("f.vtk", "f.vdb", "d.obj"):
            with self.subTest(fractions=name):
                r = subprocess.run([cli_support.executable, "info", self.path(name)],
                                   capture_output=True, text=True, timeout=20)
                self.expect_input_error(r, self.path(name))

    def test_generate_mesh_from_fifo(self):
        os.mkfifo(self.path("s.obj"))
        r = subprocess.run([cli_support.executable, "generate", "mesh", "--from",
                            self.path("s.obj"), "-o", self.path("o.vti")],
                           capture_output=True, text=True, timeout=20)
        self.expect_input_error(r, self.path("s.obj"))
        self.assertFalse(os.path.exists(self.path("o.vti")))


class FinalNewline(Temp):
    """Valid OBJ and OFF files without a final newline are read (they were refused as cut)."""

    def test_obj_and_off_without_final_newline(self):
        for name, data in (("t.obj", TETRAHEDRON_OBJ), ("t.off", TETRAHEDRON_OFF)):
            with self.subTest(name=name):
                path = self.write(name, data)
                out = self.path(name + ".vti")
                r = run("generate", "mesh", "--from", path, "--res", "8", "-o", out)
                self.assertEqual(r.returncode, 0, r.stderr)
                with_newline = self.write("n" + name, data + b"\n")
                out2 = self.path("n" + name + ".vti")
                self.assertEqual(run("generate", "mesh", "--from", with_newline, "--res", "8",
                                     "-o", out2).returncode, 0)
                # The same surface either way: the same material volumes.
                a, b = run("info", out, "--json"), run("info", out2, "--json")
                self.assertEqual(a.returncode, 0, a.stderr)
                volumes = [[m["volume"] for m in json.loads(r.stdout)["materials"]] for r in (a, b)]
                self.assertEqual(volumes[0], volumes[1])


class GeometryRange(Temp):
    """Spacings and coordinates outside the documented range refused (spacing 1e-300 gave PLIC
    an E of 72%, coordinates near 1e308 a partition defect)."""

    def legacy(self, name, spacing, origin="0 0 0"):
        text = ("# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n"
                f"DIMENSIONS 3 3 1\nORIGIN {origin}\nSPACING {spacing}\nCELL_DATA 4\n"
                "SCALARS vf_a double 1\nLOOKUP_TABLE default\n1 1 1 1\n")
        return self.write(name, text.encode())

    def test_spacing_and_origin(self):
        for name, spacing, origin in (("tiny.vtk", "1e-300 1e-300 1", "0 0 0"),
                                      ("huge.vtk", "1e200 1e200 1", "0 0 0"),
                                      ("far.vtk", "1 1 1", "1e300 0 0"),
                                      ("fine.vtk", "1e-6 1e-6 1", "1e9 0 0")):
            with self.subTest(name=name):
                path = self.legacy(name, spacing, origin)
                self.expect_input_error(run("info", path), path)
                self.expect_input_error(
                    run("reconstruct", path, "--strategy", "plic", "-o", self.path("o.vtp")),
                    path)
        ok = self.legacy("ok.vtk", "0.25 0.25 1")
        self.assertEqual(run("info", ok).returncode, 0)

    def test_rectilinear_coordinates_near_the_limit_of_doubles(self):
        coords = ("<Coordinates>\n"
                  '<DataArray type="Float64" format="ascii">-1e308 0 1e308</DataArray>\n'
                  '<DataArray type="Float64" format="ascii">0 1 2</DataArray>\n'
                  '<DataArray type="Float64" format="ascii">0</DataArray>\n</Coordinates>\n')
        arrays = [b'<DataArray type="Float64" Name="vf_a" format="ascii">1 1 1 1</DataArray>\n']
        path = self.write("r.vtr", xml_file("vtr", (2, 2, 0), arrays, coordinates=coords))
        line = self.expect_input_error(run("info", path), path)
        self.assertIn("coordinate", line)

    def test_npy_options(self):
        npy = self.path("j.npy")
        self.assertEqual(run("generate", "junction", "-o", npy).returncode, 0)
        for option, value in (("--origin", "1e308"), ("--spacing", "1e-300"),
                              ("--spacing", "1e200"), ("--spacing", "inf")):
            with self.subTest(option=option, value=value):
                self.expect_usage_error(run("info", npy, option, value), "the ")
        self.assertEqual(run("info", npy, "--spacing", "0.05").returncode, 0)


class DeclaredSizes(Temp):
    """A file of about 10 MB declaring 2^28 cells, in every
    fraction format, refused quickly with a small peak RSS and one line."""

    def files(self):
        ten_mb = 10 << 20
        nx, ny, nz = BIG
        raw = xml_file("vti", BIG, [b'<DataArray type="Float64" Name="vf_a" format="appended" '
                                    b'offset="0"/>\n'], appended=pad_to(b"", ten_mb))
        b64 = xml_file("vti", BIG, [b'<DataArray type="Float64" Name="vf_a" format="binary">'
                                    + base64.b64encode(pad_to(b"", ten_mb * 3 // 4))
                                    + b"</DataArray>\n"])
        compressed = xml_file("vti", BIG, [zlib_array("vf_a", 1.0, BIG_CELLS),
                                           zlib_array("vf_b", 0.0, BIG_CELLS)], compressor=True)
        vtr = xml_file("vtr", BIG, [b'<DataArray type="Float64" Name="vf_a" format="appended" '
                                    b'offset="0"/>\n'], appended=pad_to(b"", ten_mb),
                       coordinates=rectilinear_coordinates(BIG))
        npy_header = ("{'descr': '<f8', 'fortran_order': False, 'shape': (2, %d, %d, %d), }"
                      % (nz, ny, nx))
        npy_header += " " * ((64 - (10 + len(npy_header) + 1) % 64) % 64) + "\n"
        npy = b"\x93NUMPY\x01\x00" + struct.pack("<H", len(npy_header)) + npy_header.encode()
        return {
            "big.vtk": pad_to(legacy_header(BIG), ten_mb),
            "raw.vti": raw,
            "base64.vti": b64,
            "zlib.vti": compressed,
            "big.vtr": vtr,
            "big.npy": pad_to(npy, ten_mb),
        }

    def check_refused(self, path, *args):
        code, stderr, seconds, rss_kb = measured(*args)
        self.assertEqual(code, 1, stderr)
        lines = stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, stderr)
        self.assertIn(path, lines[0])
        self.assertLess(seconds, MAX_SECONDS, lines[0])
        self.assertLess(rss_kb, MAX_RSS_KB, lines[0])
        return lines[0]

    def test_two_to_the_28_cells_refused_fast_and_small(self):
        for name, data in self.files().items():
            with self.subTest(name=name):
                path = self.write(name, data)
                self.assertLess(os.path.getsize(path), 11 << 20)
                out = self.path("o.vtp")
                # An explicit limit, so that the test does not depend on the machine's memory; the
                # default (80% of MemAvailable) is measured in the README.
                self.check_refused(path, "reconstruct", path, "-o", out, "--max-memory", "16G")
                self.check_refused(path, "info", path, "--max-memory", "1G")
                self.check_refused(path, "seed", path, "-o", out, "--max-memory", "16G")
                self.assertFalse(os.path.exists(out))

    def test_zlib_declaration_names_the_estimate_and_the_limit(self):
        path = self.write("zlib.vti", self.files()["zlib.vti"])
        line = self.check_refused(path, "info", path, "--max-memory", "512M")
        self.assertIn("estimated peak memory", line)
        self.assertIn("512 MiB", line)
        self.assertIn("--max-memory", line)

    def test_small_file_within_a_small_limit(self):
        path = self.path("j.vti")
        self.assertEqual(run("generate", "junction", "-o", path).returncode, 0)
        self.assertEqual(run("info", path, "--max-memory", "64M").returncode, 0)
        r = run("reconstruct", path, "--max-memory", "64M", "-o", self.path("o.vtp"))
        self.assertEqual(r.returncode, 0, r.stderr)


class AbsurdOptions(Temp):
    """Option values whose cost is absurd, or which are not numbers of
    the option's kind, refused at once with one line naming the option."""

    def setUp(self):
        super().setUp()
        self.problem = self.path("s.vti")
        self.assertEqual(run("generate", "spheres", "--res", "6", "-o", self.problem).returncode,
                         0)

    def refused(self, *args, code=2, named=""):
        rc, stderr, seconds, rss_kb = measured(*args)
        self.assertEqual(rc, code, stderr)
        lines = stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, stderr)
        self.assertIn(named, lines[0])
        self.assertLess(seconds, MAX_SECONDS, lines[0])
        self.assertLess(rss_kb, MAX_RSS_KB, lines[0])
        return lines[0]

    def test_generators(self):
        out = self.path("g.vti")
        self.refused("generate", "voronoi", "--materials", "65536", "--res", "2", "-o", out,
                     named="1024")
        self.refused("generate", "letter-a", "--res", "16384", "--max-memory", "16G", "-o", out,
                     code=1,
                     named="estimated peak memory")
        self.refused("generate", "spheres", "--res", "256", "--max-memory", "100M", "-o", out,
                     code=1, named="100 MiB")
        self.assertFalse(os.path.exists(out))

    def test_reconstruct_options(self):
        out = self.path("o.vtp")
        p = self.problem
        self.refused("reconstruct", p, "-o", out, "--D", "64", named="--D")
        self.refused("reconstruct", p, "-o", out, "--tau", "1e-300", named="tau")
        self.refused("reconstruct", p, "-o", out, "--tau", "inf", named="tau")
        line = self.refused("reconstruct", p, "-o", out, "--beta", "inf", named="beta")
        self.assertNotIn("alpha", line)
        line = self.refused("reconstruct", p, "-o", out, "--alpha", "nan", named="alpha")
        self.assertNotIn("beta", line)
        self.refused("reconstruct", p, "-o", out, "--seed", "-1", named="--seed")
        self.refused("reconstruct", p, "-o", out, "--seed", "18446744073709551616",
                     named="--seed")
        self.refused("reconstruct", p, "-o", out, "--seed", "1.5", named="--seed")
        self.refused("reconstruct", p, "-o", out, "--max-memory", "lots", named="--max-memory")
        self.refused("reconstruct", p, "-o", out, "--max-memory", "0", named="--max-memory")
        self.refused("reconstruct", p, "-o", out, "--D", "16", "--max-memory", "8M", code=1,
                     named="estimated peak memory")
        self.refused("seed", p, "-o", out, "--D", "64", named="1 to 16")
        self.refused("compare", p, "--D", "17", named="--D")
        self.refused("generate", "voronoi", "--seed", "-1", "-o", self.path("v.vti"),
                     named="--seed")
        self.assertFalse(os.path.exists(out))

    def test_largest_seed_is_accepted(self):
        r = run("reconstruct", self.problem, "--strategy", "plic", "-o", self.path("o.vtp"),
                "--seed", "18446744073709551615")
        self.assertEqual(r.returncode, 0, r.stderr)


class QuietStderr(Temp):
    """OpenMesh prints nothing of its own on stderr during --split-regions (it printed
    "PolyMeshT::add_face: complex edge" before vamir's own message)."""

    def test_split_regions_stderr_is_empty(self):
        problem = self.path("v.vti")
        self.assertEqual(run("generate", "voronoi", "--res", "8", "--materials", "6", "-o",
                             problem).returncode, 0)
        r = run("reconstruct", problem, "--strategy", "plic", "-o", self.path("o.vtp"),
                "--split-regions", self.path("regions"))
        if r.returncode == 0:
            self.assertEqual(r.stderr, "")
        else:
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            self.assertNotIn("PolyMeshT", r.stderr)


if __name__ == "__main__":
    main()
