"""Writing vamir fraction files (VTK XML ImageData, one Float64 cell array per material).

The fractions are written as they come, with no clipping and no renormalisation: solver
output that is slightly out of [0, 1], or whose sum is slightly off 1, stays so.
"""

import numpy as np
import vtk
from vtk.util import numpy_support


def write_vti(path, fractions, spacing, origin=(0.0, 0.0, 0.0)):
    """fractions: list of (material name, array of shape (nz, ny, nx)) -- cell (i, j, k)
    at [k, j, i], so the flattened order is i + nx*(j + ny*k). A 2D problem has nz == 1
    and is written with one point along z (WholeExtent 0 nx 0 ny 0 0)."""
    nz, ny, nx = fractions[0][1].shape
    image = vtk.vtkImageData()
    if nz == 1:
        image.SetExtent(0, nx, 0, ny, 0, 0)
    else:
        image.SetExtent(0, nx, 0, ny, 0, nz)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    for name, values in fractions:
        if values.shape != (nz, ny, nx):
            raise ValueError(f"{name}: shape {values.shape}, expected {(nz, ny, nx)}")
        flat = np.ascontiguousarray(values, dtype=np.float64).reshape(-1)
        array = numpy_support.numpy_to_vtk(flat, deep=True, array_type=vtk.VTK_DOUBLE)
        array.SetName(f"vf_{name}")
        image.GetCellData().AddArray(array)
    writer = vtk.vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()          # raw appended binary
    writer.SetCompressorTypeToZLib()
    writer.SetCompressionLevel(9)
    writer.SetHeaderTypeToUInt64()
    if writer.Write() != 1:
        raise RuntimeError(f"vtkXMLImageDataWriter failed on {path}")


def read_vti(path):
    """Returns (list of (material, array (nz, ny, nx))), spacing) of a fraction file."""
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    ex = image.GetExtent()
    nx, ny, nz = ex[1] - ex[0], ex[3] - ex[2], max(ex[5] - ex[4], 1)
    out = []
    cd = image.GetCellData()
    for a in range(cd.GetNumberOfArrays()):
        name = cd.GetArrayName(a)
        if not name.startswith("vf_"):
            continue
        values = numpy_support.vtk_to_numpy(cd.GetArray(a)).astype(np.float64)
        out.append((name[3:], values.reshape(nz, ny, nx)))
    return out, image.GetSpacing()
