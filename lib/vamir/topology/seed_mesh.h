#pragma once
// The seed interface mesh: the "blocky" faces between the Seed's subcells of different labels,
// the union of every topology stage's output with degenerate faces discarded (paper section 4),
// which the active interface then smooths (section 5).
#include "vamir/reconstruction.h"
#include "vamir/topology/seed.h"

namespace vamir::inline topology {

/// The seed mesh of `seed`, in world units: one face for every face of the subcell lattice that
/// separates two different labels, the domain boundary included (outside_material beyond it).
///
/// - The subcell lattice: subcell s (0..D-1) of cell i along an axis is global subcell i*D + s;
///   lattice node g along an axis lies at x_i + (s/D) (x_{i+1} - x_i) with i = g/D, s = g - i*D
///   (the last node at the grid's last coordinate), so non-uniform rectilinear grids work. In 2D
///   there is one layer: z = 0.
/// - Faces: a face perpendicular to axis a between subcells g - e_a and g has its normal along
/// +e_a:
///   front = label of g, back = label of g - e_a. 3D: each square becomes the two triangles
///   (o, o+e_b, o+e_b+e_c) and (o, o+e_b+e_c, o+e_c), b = a+1, c = a+2 (mod 3), o its lowest
///   corner. 2D: an x-face is the segment o -> o+e_y, a y-face o+e_x -> o.
/// - Every cell face that is not between two pure cells of the same material is emitted at
///   subcell resolution (D x D squares, or D segments), so faces meet only at shared lattice
///   vertices: no T-junctions, and junctions of three or more materials and diagonal subcell
///   configurations are closed by construction. The inside of a pure region has no faces.
/// - One vertex per lattice node used, numbered in increasing lattice-key order
///   (gx + (NX+1) (gy + (NY+1) gz)); faces are ordered by cell (the grid's cell order), then by
///   axis. The result is the same for any thread count.
///
/// `materials` is left empty (the Seed carries no names).
/// \throw UsageError when the Seed is inconsistent: subdivisions outside 1..64, per-cell arrays
/// whose sizes differ from the grid's cell count, a subcell offset out of range, or a negative
/// label.
Reconstruction seed_mesh(const Seed& seed);

}  // namespace vamir::topology
