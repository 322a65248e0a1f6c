#!/usr/bin/python3
"""A quick picture of a fraction file, for looking at the fields (not part of the corpus).

    render_png.py FILE.vti OUT.png [SCALE]

Each material gets a colour and a cell's colour is the fraction-weighted blend (fractions
clipped to [0, 1] for the picture only). 2D: the whole field, y up. 3D: three panels,
the slices normal to z at a quarter and at three quarters of the depth (x right, y up),
and the fractions averaged along y (a view from above: x right, z up).
"""

import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vti_io import read_vti  # noqa: E402

COLOURS = {"water": (40, 110, 230), "air": (245, 245, 245), "oil": (230, 180, 40),
           "mercury": (120, 20, 30), "liquid": (40, 110, 230), "bubble": (245, 245, 245)}
SPARE = [(200, 60, 60), (60, 170, 80), (140, 80, 190), (30, 30, 30)]


def blend(fractions, index):
    rgb = 0.0
    spare = iter(SPARE)
    for name, v in fractions:
        colour = np.array(COLOURS.get(name) or next(spare), dtype=float)
        rgb = rgb + np.clip(v[index], 0, 1)[..., None] * colour
    return np.clip(rgb, 0, 255).astype(np.uint8)           # (rows=y, cols=x, 3)


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    fractions, _ = read_vti(argv[1])
    scale = int(argv[3]) if len(argv) > 3 else 4
    nz, ny, nx = fractions[0][1].shape
    if nz == 1:
        picture = blend(fractions, (0, slice(None), slice(None)))
    else:
        gap = np.full((ny, 2, 3), 255, np.uint8)
        near = blend(fractions, (nz // 4, slice(None), slice(None)))
        far = blend(fractions, (3 * nz // 4, slice(None), slice(None)))
        above = blend([(m, v.mean(axis=1)[None]) for m, v in fractions],
                      (0, slice(None), slice(None)))                        # z rows, x cols
        above = np.pad(above, ((0, max(ny - nz, 0)), (0, 0), (0, 0)), constant_values=255)
        picture = np.concatenate([near, gap, far, gap, above[:ny]], axis=1)
    picture = picture.repeat(scale, axis=0).repeat(scale, axis=1)
    h, w, _ = picture.shape
    image = vtk.vtkImageData()
    image.SetDimensions(w, h, 1)
    # VTK images have row 0 at the bottom, as the fields have j = 0 at the bottom
    data = numpy_support.numpy_to_vtk(picture.reshape(-1, 3), deep=True,
                                      array_type=vtk.VTK_UNSIGNED_CHAR)
    image.GetPointData().SetScalars(data)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(argv[2])
    writer.SetInputData(image)
    writer.Write()


if __name__ == "__main__":
    main(sys.argv)
