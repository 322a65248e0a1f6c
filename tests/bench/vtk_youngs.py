"""VTK's vtkYoungsMaterialInterface (python3-vtk9) driven the way it needs to be, and its output
measured: the library part of vtk_youngs_bench.py.

The filter computes no normals and takes any cells: it must be given
- explicit VTK_QUAD (2D) or VTK_HEXAHEDRON (3D) cells, points in VTK's order (counter-clockwise
  quad; the hexahedron's bottom quad, then its top): the implicit cells of an image are
  VTK_PIXEL / VTK_VOXEL, whose point order it does not expect;
- per material a cell array of its fraction and a 3-component cell array of its interface normal.
The fractions given are those vamir reads and cuts (Problem.repaired: the solver's values a
little outside [0, 1] clipped, sums rescaled to 1), so that both cut the same numbers; with
the values as written the normals differ where a neighbour was clipped.
The normal given here is vamir's PLIC normal (lib/vamir/baselines/plic.h): minus the Youngs
gradient of the fraction, the 2^dim corner gradients of the 3^dim neighbourhood (the nearest
cell standing in outside the domain) averaged, i.e. the 1-2-1 weighted stencil on a uniform
grid; normalised, 0 where the gradient vanishes. The filter keeps the material on the side the
normal points away from (checked by tests/bench/vtk_youngs_bench.py --quick).
Materials are cut in ascending index, each with its own normal, from what the earlier ones left
(no ordering array: the filter sorts materials stably by it, so every key 0 keeps the index
order; OnionPeel off, since on it reuses the first material's normal for all of them), as
vamir's PLIC does.
"""
import itertools

import numpy as np
import vtk
from vtk.util import numpy_support as ns

# The filter ignores a fraction at or below its range's lower end and takes a whole cell (what
# is left of it) for a material above its upper end. CUT_ALL cuts every fraction vamir's PLIC
# cuts but the solver's specks below 1e-9; VTK_DEFAULT is the filter's own, which drops every
# fraction below 1%. A fraction of exactly 1 must lie above the upper end: the filter finds no
# cut at 1 and drops the material.
CUT_ALL = (1e-9, 1 - 1e-9)
VTK_DEFAULT = (0.01, 0.99)
MIXED = 1e-6  # vamir's mixed_threshold (lib/vamir/limits.h)


class Problem:
    """A uniform lattice of cells and one fraction per material and cell (i + nx*(j + ny*k))."""

    def __init__(self, names, fractions, cells, spacing, origin):
        self.names = list(names)
        self.fractions = np.asarray(fractions, dtype=float)  # (materials, cells)
        self.cells = tuple(int(n) for n in cells)            # (nx, ny, nz); nz = 1 in 2D
        self.dim = 3 if self.cells[2] > 1 else 2
        self.spacing = tuple(float(h) for h in spacing)
        self.origin = tuple(float(o) for o in origin)

    @property
    def cell_count(self):
        return self.cells[0] * self.cells[1] * self.cells[2]

    @property
    def cell_volume(self):
        return float(np.prod(self.spacing[:self.dim]))

    def grid(self, m):
        """Material m's fractions as an array indexed (k, j, i), or (j, i) in 2D."""
        nx, ny, nz = self.cells
        shape = (nz, ny, nx) if self.dim == 3 else (ny, nx)
        return self.fractions[m].reshape(shape)

    def repaired(self):
        """The fractions vamir scores against (lib/vamir/validate.h): clipped to [0, 1], a cell
        whose sum is off 1 by more than 4 machine epsilons rescaled to sum 1."""
        f = np.clip(self.fractions, 0, 1)
        total = f.sum(axis=0)
        off = np.abs(total - 1) > 4 * np.finfo(float).eps
        f[:, off] /= total[off]
        return f


def read_vti(path):
    """A corpus file (VTK XML ImageData with one cell array vf_<material> per material), its
    fractions repaired as vamir's readers repair them (Problem.repaired)."""
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    extent = image.GetExtent()
    cells = [max(extent[2 * a + 1] - extent[2 * a], 1) for a in range(3)]
    data = image.GetCellData()
    names, fractions = [], []
    for a in range(data.GetNumberOfArrays()):
        name = data.GetArrayName(a)
        if name.startswith("vf_"):
            names.append(name[3:])
            fractions.append(ns.vtk_to_numpy(data.GetArray(a)).astype(float))
    spacing = image.GetSpacing()
    origin = [image.GetOrigin()[a] + extent[2 * a] * spacing[a] for a in range(3)]
    problem = Problem(names, fractions, cells, spacing, origin)
    problem.fractions = problem.repaired()
    return problem


def youngs_normals(problem, m):
    """Per cell, minus the unit Youngs gradient of material m's fraction (0 where it is 0), as
    vamir's PLIC computes it; an array (cells, 3) of x, y, z components."""
    dim = problem.dim
    f = np.pad(problem.grid(m), 1, mode="edge")  # the nearest cell outside the domain
    inner = list(reversed(problem.cells[:dim]))  # numpy axis order: (k,) j, i
    gradient = []
    for a in range(dim):
        ax = dim - 1 - a  # x is the last numpy axis
        # The gradient at each node from the 2^dim cells around it.
        node = 0.0
        for o in itertools.product((0, 1), repeat=dim):
            part = f[tuple(slice(o[b], o[b] + inner[b] + 1) for b in range(dim))]
            node = node + (part if o[ax] else -part)
        node = node / (2 ** (dim - 1) * problem.spacing[a])
        # The cell's gradient: the mean over its 2^dim corners.
        cell = 0.0
        for c in itertools.product((0, 1), repeat=dim):
            cell = cell + node[tuple(slice(c[b], c[b] + inner[b]) for b in range(dim))]
        gradient.append((cell / 2 ** dim).reshape(-1))
    g = np.zeros((problem.cell_count, 3))
    g[:, :dim] = np.stack(gradient, axis=1)
    length = np.linalg.norm(g, axis=1)
    n = np.zeros_like(g)
    defined = length > 0
    n[defined] = -g[defined] / length[defined, None]
    return n


def lattice_grid(problem):
    """The unstructured grid of explicit quads / hexahedra over the problem's lattice."""
    nx, ny, nz = problem.cells
    dim = problem.dim
    pz = nz + 1 if dim == 3 else 1
    i, j, k = np.meshgrid(np.arange(nx + 1), np.arange(ny + 1), np.arange(pz), indexing="ij")
    xyz = np.stack([i.ravel(order="F"), j.ravel(order="F"), k.ravel(order="F")], axis=1)
    points = np.asarray(problem.origin) + xyz * np.asarray(problem.spacing)
    if dim == 2:
        points[:, 2] = 0.0
    ci, cj, ck = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    ci, cj, ck = (a.ravel(order="F") for a in (ci, cj, ck))  # cell order i + nx*(j + ny*k)

    def p(di, dj, dk):
        return (ci + di) + (nx + 1) * ((cj + dj) + (ny + 1) * (ck + dk))

    quad = [(0, 0), (1, 0), (1, 1), (0, 1)]  # counter-clockwise seen from +z
    corners = [p(a, b, 0) for a, b in quad]
    if dim == 3:
        corners += [p(a, b, 1) for a, b in quad]
    connectivity = np.stack(corners, axis=1).astype(np.int64)
    n = len(corners)
    offsets = np.arange(0, n * (problem.cell_count + 1), n, dtype=np.int64)
    cells = vtk.vtkCellArray()
    cells.SetData(ns.numpy_to_vtkIdTypeArray(offsets, deep=True),
                  ns.numpy_to_vtkIdTypeArray(connectivity.ravel(), deep=True))
    grid = vtk.vtkUnstructuredGrid()
    vtk_points = vtk.vtkPoints()
    vtk_points.SetData(ns.numpy_to_vtk(points, deep=True))
    grid.SetPoints(vtk_points)
    grid.SetCells(vtk.VTK_HEXAHEDRON if dim == 3 else vtk.VTK_QUAD, cells)
    return grid


def add_cell_array(grid, name, values, array_type=None):
    array = ns.numpy_to_vtk(np.ascontiguousarray(values), deep=True, array_type=array_type)
    array.SetName(name)
    grid.GetCellData().AddArray(array)


def youngs_filter(problem, fraction_range=CUT_ALL):
    """The filter over the problem's lattice with the problem's fractions and Youngs normals
    (read_vti gives the repaired fractions)."""
    grid = lattice_grid(problem)
    add_cell_array(grid, "cell_id", np.arange(problem.cell_count, dtype=np.int64),
                   vtk.VTK_ID_TYPE)
    blocks = vtk.vtkMultiBlockDataSet()
    blocks.SetNumberOfBlocks(1)
    blocks.SetBlock(0, grid)
    youngs = vtk.vtkYoungsMaterialInterface()
    youngs.SetInputData(blocks)
    youngs.SetNumberOfMaterials(len(problem.names))
    for m, name in enumerate(problem.names):
        add_cell_array(grid, "vf_" + name, problem.fractions[m])
        add_cell_array(grid, "normal_" + name, youngs_normals(problem, m))
        youngs.SetMaterialVolumeFractionArray(m, "vf_" + name)
        youngs.SetMaterialNormalArray(m, "normal_" + name)
    youngs.SetUseFractionAsDistance(False)
    youngs.SetFillMaterial(True)  # the material's part of each cell, not only the interface
    youngs.SetOnionPeel(False)
    youngs.SetInverseNormal(False)
    youngs.SetVolumeFractionRange(*fraction_range)
    return youngs


class Warnings:
    """Counts the filter's warnings (2D: one per material it finds no cut for in a cell; 3D
    failures are silent) and keeps VTK's messages off the terminal."""

    def __init__(self, youngs):
        self.count = 0
        youngs.AddObserver("WarningEvent", self._seen)
        # VTK 9 prints through its logger; its triangulation's own complaints are not counted.
        vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)

    def _seen(self, caller, event):
        self.count += 1


def material_grid(output, m):
    """Material m's unstructured grid in the filter's output, or None when it has no cells."""
    block = output.GetBlock(m)
    for d in range(block.GetNumberOfBlocks() if block else 0):
        grid = block.GetBlock(d)
        if grid is not None and grid.GetNumberOfCells() > 0:
            return grid
    return None


def cell_arrays(grid):
    """Connectivity, offsets, cell types and source cell ids of a VTK 9 unstructured grid."""
    cells = grid.GetCells()
    return (ns.vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64),
            ns.vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64),
            ns.vtk_to_numpy(grid.GetCellTypesArray()),
            ns.vtk_to_numpy(grid.GetCellData().GetArray("cell_id")).astype(np.int64))


class Pieces:
    """One material's output measured: per source cell its volume and centroid, and the closed,
    outward-oriented boundary of each piece (2D: segments; 3D: triangles and quads)."""

    def __init__(self, cell_count):
        self.volume = np.zeros(cell_count)
        self.moment = np.zeros((cell_count, 3))  # volume * centroid
        self.count = np.zeros(cell_count, dtype=np.int64)
        self.points = np.zeros((0, 3))
        self.faces = []  # arrays of point indices, one face per row
        self.corner_cell = np.zeros(0, dtype=np.int64)  # per corner of a piece: its cell
        self.corner_xyz = np.zeros((0, 3))              # and its position
        self.polygons = None  # 2D: (connectivity, offsets, cell) of the filter's polygons

    def centroid(self):
        with np.errstate(invalid="ignore", divide="ignore"):
            return self.moment / self.volume[:, None]


def pieces_2d(grid, cell_count):
    """Polygons (VTK_POLYGON cut pieces and VTK_QUAD whole cells): areas by the shoelace
    formula, each boundary turned counter-clockwise (outward for vamir's 2D regions)."""
    conn, offsets, _, source = cell_arrays(grid)
    p = ns.vtk_to_numpy(grid.GetPoints().GetData())
    nxt = np.arange(1, len(conn) + 1)
    nxt[offsets[1:] - 1] = offsets[:-1]  # each polygon's last point closes on its first
    a, b = conn, conn[nxt]
    cross = p[a, 0] * p[b, 1] - p[b, 0] * p[a, 1]
    area2 = np.add.reduceat(cross, offsets[:-1])
    cx = np.add.reduceat((p[a, 0] + p[b, 0]) * cross, offsets[:-1]) / 6
    cy = np.add.reduceat((p[a, 1] + p[b, 1]) * cross, offsets[:-1]) / 6
    out = Pieces(cell_count)
    np.add.at(out.volume, source, np.abs(area2) / 2)
    moment = np.stack([cx, cy, np.zeros_like(cx)], axis=1) * np.sign(area2)[:, None]
    np.add.at(out.moment, source, moment)
    np.add.at(out.count, source, 1)
    clockwise = np.repeat(area2 < 0, np.diff(offsets))
    segments = np.stack([np.where(clockwise, b, a), np.where(clockwise, a, b)], axis=1)
    out.points, out.faces = p, [segments]
    out.corner_cell, out.corner_xyz = np.repeat(source, np.diff(offsets)), p[conn]
    out.polygons = (conn, offsets, source)
    return out


# Outward faces of a VTK hexahedron (bottom quad 0-3 counter-clockwise from +z, top 4-7).
HEX_FACES = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def unshared(faces):
    """The faces whose point set no other face of the list has: two cells' copies of a face they
    share (opposite orientations) cancel, leaving each region's boundary."""
    key = np.sort(faces, axis=1)
    _, inverse, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    return faces[counts[inverse.ravel()] == 1]


def pieces_3d(grid, cell_count):
    """Whole cells (VTK_HEXAHEDRON) and cut pieces (VTK_CONVEX_POINT_SET), the latter split into
    tetrahedra by VTK's own triangulation: volumes and centroids from the tetrahedra, the
    boundary of each piece from its tetrahedra's faces that no other tetrahedron shares."""
    conn, offsets, types, source = cell_arrays(grid)
    p = ns.vtk_to_numpy(grid.GetPoints().GetData())
    out = Pieces(cell_count)
    out.points = p
    whole = types == vtk.VTK_HEXAHEDRON
    if whole.any():
        hexes = conn[offsets[:-1][whole][:, None] + np.arange(8)]
        h = 1.0
        for a in range(3):
            h *= np.ptp(p[hexes][:, :, a], axis=1)
        np.add.at(out.volume, source[whole], h)
        np.add.at(out.moment, source[whole], h[:, None] * p[hexes].mean(axis=1))
        np.add.at(out.count, source[whole], 1)
        quads = np.concatenate([hexes[:, list(f)] for f in HEX_FACES])
        out.faces.append(unshared(quads))
        out.corner_cell = np.repeat(source[whole], 8)
        out.corner_xyz = p[hexes].reshape(-1, 3)
    cut = np.flatnonzero(~whole)
    if len(cut):
        ids = vtk.vtkIdList()
        for c in cut:
            ids.InsertNextId(int(c))
        extract = vtk.vtkExtractCells()
        extract.SetInputData(grid)
        extract.SetCellList(ids)
        tetrahedra = vtk.vtkDataSetTriangleFilter()
        tetrahedra.SetInputConnection(extract.GetOutputPort())
        tetrahedra.TetrahedraOnlyOn()
        tetrahedra.Update()
        tets_grid = tetrahedra.GetOutput()
        tconn, toff, _, tsource = cell_arrays(tets_grid)
        tp = ns.vtk_to_numpy(tets_grid.GetPoints().GetData())
        tets = tconn.reshape(-1, 4)
        six = np.einsum("ij,ij->i", tp[tets[:, 1]] - tp[tets[:, 0]],
                        np.cross(tp[tets[:, 2]] - tp[tets[:, 0]], tp[tets[:, 3]] - tp[tets[:, 0]]))
        negative = six < 0
        tets[negative] = tets[negative][:, [0, 2, 1, 3]]  # every tetrahedron positive
        v = np.abs(six) / 6
        np.add.at(out.volume, tsource, v)
        np.add.at(out.moment, tsource, v[:, None] * tp[tets].mean(axis=1))
        np.add.at(out.count, source[cut], 1)
        triangles = np.concatenate([tets[:, [0, 2, 1]], tets[:, [0, 1, 3]],
                                    tets[:, [0, 3, 2]], tets[:, [1, 2, 3]]])
        # The tetrahedra's points are numbered apart from the grid's: append them.
        out.faces.append(unshared(triangles) + len(out.points))
        out.points = np.concatenate([out.points, tp])
        out.corner_cell = np.concatenate([out.corner_cell, np.repeat(tsource, 4)])
        out.corner_xyz = np.concatenate([out.corner_xyz, tp[tets].reshape(-1, 3)])
    return out


def measure(output, problem):
    """Pieces of every material of the filter's output (a Pieces with nothing where none)."""
    result = []
    for m in range(len(problem.names)):
        grid = material_grid(output, m)
        if grid is None:
            result.append(Pieces(problem.cell_count))
        elif problem.dim == 2:
            result.append(pieces_2d(grid, problem.cell_count))
        else:
            result.append(pieces_3d(grid, problem.cell_count))
    return result


def write_region(pieces, dim, path):
    """One material's closed boundary as VTK XML polydata, the region file `vamir score
    --region` reads (2D: lines; 3D: polygons), coordinates in double precision."""
    poly = vtk.vtkPolyData()
    points = vtk.vtkPoints()
    points.SetDataTypeToDouble()
    points.SetData(ns.numpy_to_vtk(np.ascontiguousarray(pieces.points, dtype=float), deep=True))
    poly.SetPoints(points)
    connectivity = np.concatenate([f.ravel() for f in pieces.faces] or [np.zeros(0, np.int64)])
    sizes = np.concatenate([np.full(len(f), f.shape[1]) for f in pieces.faces] or [np.zeros(0)])
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    cells = vtk.vtkCellArray()
    cells.SetData(ns.numpy_to_vtkIdTypeArray(offsets, deep=True),
                  ns.numpy_to_vtkIdTypeArray(connectivity.astype(np.int64), deep=True))
    (poly.SetLines if dim == 2 else poly.SetPolys)(cells)
    writer = vtk.vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(poly)
    writer.SetDataModeToBinary()
    if not writer.Write():
        raise OSError(f"{path}: could not be written")
