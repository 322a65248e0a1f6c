#!/usr/bin/python3
"""End-to-end tests of OpenFOAM case directories and VTK unstructured grids (.vtu) as inputs of
every command: the bundled damBreak2d case (tests/openfoam/cases, made by make_test_cases.sh) read
as a case directory, through its foamToVTK .vtu and as a converted fraction file gives one problem
and one reconstruction; the decomposed copy reads the same; --time; bad files fail in one line.

Run by ctest with the path of the vamir executable as the first argument. Uses Debian's
python3-vtk9 and numpy to read the files vamir writes and to write .vtu files in every encoding."""
import json
import os
import re
import shutil
import subprocess
import xml.etree.ElementTree as ElementTree

import numpy
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import cli_support
from cli_support import TempDirTest, main, run

CASES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "openfoam", "cases")
CASE = os.path.join(CASES, "damBreak2d")
DECOMPOSED = os.path.join(CASES, "damBreak2d_decomposed")
VTU = os.path.join(CASE, "VTK", "damBreak2d_0", "internal.vtu")  # foamToVTK of time 0.05
SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA_CASE = os.path.join(SOURCE, "data", "openfoam", "damBreak")




def info(path, *options):
    r = run("info", path, "--json", *options)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def read_vtr(path):
    """Node coordinates and cell arrays of a RectilinearGrid vamir wrote."""
    reader = vtk.vtkXMLRectilinearGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    nodes = [vtk_to_numpy(c) for c in (grid.GetXCoordinates(), grid.GetYCoordinates(), grid.GetZCoordinates())]
    cells = grid.GetCellData()
    arrays = {cells.GetArrayName(i): vtk_to_numpy(cells.GetArray(i)) for i in range(cells.GetNumberOfArrays())}
    return nodes, arrays


def read_mesh(path):
    """Points, polygons and cell arrays of a reconstruction written as .vtp."""
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    cells = mesh.GetCellData()
    arrays = {cells.GetArrayName(i): vtk_to_numpy(cells.GetArray(i)) for i in range(cells.GetNumberOfArrays())
              if cells.GetArray(i) is not None}
    return (vtk_to_numpy(mesh.GetPoints().GetData()), vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()),
            vtk_to_numpy(mesh.GetPolys().GetOffsetsArray()), arrays)


def foam_scalars(path):
    """The internalField of an ascii volScalarField, parsed here independently of vamir."""
    with open(path) as f:
        text = f.read()
    body = re.search(r"internalField\s+nonuniform\s+List<scalar>\s+(\d+)\s*\(([^)]*)\)", text)
    values = [float(v) for v in body.group(2).split()]
    assert len(values) == int(body.group(1))
    return numpy.array(values)


class Temp(TempDirTest):
    def reconstruct(self, source, name, *options):
        out = self.path(name)
        r = run("reconstruct", source, "-o", out, "--max-sweeps", 30, *options)
        self.assertEqual(r.returncode, 0, r.stderr)
        return out


class ThreeWays(Temp):
    def test_case_vtu_and_fraction_file_are_one_problem(self):
        converted = self.path("case.vtr")
        self.assertEqual(run("convert", CASE, "-o", converted).returncode, 0)
        from_vtu = self.path("vtu.vtr")
        r = run("convert", VTU, "-o", from_vtu)
        self.assertEqual(r.returncode, 0, r.stderr)
        case_nodes, case_arrays = read_vtr(converted)
        vtu_nodes, vtu_arrays = read_vtr(from_vtu)
        for a, b in zip(case_nodes, vtu_nodes):
            numpy.testing.assert_allclose(a, b, rtol=0, atol=1e-12)
        self.assertEqual(len(case_nodes[0]), 21)
        self.assertEqual(len(case_nodes[2]), 1)  # 2D: one z point
        # The case's phases are water and air; foamToVTK wrote alpha.water only.
        numpy.testing.assert_allclose(case_arrays["vf_water"], vtu_arrays["vf_water"], rtol=0, atol=1e-12)
        numpy.testing.assert_allclose(case_arrays["vf_air"], vtu_arrays["vf_not_water"], rtol=0, atol=1e-12)
        # The water fraction is the solver's own, cell by cell (grid order is the blockMesh order).
        numpy.testing.assert_allclose(case_arrays["vf_water"], numpy.clip(foam_scalars(os.path.join(CASE, "0.05", "alpha.water")), 0, 1), rtol=0, atol=1e-12)
        # The case directory carries its time's other fields.
        for field in ("p_rgh", "U_x", "U_y", "U_z"):
            self.assertIn(field, case_arrays)

        case_mesh = self.reconstruct(CASE, "case.vtp")
        file_mesh = self.reconstruct(converted, "file.vtp")
        with open(case_mesh, "rb") as a, open(file_mesh, "rb") as b:
            self.assertEqual(a.read(), b.read())
        vtu_mesh = self.reconstruct(VTU, "vtu.vtp")
        case_points, case_polys, case_offsets, case_cells = read_mesh(case_mesh)
        vtu_points, vtu_polys, vtu_offsets, vtu_cells = read_mesh(vtu_mesh)
        self.assertGreater(len(case_points), 10)
        self.assertTrue(numpy.array_equal(case_points, vtu_points))  # bit for bit
        self.assertTrue(numpy.array_equal(case_polys, vtu_polys))
        self.assertTrue(numpy.array_equal(case_offsets, vtu_offsets))
        self.assertTrue(numpy.array_equal(case_cells["front_material"], vtu_cells["front_material"]))

    def test_decomposed_copy_reads_the_same(self):
        whole, parts = info(CASE), info(DECOMPOSED)
        self.assertEqual(parts["openfoam"]["processors"], 2)
        self.assertEqual(whole["openfoam"]["processors"], 0)
        for key in ("cells", "bounds", "materials", "mixed_cells", "fields"):
            self.assertEqual(whole[key], parts[key], key)
        a = self.reconstruct(CASE, "whole.vtp")
        b = self.reconstruct(DECOMPOSED, "parts.vtp")
        with open(a, "rb") as fa, open(b, "rb") as fb:
            self.assertEqual(fa.read(), fb.read())


class Info(Temp):
    def test_cleanup_report_matches_the_solver_values(self):
        alpha = foam_scalars(os.path.join(CASE, "0.05", "alpha.water"))
        outside = numpy.maximum(alpha - 1, -alpha)
        report = info(CASE)["openfoam"]
        self.assertEqual(report["time"], "0.05")
        # Two phases, the second derived: a cell changes exactly when its alpha is outside [0, 1].
        self.assertEqual(report["cleanup"]["changed_cells"], int(numpy.sum(outside > 0)))
        self.assertAlmostEqual(report["cleanup"]["max_outside"], max(0.0, float(outside.max())), delta=1e-15)
        r = run("info", CASE)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("time 0.05", r.stdout)
        self.assertIn("solver-tolerance cleanup: %d of 400 cells changed" % report["cleanup"]["changed_cells"], r.stdout)

    def test_time_option(self):
        early, late = info(CASE, "--time", "0.025"), info(CASE)
        self.assertEqual(early["openfoam"]["time"], "0.025")
        self.assertNotEqual(early["materials"], late["materials"])  # the water has moved
        self.assertEqual(info(CASE, "--time", "0.0250")["materials"], early["materials"])
        line = self.expect_input_error(run("info", CASE, "--time", "0.3"), CASE)
        self.assertIn("0, 0.025, 0.05", line)
        r = run("info", VTU, "--time", "0.05")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("OpenFOAM case directories only", r.stderr)
        for command in ("score", "seed", "compare", "render", "reconstruct"):
            self.assertIn("--time", run(command, "--help").stdout, command)

    def test_fields_reach_the_mesh(self):
        mesh = self.reconstruct(CASE, "fields.vtp", "--fields", "p_rgh,U_x")
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(mesh)
        reader.Update()
        points = reader.GetOutput().GetPointData()
        self.assertIsNotNone(points.GetArray("p_rgh"))
        self.assertIsNotNone(points.GetArray("U_x"))


class Encodings(Temp):
    def write_vtu(self, name, mode, compressed):
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(VTU)
        reader.Update()
        writer = vtk.vtkXMLUnstructuredGridWriter()
        writer.SetInputData(reader.GetOutput())
        writer.SetFileName(self.path(name))
        {"ascii": writer.SetDataModeToAscii, "binary": writer.SetDataModeToBinary,
         "appended": writer.SetDataModeToAppended, "appended_base64": writer.SetDataModeToAppended}[mode]()
        writer.SetEncodeAppendedData(mode == "appended_base64")
        if compressed:
            writer.SetCompressorTypeToZLib()
        else:
            writer.SetCompressorTypeToNone()
        self.assertEqual(writer.Write(), 1)
        return self.path(name)

    def test_every_encoding_reads_the_same(self):
        original = info(VTU)
        self.assertEqual(original["dimension"], 2)
        self.assertEqual([m["name"] for m in original["materials"]], ["water", "not_water"])
        # VTK keeps foamToVTK's Float32 values: written back they are the float32 numbers, which
        # the 6 printed digits of the original only approximate.
        expected = info(self.write_vtu("reference.vtu", "ascii", False))
        self.assertEqual(expected["cells"], original["cells"])
        for a, b in zip(expected["materials"], original["materials"]):
            self.assertEqual(a["name"], b["name"])
            self.assertAlmostEqual(a["volume"], b["volume"], delta=1e-7)
        for mode in ("ascii", "binary", "appended", "appended_base64"):
            for compressed in (False, True):
                path = self.write_vtu("%s_%d.vtu" % (mode, compressed), mode, compressed)
                self.assertEqual(info(path), expected, path)

    def test_legacy_unstructured_grids_read_the_same(self):
        # Legacy ASCII prints float32 values in as few digits as foamToVTK did; BINARY keeps them.
        expected = {False: info(VTU), True: info(self.write_vtu("reference.vtu", "ascii", False))}
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(VTU)
        reader.Update()
        for version in (42, 51):  # CELLS as counts and ids; OFFSETS and CONNECTIVITY arrays
            for binary in (False, True):
                writer = vtk.vtkUnstructuredGridWriter()
                writer.SetInputData(reader.GetOutput())
                path = self.path("legacy_%d_%d.vtk" % (version, binary))
                writer.SetFileName(path)
                writer.SetFileVersion(version)
                if binary:
                    writer.SetFileTypeToBinary()
                self.assertEqual(writer.Write(), 1)
                self.assertEqual(info(path), expected[binary], path)

    def test_pieces_read_as_one_grid(self):
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(VTU)
        reader.Update()
        pieces = []
        for first, last in ((0, 150), (150, 400)):
            ids = vtk.vtkIdList()
            for c in range(first, last):
                ids.InsertNextId(c)
            extract = vtk.vtkExtractCells()
            extract.SetInputData(reader.GetOutput())
            extract.SetCellList(ids)
            writer = vtk.vtkXMLUnstructuredGridWriter()
            writer.SetInputConnection(extract.GetOutputPort())
            writer.SetFileName(self.path("piece.vtu"))
            writer.SetDataModeToAscii()
            self.assertEqual(writer.Write(), 1)
            with open(self.path("piece.vtu")) as f:
                text = f.read()
            pieces.append(text[text.index("<Piece"): text.index("</Piece>") + len("</Piece>")])
        with open(self.path("piece.vtu")) as f:
            text = f.read()
        joined = text[: text.index("<Piece")] + "\n".join(pieces) + text[text.index("</Piece>") + len("</Piece>"):]
        path = self.path("pieces.vtu")
        with open(path, "w") as f:
            f.write(joined)
        got, expected = info(path), info(self.write_vtu("reference.vtu", "ascii", False))
        self.assertEqual(got.pop("fields"), ["vtkOriginalCellIds"])
        expected.pop("fields")
        self.assertEqual(got, expected)
        # The cells land where they were: the ids vtkExtractCells kept are the grid order.
        self.assertEqual(run("convert", path, "-o", self.path("pieces.vtr")).returncode, 0)
        ids = read_vtr(self.path("pieces.vtr"))[1]["vtkOriginalCellIds"]
        self.assertTrue(numpy.array_equal(ids, numpy.arange(400)))
        # VTK's writer asked for 3 pieces without a streaming source repeats the whole grid.
        writer = vtk.vtkXMLUnstructuredGridWriter()
        writer.SetInputData(reader.GetOutput())
        writer.SetFileName(self.path("repeated.vtu"))
        writer.SetNumberOfPieces(3)
        self.assertEqual(writer.Write(), 1)
        self.expect_input_error(run("info", self.path("repeated.vtu")), self.path("repeated.vtu") + " piece 1: cell 0 fills")

    def test_off_lattice_and_truncated_vtu_fail_in_one_line(self):
        with open(VTU) as f:
            text = f.read()
        # Move the first cell's far corner: that cell is no longer a box.
        moved = text.replace("0.0292 0.0292 0 0.0584 0.0292 0", "0.0301 0.0292 0 0.0584 0.0292 0", 1)
        self.assertNotEqual(moved, text)
        bad = self.path("moved.vtu")
        with open(bad, "w") as f:
            f.write(moved)
        line = self.expect_input_error(run("reconstruct", bad, "-o", self.path("m.vtp")), bad + ": cell 0 ")
        self.assertIn("rectilinear lattice", line)
        cut = self.path("cut.vtu")
        with open(cut, "w") as f:
            f.write(text[: len(text) * 2 // 3])
        self.expect_input_error(run("reconstruct", cut, "-o", self.path("c.vtp")), cut)
        self.assertEqual(sorted(os.listdir(self.dir)), ["cut.vtu", "moved.vtu"])


class Series(Temp):
    def collection(self, path):
        """(time, file) of each DataSet of a .pvd, each file opened with VTK's reader."""
        root = ElementTree.parse(path).getroot()
        self.assertEqual(root.get("type"), "Collection")
        steps = []
        for dataset in root.find("Collection").findall("DataSet"):
            file = os.path.join(os.path.dirname(path), dataset.get("file"))
            self.assertGreater(len(read_mesh(file)[0]), 0)
            steps.append((float(dataset.get("timestep")), file))
        return steps

    def test_every_time_and_a_collection(self):
        r = run("reconstruct", CASE, "--time", "all", "-o", self.path("dam_{time}.vtp"), "--max-sweeps", 30)
        self.assertEqual(r.returncode, 0, r.stderr)
        steps = self.collection(self.path("dam.pvd"))
        self.assertEqual([t for t, _ in steps], [0.0, 0.025, 0.05])
        single = self.reconstruct(CASE, "single.vtp", "--time", "0.025")
        with open(single, "rb") as a, open(steps[1][1], "rb") as b:
            self.assertEqual(a.read(), b.read())
        r = run("reconstruct", DECOMPOSED, "--time", "0.05,0.025", "-o", self.path("parts-{time}.vtp"), "--max-sweeps", 30)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual([t for t, _ in self.collection(self.path("parts.pvd"))], [0.05, 0.025])
        r = run("reconstruct", CASE, "--time", "all", "-o", self.path("flat.vtp"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("{time}", r.stderr)
        self.assertEqual(run("reconstruct", VTU, "--time", "all", "-o", self.path("v_{time}.vtp")).returncode, 2)

    def pvd_times(self, path):
        """The times of a .pvd, each of its files opened with VTK's reader (Debian's VTK has no
        collection reader: ParaView's vtkPVDReader reads the same elements)."""
        return [t for t, _ in self.collection(path)]

    def test_several_files_and_a_collection_are_series(self):
        files = []
        for t in ("0", "0.025", "0.05"):
            files.append(self.path(f"dam_{t}.vti"))
            self.assertEqual(run("convert", CASE, "--time", t, "-o", files[-1]).returncode, 0)
        singles = [self.reconstruct(f, f"single_{i}.vtp") for i, f in enumerate(files)]
        # Several files: steps 0, 1, 2.
        r = run("reconstruct", *files, "-o", self.path("list_{time}.vtp"), "--max-sweeps", 30)
        self.assertEqual(r.returncode, 0, r.stderr)
        steps = self.collection(self.path("list.pvd"))
        self.assertEqual([t for t, _ in steps], [0, 1, 2])
        # A collection of them (files relative to it, its own times).
        with open(self.path("input.pvd"), "w") as f:
            f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                    "  <Collection>\n" + "".join(
                        f'    <DataSet timestep="{t}" file="{os.path.basename(p)}"/>\n'
                        for t, p in zip(("0", "0.025", "0.05"), files)) + "  </Collection>\n</VTKFile>\n")
        r = run("reconstruct", self.path("input.pvd"), "-o", self.path("out/dam_{time}.vtp"),
                "--max-sweeps", 30)
        self.assertEqual(r.returncode, 2, r.stderr)  # the output folder does not exist
        os.mkdir(self.path("out"))
        r = run("reconstruct", self.path("input.pvd"), "-o", self.path("out/dam_{time}.vtp"),
                "--max-sweeps", 30)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.pvd_times(self.path("out/dam.pvd")), [0.0, 0.025, 0.05])
        self.assertEqual(self.pvd_times(self.path("list.pvd")), [0.0, 1.0, 2.0])
        for i, t in enumerate(("0", "0.025", "0.05")):
            for series in (self.path(f"list_{i}.vtp"), self.path(f"out/dam_{t}.vtp")):
                with open(series, "rb") as a, open(singles[i], "rb") as b:
                    self.assertEqual(a.read(), b.read(), series)
        # Usage errors: a collection would overwrite its input; a time series with several
        # inputs; a collection among several inputs; no {time}.
        for args in ((self.path("input.pvd"), "-o", self.path("input_{time}.vtp")),
                     (*files, "--time", "all", "-o", self.path("x_{time}.vtp")),
                     (files[0], self.path("input.pvd"), "-o", self.path("y_{time}.vtp")),
                     (*files, "-o", self.path("flat.vtp"))):
            r = run("reconstruct", *args)
            self.assertEqual(r.returncode, 2, (args, r.stderr))
            self.assertEqual(len(r.stderr.strip().split("\n")), 1, r.stderr)
        # A collection naming a missing file: the step is named by its time, the collection lists
        # the steps before it.
        os.remove(files[2])
        r = run("reconstruct", self.path("input.pvd"), "-o", self.path("out/again_{time}.vtp"),
                "--max-sweeps", 30)
        self.assertEqual(r.returncode, 1)
        self.assertEqual(len(r.stderr.strip().split("\n")), 1, r.stderr)
        self.assertIn("time 0.05: " + files[2], r.stderr)
        self.assertEqual(self.pvd_times(self.path("out/again.pvd")), [0.0, 0.025])
        # Another command given a collection: one line saying reconstruct reads it.
        r = run("info", self.path("input.pvd"))
        self.assertEqual(r.returncode, 1)
        self.assertIn("vamir reconstruct reads it as a series", r.stderr)

    def test_only_reconstruct_takes_a_series(self):
        mesh = self.reconstruct(CASE, "dam.vtp")
        commands = {"info": [], "score": [mesh], "seed": ["-o", self.path("s.vtp")], "compare": [],
                    "render": ["-o", self.path("r.png")], "convert": ["-o", self.path("c.vtr")]}
        for command, rest in commands.items():
            for times in ("all", "0,0.05"):
                r = run(command, CASE, "--time", times, *rest)
                self.assertEqual(r.returncode, 2, (command, times, r.stderr))
                self.assertEqual(r.stdout, "")
                lines = r.stderr.strip().split("\n")
                self.assertEqual(len(lines), 1, r.stderr)
                self.assertIn(f"{command} --time {times}: only reconstruct takes a series", lines[0])
            self.assertEqual(run(command, CASE, "--time", "0.025", *rest).returncode, 0, command)
        self.assertEqual(sorted(os.listdir(self.dir)), ["c.vtr", "dam.vtp", "r.png", "s.vtp"])

    def test_a_failed_step_names_its_time_and_ends_the_collection(self):
        copy = self.path("case")
        shutil.copytree(CASE, copy, ignore=shutil.ignore_patterns("VTK"))
        alpha = os.path.join(copy, "0.05", "alpha.water")
        with open(alpha, "rb") as f:
            data = f.read()
        with open(alpha, "wb") as f:
            f.write(data[: len(data) // 2])
        r = run("reconstruct", copy, "--time", "all", "-o", self.path("dam_{time}.vtp"), "--max-sweeps", 30)
        self.assertEqual(r.returncode, 1)
        self.assertEqual(len(r.stderr.strip().split("\n")), 1, r.stderr)
        self.assertEqual(len(r.stdout.strip().split("\n")), 2, r.stdout)  # the finished steps
        self.assertTrue(r.stderr.startswith("vamir: error: time 0.05: " + alpha), r.stderr)
        self.assertEqual([t for t, _ in self.collection(self.path("dam.pvd"))], [0.0, 0.025])
        self.assertFalse(os.path.exists(self.path("dam_0.05.vtp")))


class BundledCase(Temp):
    """data/openfoam/damBreak, the case the README's OpenFOAM section runs."""

    def test_the_readme_commands_work(self):
        with open(os.path.join(SOURCE, "README.md")) as f:
            commands = [line.split()[1:] for line in f
                        if line.startswith("    vamir ") and "data/openfoam/damBreak" in line]
        self.assertGreaterEqual(len(commands), 3)
        for args in commands:
            args = [DATA_CASE if a == "data/openfoam/damBreak" else a for a in args]
            r = subprocess.run([cli_support.executable, *args], capture_output=True, text=True, cwd=self.dir)
            self.assertEqual(r.returncode, 0, (args, r.stderr))
        self.assertGreater(len(read_mesh(self.path("dam.vtp"))[0]), 0)
        root = ElementTree.parse(self.path("dam.pvd")).getroot()
        times = [float(d.get("timestep")) for d in root.find("Collection").findall("DataSet")]
        self.assertEqual(times, [0.0, 0.05, 0.1, 0.15, 0.2])

    def test_its_vtu_is_its_latest_time(self):
        case, vtu = self.path("case.vtr"), self.path("vtu.vtr")
        self.assertEqual(run("convert", DATA_CASE, "-o", case).returncode, 0)
        vtu_file = os.path.join(DATA_CASE, "VTK", "damBreak_0", "internal.vtu")
        self.assertEqual(run("convert", vtu_file, "-o", vtu).returncode, 0)
        (case_nodes, case_arrays), (vtu_nodes, vtu_arrays) = read_vtr(case), read_vtr(vtu)
        for a, b in zip(case_nodes, vtu_nodes):
            numpy.testing.assert_allclose(a, b, rtol=0, atol=1e-7)  # Float32 points
        self.assertEqual(len(case_nodes[0]), 33)
        water = case_arrays["vf_water"]
        self.assertGreater(numpy.count_nonzero((water > 0) & (water < 1)), 50)
        # The .vtu's Float32 alpha against the case's ASCII digits (6 significant).
        numpy.testing.assert_allclose(vtu_arrays["vf_water"], water, rtol=0, atol=1e-6)


class BadCases(Temp):
    def test_truncated_and_malformed_files_fail_in_one_line(self):
        for relative, cut in (("constant/polyMesh/points", 0.5), ("constant/polyMesh/faces", 0.7),
                              ("constant/polyMesh/owner", 0.3), ("0.05/alpha.water", 0.6),
                              ("0.05/p_rgh", 0.5)):
            copy = self.path("case")
            shutil.rmtree(copy, ignore_errors=True)
            shutil.copytree(CASE, copy, ignore=shutil.ignore_patterns("VTK"))
            target = os.path.join(copy, relative)
            with open(target, "rb") as f:
                data = f.read()
            with open(target, "wb") as f:
                f.write(data[: int(len(data) * cut)])
            out = self.path("out.vtp")
            self.expect_input_error(run("reconstruct", copy, "-o", out), target)
            self.assertFalse(os.path.exists(out), relative)
        copy = self.path("case")
        with open(os.path.join(copy, "0.05", "alpha.water"), "w") as f:
            f.write("FoamFile { format ascii; class volScalarField; }\ninternalField nonuniform List<scalar> 400 (oops);\n")
        self.expect_input_error(run("info", copy), os.path.join(copy, "0.05", "alpha.water"))
        self.expect_input_error(run("info", self.dir), self.dir)


if __name__ == "__main__":
    main()
