#!/usr/bin/python3
"""VTK's parallel XML indexes (.pvti, .pvtr, .pvtu) written by VTK itself, read by vamir.

VTK's parallel writers (vtkXMLPImageDataWriter, vtkXMLPRectilinearGridWriter,
vtkXMLPUnstructuredGridWriter) write each case as several piece files and an index; vamir must
read the index as the problem the single file holds: `vamir convert` of both gives the same
fraction file byte for byte, and its values are the ones the case was made of. Broken indexes
(a missing, truncated or dropped piece, ghost cells) fail in one line naming the index and the
piece.

Usage: vtk_parallel_test.py VAMIR. Exits 77 (skipped) when `import vtk` fails.
"""
import os
import sys
from cli_support import TempDirTest, main, run

try:
    import numpy
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtk.util.vtkAlgorithm import VTKPythonAlgorithmBase
except ImportError:
    print("SKIP: the vtk Python module (python3-vtk9) or numpy is not installed")
    sys.exit(77)





def add_cell_arrays(dataset, cells, seed):
    """Two fractions summing to 1, a scalar field and a 3-component field, from a fixed seed."""
    rng = numpy.random.default_rng(seed)
    water = rng.uniform(0, 1, cells)
    water[::3] = 1.0  # some pure cells
    arrays = {"vf_water": water, "vf_air": 1 - water, "temperature": rng.normal(300, 5, cells),
              "velocity": rng.normal(0, 1, (cells, 3))}
    for name, values in arrays.items():
        array = numpy_to_vtk(values, deep=1)
        array.SetName(name)
        dataset.GetCellData().AddArray(array)
    return arrays


def image(points, origin=(0.5, -1.0, 2.0), spacing=(0.25, 0.5, 1.5)):
    data = vtk.vtkImageData()
    data.SetDimensions(*points)
    data.SetOrigin(*origin)
    data.SetSpacing(*spacing)
    cells = int(numpy.prod([max(p - 1, 1) for p in points]))
    return data, add_cell_arrays(data, cells, 7)


def rectilinear(x, y, z):
    data = vtk.vtkRectilinearGrid()
    data.SetDimensions(len(x), len(y), len(z))
    for setter, values in ((data.SetXCoordinates, x), (data.SetYCoordinates, y),
                           (data.SetZCoordinates, z)):
        setter(numpy_to_vtk(numpy.array(values, dtype=float), deep=1))
    cells = (len(x) - 1) * (len(y) - 1) * max(len(z) - 1, 1)
    return data, add_cell_arrays(data, cells, 11)


class ExtentSource(VTKPythonAlgorithmBase):
    """A structured dataset that produces whatever sub-extent the pipeline asks for, so that a
    parallel writer splits it into real pieces (a dataset set as input is written whole)."""

    def __init__(self, data):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                        outputType=data.GetClassName())
        self.data = data

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        info.Set(vtk.vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT(), self.data.GetExtent(), 6)
        info.Set(vtk.vtkAlgorithm.CAN_PRODUCE_SUB_EXTENT(), 1)
        if self.data.IsA("vtkImageData"):
            info.Set(vtk.vtkDataObject.ORIGIN(), self.data.GetOrigin(), 3)
            info.Set(vtk.vtkDataObject.SPACING(), self.data.GetSpacing(), 3)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        extent = info.Get(vtk.vtkStreamingDemandDrivenPipeline.UPDATE_EXTENT())
        out = self.data.NewInstance()
        out.DeepCopy(self.data)
        out.Crop(extent)
        outInfo.GetInformationObject(0).Get(vtk.vtkDataObject.DATA_OBJECT()).ShallowCopy(out)
        return 1


def write_parallel(writer, port, path, pieces, ascii=False):
    writer.SetInputConnection(port)
    writer.SetFileName(path)
    writer.SetNumberOfPieces(pieces)
    writer.SetStartPiece(0)
    writer.SetEndPiece(pieces - 1)
    if ascii:
        writer.SetDataModeToAscii()
    assert writer.Write() == 1, path


def write_single(writer, data, path):
    writer.SetInputData(data)
    writer.SetFileName(path)
    assert writer.Write() == 1, path


def unstructured(data):
    """The dataset's cells as an UnstructuredGrid (voxels, or pixels in 2D)."""
    append = vtk.vtkAppendFilter()
    append.AddInputData(data)
    append.Update()
    return append.GetOutput()


def unstructured_pieces(grid):
    """A pipeline port that gives the requested piece of `grid`'s cells."""
    producer = vtk.vtkTrivialProducer()
    producer.SetOutput(grid)
    split = vtk.vtkExtractUnstructuredGridPiece()
    split.SetInputConnection(producer.GetOutputPort())
    return split, split.GetOutputPort()


def read_vtr(path):
    reader = vtk.vtkXMLRectilinearGridReader()
    reader.SetFileName(path)
    reader.Update()
    cells = reader.GetOutput().GetCellData()
    return {cells.GetArrayName(i): vtk_to_numpy(cells.GetArray(i)) for i in range(cells.GetNumberOfArrays())}


class Parallel(TempDirTest):
    def piece_files(self, stem, extension):
        return sorted(f for f in os.listdir(self.dir) if f.startswith(stem + "_") and f.endswith(extension))

    def expect_same(self, index, single, arrays, pieces):
        """index and single read as one problem, holding `arrays`."""
        a, b = self.path("from_index.vtr"), self.path("from_single.vtr")
        for source, out in ((index, a), (single, b)):
            r = run("convert", source, "-o", out)
            self.assertEqual(r.returncode, 0, r.stderr)
        with open(a, "rb") as fa, open(b, "rb") as fb:
            self.assertEqual(fa.read(), fb.read(), f"{index} and {single} read differently")
        got = read_vtr(a)
        numpy.testing.assert_array_equal(got["vf_water"], arrays["vf_water"])
        numpy.testing.assert_array_equal(got["temperature"], arrays["temperature"])
        numpy.testing.assert_array_equal(got["velocity_0"], arrays["velocity"][:, 0])
        stem = os.path.splitext(os.path.basename(index))[0]
        self.assertEqual(len(self.piece_files(stem, os.path.splitext(single)[1])), pieces)
        os.remove(a)
        os.remove(b)

    def test_image_data_pieces(self):
        for points, pieces, ascii in (((7, 6, 5), 3, False), ((7, 6, 5), 4, True), ((9, 7, 1), 3, False)):
            data, arrays = image(points)
            name = f"img{points[2]}_{pieces}"
            write_single(vtk.vtkXMLImageDataWriter(), data, self.path(name + ".vti"))
            source = ExtentSource(data)
            write_parallel(vtk.vtkXMLPImageDataWriter(), source.GetOutputPort(),
                           self.path(name + ".pvti"), pieces, ascii)
            self.expect_same(self.path(name + ".pvti"), self.path(name + ".vti"), arrays, pieces)

    def test_rectilinear_grid_pieces(self):
        data, arrays = rectilinear([0, 0.1, 0.35, 0.7, 1.2, 2.0], [-1, -0.5, 0.75, 2, 2.5], [0, 1, 3, 3.5])
        write_single(vtk.vtkXMLRectilinearGridWriter(), data, self.path("rect.vtr"))
        source = ExtentSource(data)
        write_parallel(vtk.vtkXMLPRectilinearGridWriter(), source.GetOutputPort(),
                       self.path("rect.pvtr"), 3)
        self.expect_same(self.path("rect.pvtr"), self.path("rect.vtr"), arrays, 3)

    def test_unstructured_grid_pieces(self):
        for points, pieces in (((7, 6, 5), 3), ((9, 7, 1), 4)):
            data, arrays = image(points)
            grid = unstructured(data)
            name = f"ug{points[2]}_{pieces}"
            write_single(vtk.vtkXMLUnstructuredGridWriter(), grid, self.path(name + ".vtu"))
            split, port = unstructured_pieces(grid)
            write_parallel(vtk.vtkXMLPUnstructuredGridWriter(), port, self.path(name + ".pvtu"), pieces)
            # The pieces are ranges of cell ids, not boxes: only together do they tile the grid.
            counts = []
            for f in self.piece_files(name, ".vtu"):
                reader = vtk.vtkXMLUnstructuredGridReader()
                reader.SetFileName(self.path(f))
                reader.Update()
                counts.append(reader.GetOutput().GetNumberOfCells())
            self.assertEqual(sum(counts), grid.GetNumberOfCells())
            self.assertTrue(all(0 < c < grid.GetNumberOfCells() for c in counts), counts)
            self.expect_same(self.path(name + ".pvtu"), self.path(name + ".vtu"), arrays, pieces)

    def expect_error(self, index, *named):
        r = run("info", index)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(r.stdout, "")
        lines = r.stderr.strip().split("\n")
        self.assertEqual(len(lines), 1, r.stderr)
        for text in named:
            self.assertIn(text, lines[0])
        print(lines[0])
        return lines[0]

    def test_broken_indexes_fail_in_one_line(self):
        data, _ = image((7, 6, 5))
        source = ExtentSource(data)
        index = self.path("img.pvti")
        write_parallel(vtk.vtkXMLPImageDataWriter(), source.GetOutputPort(), index, 3)
        with open(index) as f:
            text = f.read()
        pieces = self.piece_files("img", ".vti")
        self.assertEqual(len(pieces), 3)
        # A truncated piece: the index and the piece are named.
        with open(self.path(pieces[1]), "rb") as f:
            whole = f.read()
        with open(self.path(pieces[1]), "wb") as f:
            f.write(whole[: len(whole) // 2])
        self.expect_error(index, index, pieces[1])
        with open(self.path(pieces[1]), "wb") as f:
            f.write(whole)
        self.assertEqual(run("info", index).returncode, 0)
        # A missing piece file.
        os.rename(self.path(pieces[2]), self.path("elsewhere.vti"))
        self.expect_error(index, index, pieces[2], "no such file")
        os.rename(self.path("elsewhere.vti"), self.path(pieces[2]))
        # A piece left out of the index: the rest do not cover the WholeExtent.
        dropped = self.path("dropped.pvti")
        lines = [line for line in text.split("\n") if pieces[2] not in line]
        with open(dropped, "w") as f:
            f.write("\n".join(lines))
        self.expect_error(dropped, dropped)
        # A piece named twice: two pieces in one cell.
        twice = self.path("twice.pvti")
        with open(twice, "w") as f:
            f.write(text.replace(pieces[2], pieces[1]))
        self.expect_error(twice, twice, pieces[1])
        # Ghost cells.
        ghosts = self.path("ghosts.pvti")
        with open(ghosts, "w") as f:
            f.write(text.replace('GhostLevel="0"', 'GhostLevel="1"'))
        self.expect_error(ghosts, ghosts, "GhostLevel 1")
        # A piece of another type.
        other = self.path("other.pvti")
        grid = unstructured(data)
        write_single(vtk.vtkXMLUnstructuredGridWriter(), grid, self.path("cells.vtu"))
        with open(other, "w") as f:
            f.write(text.replace(pieces[0], "cells.vtu"))
        self.expect_error(other, other, "cells.vtu", "UnstructuredGrid")

    def test_broken_unstructured_index(self):
        data, _ = image((7, 6, 5))
        grid = unstructured(data)
        index = self.path("ug.pvtu")
        split, port = unstructured_pieces(grid)
        write_parallel(vtk.vtkXMLPUnstructuredGridWriter(), port, index, 3)
        with open(index) as f:
            text = f.read()
        pieces = self.piece_files("ug", ".vtu")
        dropped = self.path("dropped.pvtu")
        with open(dropped, "w") as f:
            f.write("\n".join(line for line in text.split("\n") if pieces[1] not in line))
        self.expect_error(dropped, dropped)
        twice = self.path("twice.pvtu")
        with open(twice, "w") as f:
            f.write(text.replace(pieces[2], pieces[0]))
        self.expect_error(twice, twice, pieces[0])


if __name__ == "__main__":
    main(verbosity=2)
