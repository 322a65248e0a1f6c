#!/usr/bin/python3
"""Fraction files checked against VTK itself.

1. vamir writes the sample problems in every format and layout; VTK reads each file and must
   find the grid, the array names and the values vamir wrote.
2. VTK writes the same problems (ImageData, RectilinearGrid, legacy STRUCTURED_POINTS and
   RECTILINEAR_GRID; every XML data mode, zlib or not, UInt32 or UInt64 headers, Float32 and
   Float64); vamir reads each file and must find the same problem.

Usage: vtk_readback_test.py FRACTION_IO_ROUNDTRIP_TOOL. Exits 77 (skipped) when `import vtk` fails.
The sample problems are those of fraction_io_roundtrip_tool.cpp: keep the two in step.
"""
import json
import os
import subprocess
import sys
import tempfile

try:
    import vtk
except ImportError:
    print("SKIP: the vtk Python module (python3-vtk9) is not installed")
    sys.exit(77)

TOOL = sys.argv[1]
MATERIALS = ["water", "oil & gas", "steel 304"]
FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)


def sample(name):
    """Grid nodes (vamir's form: 2D z is [0, 1]), fractions and temperature of a sample case."""
    x, y, z = [0, 0.1, 0.35, 0.7, 1.2], [-1, -0.5, 0.75, 2], [0, 1, 3]
    if name == "uniform3d":
        cells, origin, spacing = (4, 3, 2), (0.5, -1, 2), (0.25, 0.5, 1.5)
        nodes = [[origin[a] + i * spacing[a] for i in range(cells[a] + 1)] for a in range(3)]
    elif name == "uniform2d":
        cells, origin, spacing = (5, 3), (-1, 0), (0.5, 0.25)
        nodes = [[origin[a] + i * spacing[a] for i in range(cells[a] + 1)] for a in range(2)]
        nodes.append([0.0, 1.0])
    elif name == "rect3d":
        nodes = [x, y, z]
    else:
        nodes = [x, y, [0.0, 1.0]]
    dimension = 2 if name.endswith("2d") else 3
    n = (len(nodes[0]) - 1) * (len(nodes[1]) - 1) * (len(nodes[2]) - 1)
    fractions = []
    for c in range(n):
        if c % 7 == 0:
            fractions.append([0.0, 0.0, 1.0])
        else:
            water = (c % 5) / 8
            fractions.append([water, 0.5 - water, 0.5])
    temperature = [300 + c / 2 for c in range(n)]
    return {"dimension": dimension, "nodes": nodes, "fractions": fractions, "temperature": temperature}


def close(a, b, tolerance=1e-12):
    return len(a) == len(b) and all(abs(u - v) <= tolerance * max(1.0, abs(u)) for u, v in zip(a, b))


def vtk_nodes(expected):
    """The point coordinates VTK files hold: a 2D grid has one z point, at 0."""
    return expected["nodes"][:2] + ([[0.0]] if expected["dimension"] == 2 else [expected["nodes"][2]])


class ErrorObserver:
    def __init__(self):
        self.messages = []

    def __call__(self, caller, event):
        self.messages.append(event)


def read_with_vtk(path):
    ext = os.path.splitext(path)[1]
    if ext == ".vtk":
        reader = vtk.vtkDataSetReader()
        reader.ReadAllScalarsOn()
        reader.ReadAllFieldsOn()
    elif ext == ".vti":
        reader = vtk.vtkXMLImageDataReader()
    else:
        reader = vtk.vtkXMLRectilinearGridReader()
    errors = ErrorObserver()
    reader.AddObserver("ErrorEvent", errors)
    reader.SetFileName(path)
    reader.Update()
    check(not errors.messages, f"{path}: VTK reported errors")
    return reader.GetOutput()


def axis_coordinates(data, axis):
    dims = data.GetDimensions()
    stride = [1, dims[0], dims[0] * dims[1]][axis]
    return [data.GetPoint(i * stride)[axis] for i in range(dims[axis])]


def array_values(array, component=0):
    return [array.GetComponent(t, component) for t in range(array.GetNumberOfTuples())]


def check_vamir_file(path):
    case, format_name, layout = os.path.basename(path).rsplit(".", 1)[0].split("__")
    expected = sample(case)
    data = read_with_vtk(path)
    nodes = vtk_nodes(expected)
    check(tuple(data.GetDimensions()) == tuple(len(n) for n in nodes),
          f"{path}: VTK finds dimensions {data.GetDimensions()}")
    for axis in range(3):
        check(close(axis_coordinates(data, axis), nodes[axis]), f"{path}: axis {axis} coordinates differ")
    cells = data.GetCellData()
    names = sorted(cells.GetArrayName(i) for i in range(cells.GetNumberOfArrays()))
    columns = list(zip(*expected["fractions"]))
    if layout == "multi_component":
        check(names == ["fractions", "temperature"], f"{path}: VTK finds arrays {names}")
        fractions = cells.GetArray("fractions")
        if fractions is None:
            return
        check(fractions.GetNumberOfComponents() == 3, f"{path}: 'fractions' has the wrong width")
        check([fractions.GetComponentName(k) for k in range(3)] == MATERIALS,
              f"{path}: component names {[fractions.GetComponentName(k) for k in range(3)]}")
        for m in range(3):
            check(close(array_values(fractions, m), columns[m], 0), f"{path}: component {m} differs")
    else:
        wanted = sorted(["vf_" + m for m in MATERIALS] + ["temperature"])
        check(names == wanted, f"{path}: VTK finds arrays {names}")
        for m, material in enumerate(MATERIALS):
            array = cells.GetArray("vf_" + material)
            check(array is not None and close(array_values(array), columns[m], 0),
                  f"{path}: array vf_{material} differs")
    temperature = cells.GetArray("temperature")
    check(temperature is not None and close(array_values(temperature), expected["temperature"], 0),
          f"{path}: temperature differs")


def vtk_array(name, columns, scalar_type, component_names=None):
    array = vtk.vtkDoubleArray() if scalar_type == "double" else (
        vtk.vtkFloatArray() if scalar_type == "float" else vtk.vtkIntArray())
    array.SetName(name)
    array.SetNumberOfComponents(len(columns))
    array.SetNumberOfTuples(len(columns[0]))
    for t in range(len(columns[0])):
        for k, column in enumerate(columns):
            array.SetComponent(t, k, column[t])
    for k, component in enumerate(component_names or []):
        array.SetComponentName(k, component)
    return array


def vtk_dataset(case, layout, scalar_type):
    """The sample case as a VTK dataset, with extra fields a simulation might carry."""
    expected = sample(case)
    nodes = vtk_nodes(expected)
    if case.startswith("uniform"):
        data = vtk.vtkImageData()
        data.SetDimensions(*[len(n) for n in nodes])
        data.SetOrigin(*[n[0] for n in nodes])
        data.SetSpacing(*[(n[1] - n[0]) if len(n) > 1 else 1.0 for n in nodes])
    else:
        data = vtk.vtkRectilinearGrid()
        data.SetDimensions(*[len(n) for n in nodes])
        data.SetXCoordinates(vtk_array("x", [nodes[0]], "double"))
        data.SetYCoordinates(vtk_array("y", [nodes[1]], "double"))
        data.SetZCoordinates(vtk_array("z", [nodes[2]], "double"))
    cells = data.GetCellData()
    columns = [list(c) for c in zip(*expected["fractions"])]
    n = len(expected["temperature"])
    if layout == "multi_component":
        cells.AddArray(vtk_array("fractions", columns, scalar_type, MATERIALS))
        cells.AddArray(vtk_array("velocity", [[1.0] * n, [2.0] * n, [float(c) for c in range(n)]], "double"))
    else:
        for m, material in enumerate(MATERIALS):
            cells.AddArray(vtk_array("vf_" + material, [columns[m]], scalar_type))
        cells.SetActiveScalars("vf_water")
        cells.AddArray(vtk_array("region", [[c % 3 for c in range(n)]], "int"))
    cells.AddArray(vtk_array("temperature", [expected["temperature"]], "double"))
    point_data = vtk_array("point_values", [[0.5] * data.GetNumberOfPoints()], "double")
    data.GetPointData().AddArray(point_data)
    return data


def write_with_vtk(data, path, mode=None, compressed=False, header64=False, encode=True):
    if path.endswith(".vtk"):
        writer = vtk.vtkDataSetWriter()
        if mode == "binary":
            writer.SetFileTypeToBinary()
        else:
            writer.SetFileTypeToASCII()
    else:
        writer = vtk.vtkXMLImageDataWriter() if path.endswith(".vti") else vtk.vtkXMLRectilinearGridWriter()
        {"ascii": writer.SetDataModeToAscii, "binary": writer.SetDataModeToBinary,
         "appended": writer.SetDataModeToAppended}[mode]()
        writer.SetEncodeAppendedData(1 if encode else 0)
        if compressed:
            writer.SetCompressorTypeToZLib()
        else:
            writer.SetCompressorTypeToNone()
        if header64:
            writer.SetHeaderTypeToUInt64()
        else:
            writer.SetHeaderTypeToUInt32()
    writer.SetInputData(data)
    writer.SetFileName(path)
    check(writer.Write() == 1, f"{path}: VTK could not write it")


def check_vtk_file(path, case, layout, scalar_type):
    result = subprocess.run([TOOL, "read", path], capture_output=True, text=True)
    if result.returncode != 0:
        FAILURES.append(f"{path}: vamir could not read it: {result.stderr.strip()}")
        return
    got = json.loads(result.stdout)
    expected = sample(case)
    check(got["dimension"] == expected["dimension"], f"{path}: dimension {got['dimension']}")
    for axis in range(3):
        check(close(got["nodes"][axis], expected["nodes"][axis]), f"{path}: axis {axis} nodes differ")
    check(sorted(got["materials"]) == sorted(MATERIALS), f"{path}: materials {got['materials']}")
    tolerance = 1e-7 if scalar_type == "float" else 0
    for m, material in enumerate(MATERIALS):
        if material not in got["materials"]:
            continue
        column = [row[got["materials"].index(material)] for row in got["fractions"]]
        check(close(column, [row[m] for row in expected["fractions"]], tolerance),
              f"{path}: fractions of {material} differ")
    fields = got["fields"]
    wanted = {"temperature"} | ({"velocity_0", "velocity_1", "velocity_2"} if layout == "multi_component"
                                else {"region"})
    check(set(fields) == wanted, f"{path}: fields {sorted(fields)}")
    check(close(fields.get("temperature", []), expected["temperature"], 0), f"{path}: temperature differs")


def main():
    with tempfile.TemporaryDirectory() as directory:
        listing = subprocess.run([TOOL, "write", directory], capture_output=True, text=True, check=True)
        written = listing.stdout.split()
        check(len(written) == 2 * (2 * 8 + 2 * 5), f"vamir wrote {len(written)} files")
        for path in written:
            check_vamir_file(path)

        count = 0
        for case in ["uniform3d", "uniform2d", "rect3d", "rect2d"]:
            for layout in ["array_per_material", "multi_component"]:
                for scalar_type in ["double", "float"]:
                    data = vtk_dataset(case, layout, scalar_type)
                    stem = os.path.join(directory, f"vtk_{case}_{layout}_{scalar_type}")
                    variants = [(".vtk", dict(mode="ascii")), (".vtk", dict(mode="binary"))]
                    ext = ".vti" if case.startswith("uniform") else ".vtr"
                    for mode in ["ascii", "binary", "appended"]:
                        for compressed in [False, True]:
                            for header64 in [False, True]:
                                variants.append((ext, dict(mode=mode, compressed=compressed, header64=header64)))
                    variants.append((ext, dict(mode="appended", encode=False)))
                    variants.append((ext, dict(mode="appended", encode=False, compressed=True, header64=True)))
                    for i, (suffix, options) in enumerate(variants):
                        path = f"{stem}_{i}{suffix}"
                        write_with_vtk(data, path, **options)
                        check_vtk_file(path, case, layout, scalar_type)
                        count += 1
        print(f"checked {len(written)} files written by vamir and {count} written by VTK")
    for failure in FAILURES:
        print("FAIL:", failure)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
