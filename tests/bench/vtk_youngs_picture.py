"""A picture of the filter's 2D pieces beside the fractions they were made from, to see that
each material lies where its fraction is (vtk_youngs_bench.py --picture).

Left: each cell coloured by the fraction-weighted blend of the material colours. Right: every
piece of the filter's output filled with its material's colour, pixel by pixel (a pixel belongs
to a convex polygon when it lies left of every edge of its counter-clockwise boundary). Cell
edges are drawn in grey; y is up.
"""
import numpy as np
import vtk
from vtk.util import numpy_support as ns

COLOURS = [(40, 110, 230), (245, 245, 245), (230, 180, 40), (120, 20, 30), (60, 170, 80)]
GRID = (170, 170, 170)


def fractions_panel(problem, scale):
    nx, ny, _ = problem.cells
    rgb = np.zeros((ny, nx, 3))
    for m, f in enumerate(np.clip(problem.fractions, 0, 1)):
        rgb += f.reshape(ny, nx)[..., None] * np.asarray(COLOURS[m % len(COLOURS)], float)
    return np.clip(rgb, 0, 255).astype(np.uint8).repeat(scale, 0).repeat(scale, 1)


def pieces_panel(problem, pieces, scale):
    nx, ny, _ = problem.cells
    image = np.full((ny * scale, nx * scale, 3), 255, np.uint8)
    h = np.asarray(problem.spacing[:2])
    origin = np.asarray(problem.origin[:2])
    centres = (np.arange(scale) + 0.5) / scale
    for m, piece in enumerate(pieces):
        if piece.polygons is None:
            continue
        conn, offsets, source = piece.polygons
        colour = COLOURS[m % len(COLOURS)]
        for c in range(len(source)):
            cell = int(source[c])
            i, j = cell % nx, cell // nx
            corners = (piece.points[conn[offsets[c]:offsets[c + 1]], :2] - origin) / h
            u = i + centres[None, :]
            v = j + centres[:, None]
            a, b = corners, np.roll(corners, -1, axis=0)
            area = np.sum(a[:, 0] * b[:, 1] - b[:, 0] * a[:, 1])
            inside = np.ones((scale, scale), bool)
            for p, q in zip(a, b):
                side = (q[0] - p[0]) * (v - p[1]) - (q[1] - p[1]) * (u - p[0])
                inside &= side * np.sign(area) >= 0
            block = image[j * scale:(j + 1) * scale, i * scale:(i + 1) * scale]
            block[inside] = colour
    return image


def draw(problem, pieces, path, scale=8):
    left = fractions_panel(problem, scale)
    right = pieces_panel(problem, pieces, scale)
    for panel in (left, right):
        panel[::scale, :] = GRID
        panel[:, ::scale] = GRID
    gap = np.full((left.shape[0], 2 * scale, 3), 255, np.uint8)
    picture = np.ascontiguousarray(np.concatenate([left, gap, right], axis=1))
    rows, cols, _ = picture.shape
    image = vtk.vtkImageData()
    image.SetDimensions(cols, rows, 1)
    # Row 0 of a VTK image is its bottom, as j = 0 is the bottom of the field.
    image.GetPointData().SetScalars(ns.numpy_to_vtk(picture.reshape(-1, 3), deep=True,
                                                    array_type=vtk.VTK_UNSIGNED_CHAR))
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
