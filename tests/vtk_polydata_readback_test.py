"""VTK itself reads vamir's reconstruction files, and vamir reads VTK's polydata.

Usage: vtk_polydata_readback_test.py RECONSTRUCTION_IO_TOOL
Runs in Debian's Python with python3-vtk9; exits 77 (skipped) when `import vtk` fails.
"""
import json
import os
import subprocess
import sys
import tempfile

try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError:
    print("SKIP: the vtk module is not available")
    sys.exit(77)

TOOL = sys.argv[1]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def tool(*args):
    result = subprocess.run([TOOL, *args], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(args)}: exit {result.returncode}: {result.stderr.strip()}")
    return json.loads(result.stdout) if result.stdout.strip() else None


class ErrorCatcher:
    """Collects VTK error and warning events of one object."""

    def __init__(self, obj):
        self.messages = []
        obj.AddObserver("ErrorEvent", self.on_event)
        obj.AddObserver("WarningEvent", self.on_event)

    def on_event(self, _obj, event, *args):
        self.messages.append(event)


def vtk_read(path):
    reader = vtk.vtkXMLPolyDataReader() if path.endswith(".vtp") else vtk.vtkPolyDataReader()
    if not path.endswith(".vtp"):
        reader.ReadAllFieldsOn()
        reader.ReadAllScalarsOn()
    catcher = ErrorCatcher(reader)
    reader.SetFileName(path)
    reader.Update()
    check(not catcher.messages, f"{path}: VTK reported {catcher.messages}")
    return reader.GetOutput()


def cells_of(poly, dimension):
    cells = poly.GetLines() if dimension == 2 else poly.GetPolys()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    return [list(connectivity[offsets[i]:offsets[i + 1]]) for i in range(len(offsets) - 1)]


def compare_with_dump(path, poly, dump, extra_arrays):
    """What VTK read from `path` equals what vamir reads (`dump`)."""
    d = dump["dimension"]
    check(poly.GetNumberOfPoints() == len(dump["points"]), f"{path}: point count")
    check(poly.GetNumberOfCells() == len(dump["faces"]), f"{path}: cell count")
    other = poly.GetPolys() if d == 2 else poly.GetLines()
    check(other.GetNumberOfCells() == 0, f"{path}: cells of the other dimension")
    for i, p in enumerate(dump["points"]):
        check(list(poly.GetPoint(i)) == p, f"{path}: point {i} {poly.GetPoint(i)} != {p}")
    corners = 2 if d == 2 else 3
    for c, (cell, face) in enumerate(zip(cells_of(poly, d), dump["faces"])):
        check(cell == face[:corners], f"{path}: cell {c} {cell} != {face[:corners]}")
    data = poly.GetCellData()
    for name, column in (("front_material", 3), ("back_material", 4)):
        array = data.GetArray(name)
        check(array is not None, f"{path}: no {name} array")
        if array is None:
            continue
        check(array.GetDataType() in (vtk.VTK_INT, vtk.VTK_ID_TYPE, vtk.VTK_LONG_LONG), f"{path}: {name} type")
        check(list(vtk_to_numpy(array)) == [f[column] for f in dump["faces"]], f"{path}: {name} values")
    names = poly.GetFieldData().GetAbstractArray("material_names")
    check(names is not None, f"{path}: no material_names")
    if names is not None:
        got = [names.GetValue(i) for i in range(names.GetNumberOfValues())]
        check(got == dump["materials"], f"{path}: names {got} != {dump['materials']}")
    dimension = poly.GetFieldData().GetArray("dimension")
    check(dimension is not None and dimension.GetValue(0) == d, f"{path}: dimension field")
    if extra_arrays:
        error = data.GetArray("cell_error")
        check(error is not None and list(vtk_to_numpy(error)) == dump["face_arrays"]["cell_error"],
              f"{path}: cell_error")
        height = poly.GetPointData().GetArray("height")
        check(height is not None and list(vtk_to_numpy(height)) == dump["point_arrays"]["height"],
              f"{path}: height")


def vamir_files_read_by_vtk(directory):
    for dimension in (2, 3):
        for extension, encoding, compression in (("vtk", "ascii", ""), ("vtk", "binary", ""),
                                                 ("vtp", "ascii", ""), ("vtp", "binary", ""),
                                                 ("vtp", "binary", "zlib")):
            path = os.path.join(directory, f"sample{dimension}_{encoding}{compression}.{extension}")
            tool("sample", path, str(dimension), encoding, *([compression] if compression else []))
            dump = tool("dump", path)
            check(len(dump["faces"]) == (7 if dimension == 2 else 12), f"{path}: sample face count")
            compare_with_dump(path, vtk_read(path), dump, extra_arrays=True)


def vtk_write(poly, path, mode):
    if path.endswith(".vtp"):
        writer = vtk.vtkXMLPolyDataWriter()
        data_mode, encode, compress = mode
        writer.SetDataMode(data_mode)
        writer.SetEncodeAppendedData(encode)
        if compress:
            writer.SetCompressorTypeToZLib()
        else:
            writer.SetCompressorTypeToNone()
    elif path.endswith(".vtk"):
        writer = vtk.vtkPolyDataWriter()
        writer.SetFileType(mode[0])
        if mode[1]:
            writer.SetFileVersion(mode[1])
    elif path.endswith(".stl"):
        writer = vtk.vtkSTLWriter()
        writer.SetFileType(mode[0])
    else:
        writer = vtk.vtkOBJWriter()
    writer.SetInputData(poly)
    writer.SetFileName(path)
    check(writer.Write() == 1, f"{path}: VTK could not write")


def xml_modes():
    for data_mode in (0, 1, 2):  # ascii, inline binary, appended
        for encode in (0, 1):
            for compress in (0, 1):
                if data_mode != 2 and encode == 0:
                    continue
                yield (data_mode, encode, compress)


def legacy_modes():
    return [(1, 0), (2, 0), (1, 42), (2, 42)]  # ASCII/BINARY, versions 5.1 and 4.2


def check_region(path, dump, dimension, points, faces, volume):
    check(len(dump["points"]) == points, f"{path}: {len(dump['points'])} welded points, expected {points}")
    check(len(dump["faces"]) == faces, f"{path}: {len(dump['faces'])} faces, expected {faces}")
    check(all(f[3] == -1 and f[4] == 3 for f in dump["faces"]), f"{path}: front -1, back 3")
    check(abs(dump["volumes"]["3"] - volume) < 1e-6, f"{path}: volume {dump['volumes']['3']}, expected {volume}")
    check(dump["dimension"] == dimension, f"{path}: dimension")


def vtk_regions_read_by_vamir(directory):
    cube = vtk.vtkCubeSource()  # 24 points (per-face copies), 6 outward quads, volume 1
    cube.Update()
    quads = cube.GetOutput()
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputData(quads)
    triangles.Update()
    stripper = vtk.vtkStripper()
    stripper.SetInputData(triangles.GetOutput())
    stripper.Update()
    cases = []
    for i, mode in enumerate(xml_modes()):
        cases.append((f"cube{i}.vtp", quads, mode))
    for i, mode in enumerate(legacy_modes()):
        cases.append((f"cube{i}.vtk", quads, mode))
        cases.append((f"strips{i}.vtk", stripper.GetOutput(), mode))
    cases.append(("ascii.stl", triangles.GetOutput(), (1,)))
    cases.append(("binary.stl", triangles.GetOutput(), (2,)))
    cases.append(("cube.obj", quads, ()))
    for name, poly, mode in cases:
        path = os.path.join(directory, name)
        vtk_write(poly, path, mode)
        check_region(path, tool("region", path, "3", "3"), 3, 8, 12, 1.0)

    # 2D: a counter-clockwise polyline around the unit square at z = 2 (z is ignored).
    points = vtk.vtkPoints()
    for p in ((0, 0, 2), (1, 0, 2), (1, 1, 2), (0, 1, 2)):
        points.InsertNextPoint(p)
    lines = vtk.vtkCellArray()
    lines.InsertNextCell(5)
    for i in (0, 1, 2, 3, 0):
        lines.InsertCellPoint(i)
    square = vtk.vtkPolyData()
    square.SetPoints(points)
    square.SetLines(lines)
    for i, (name, mode) in enumerate([("square.vtp", (2, 0, 1)), ("square.vtp", (0, 1, 0)),
                                      ("square.vtk", (1, 0)), ("square.vtk", (2, 42))]):
        path = os.path.join(directory, f"{i}{name}")
        vtk_write(square, path, mode)
        check_region(path, tool("region", path, "3", "2"), 2, 4, 4, 1.0)


def vtk_reconstructions_read_by_vamir(directory):
    """A reconstruction made with VTK: two tetrahedra sharing a face, materials 0 and 1."""
    points = vtk.vtkPoints()
    points.SetDataTypeToDouble()
    for p in ((0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.1, 1.0 / 3.0, -1)):
        points.InsertNextPoint(p)
    # Tetrahedron A = (0,1,2,3) of material 0 and B = (0,2,1,4) of material 1 below z = 0.
    triangles = [((0, 1, 3), -1, 0), ((0, 3, 2), -1, 0), ((1, 2, 3), -1, 0), ((0, 2, 1), 1, 0),
                 ((0, 4, 1), -1, 1), ((1, 4, 2), -1, 1), ((2, 4, 0), -1, 1)]
    polys = vtk.vtkCellArray()
    front = vtk.vtkIntArray()
    front.SetName("front_material")
    back = vtk.vtkIntArray()
    back.SetName("back_material")
    for t, f, b in triangles:
        polys.InsertNextCell(3)
        for v in t:
            polys.InsertCellPoint(v)
        front.InsertNextValue(f)
        back.InsertNextValue(b)
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    poly.SetPolys(polys)
    poly.GetCellData().AddArray(front)
    poly.GetCellData().AddArray(back)
    names = vtk.vtkStringArray()
    names.SetName("material_names")
    for n in ("inner core", "50% mix"):
        names.InsertNextValue(n)
    poly.GetFieldData().AddArray(names)
    modes = [(name, m) for name, ms in (("vtp", xml_modes()), ("vtk", legacy_modes())) for m in ms]
    for i, (extension, mode) in enumerate(modes):
        path = os.path.join(directory, f"made_by_vtk{i}.{extension}")
        vtk_write(poly, path, mode)
        dump = tool("dump", path)
        check(dump["dimension"] == 3, f"{path}: inferred dimension")
        check(dump["materials"] == ["inner core", "50% mix"], f"{path}: names {dump['materials']}")
        # VTK's legacy ASCII writer keeps 11 significant digits.
        tolerance = 1e-10 if extension == "vtk" and mode[0] == 1 else 0
        expected = [points.GetPoint(i) for i in range(points.GetNumberOfPoints())]
        check(all(abs(a - b) <= tolerance for p, q in zip(dump["points"], expected) for a, b in zip(p, q))
              and len(dump["points"]) == len(expected), f"{path}: points")
        check([f[:3] for f in dump["faces"]] == [list(t) for t, _, _ in triangles], f"{path}: faces")
        check([(f[3], f[4]) for f in dump["faces"]] == [(f, b) for _, f, b in triangles], f"{path}: materials")
        check(abs(dump["volumes"]["0"] - 1 / 6) < 1e-15 and abs(dump["volumes"]["1"] - 1 / 6) < 1e-15,
              f"{path}: volumes {dump['volumes']}")


def main():
    with tempfile.TemporaryDirectory() as directory:
        vamir_files_read_by_vtk(directory)
        vtk_regions_read_by_vamir(directory)
        vtk_reconstructions_read_by_vamir(directory)
    if failures:
        print(f"{len(failures)} checks failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
