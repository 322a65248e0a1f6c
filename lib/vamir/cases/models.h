#pragma once
// The model geometries of the analytic cases (paper section 6), in one place, so that the
// generators and the tests that check their totals against closed forms share one definition.
// World units: the unit square or cube unless a model states otherwise.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/cases/measure.h"
#include "vamir/cases/polytope.h"
#include "vamir/grid.h"
#include "vamir/vec.h"

namespace vamir::inline cases::models {

// sphere-box (Fig. 10, top): materials empty, box, sphere; the sphere wins where they overlap.
inline constexpr Box sphere_box_box{{0.2, 0.2, 0.2}, {0.6, 0.6, 0.6}};
inline constexpr Vec3 sphere_box_centre{0.6, 0.6, 0.6};
inline constexpr double sphere_box_radius = 0.2;

// spheres (Fig. 10, bottom): five concentric spheres; material i in 1..5 is the shell between
// radii[i - 2] (0 for i = 1) and radii[i - 1]; material 0 is the empty space around them.
inline constexpr Vec3 spheres_centre{0.5, 0.5, 0.5};
inline constexpr std::array<double, 5> spheres_radii = {1 / 13.0, 2.25 / 13, 3.5 / 13, 4.75 / 13,
                                                        6 / 13.0};

// bubble (after Fig. 7): a gas bubble just below the free surface of a liquid; gas fills the
// bubble and the space above the surface (material 0), liquid the rest (material 1). The liquid
// film over the bubble is surface_z - (centre.z + radius) = 0.02 thick (1.28 cells at 64^3).
inline constexpr Vec3 bubble_centre{0.5, 0.5, 0.45};
inline constexpr double bubble_radius = 0.25;
inline constexpr double bubble_surface_z = 0.72;

// junction (Fig. 6, bottom): two disks whose circles cross near the centre of the unit square,
// inside a cell of the default 20 x 20 grid (as in the paper, where the centre cell holds four
// materials), so that four materials meet there: outside both (0), in the first only (1), in the
// second only (2), in both (3). Their second crossing lies outside the square.
inline constexpr Vec3 junction_point{0.515, 0.52, 0};
std::array<Disk, 2> junction_disks();

// heightfield (after Fig. 8): water (material 0) over ground (material 1) below the terrain
// z = h(x, y) in the box [0, 1]^2 x [0, heightfield_depth], on a rectilinear grid of N x N x 10
// cells (N = 258 by default) whose z layers thicken upwards: z_k = depth (k / 10)^1.5. The
// terrain is the piecewise-linear interpolant of heightfield_terrain at the grid's nodes on the
// triangles that split every footprint along its (i, j)-(i+1, j+1) diagonal; the fractions are
// exact for that surface.
inline constexpr double heightfield_depth = 0.1;
inline constexpr int heightfield_layers = 10;
/// A smooth terrain of Gaussian bumps and a depression, within (0.1, 0.9) x depth.
double heightfield_terrain(double x, double y);
std::vector<double> heightfield_z_nodes();

// swirler (after Fig. 9): one quarter of a low-swirl burner about the z axis (x = y = 0), lower
// half: a cylindrical shell, a thin ring (the centre body's rim) holding a perforated screen, and
// angled flat blades between the ring and the shell. Solid is material 1, gas material 0.
struct SwirlerModel {
  double shell_inner = 0.80, shell_outer = 0.86, shell_bottom = 0.1, shell_top = 1.0;
  double ring_inner = 0.45, ring_outer = 0.46, ring_bottom = 0.5, ring_top = 0.7;
  int blades = 12;                 ///< around the full circle, at azimuths (k + 1/2) 360 / blades
  double blade_thickness = 0.008;  ///< half a cell at 64^3
  double blade_angle = 0.6108652;  ///< 35 degrees between a blade and the axis
  /// Blades end at the sides of a polygon inscribed in the shell's inner circle and outside one
  /// circumscribed about the ring, so they never overlap the walls; gaps are at most
  /// R (1 - cos(pi / sides)) = 7.6e-6.
  int wall_polygon_sides = 720;
  double screen_bottom = 0.64, screen_top = 0.652;  ///< the screen fills r < ring_inner
  double hole_radius = 0.013, hole_pitch = 0.04;    ///< holes on a square lattice, offset half
  double hole_margin = 0.01;                        ///< holes keep this distance from the ring
};
inline constexpr SwirlerModel swirler_model{};

/// One blade: the convex `hull` (its slab, height range, side of the axis and the nearby sides of
/// the polygon inscribed in the shell) minus its part inside `ring_sides` (the nearby sides of the
/// polygon circumscribed about the ring). `bounds` contains the hull.
struct SwirlerBlade {
  std::vector<HalfSpace> hull;
  std::vector<HalfSpace> ring_sides;
  Box bounds;
};
std::vector<SwirlerBlade> swirler_blades(const SwirlerModel& model);
/// The screen's holes: the lattice disks that keep hole_margin from the ring, in the quadrant.
std::vector<Disk> swirler_holes(const SwirlerModel& model);

// voronoi: the Voronoi regions of K random sites in the unit cube; material i is site i's region.
/// The sites: coordinates (bits of std::mt19937_64(seed)) >> 11, times 2^-53, so they are the
/// same on every platform.
std::vector<Vec3> voronoi_sites(int count, std::uint64_t seed);

// letter-a (Fig. 6, top): the glyph 'A' of DejaVu Serif, scaled so its larger side spans 0.9 and
// centred in the unit square.
inline constexpr const char* letter_font_file = "/usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf";
/// Closed polygons (x, y, 0) whose winding number is 1 inside the letter and 0 elsewhere; the
/// counter is a contour of opposite orientation. Curved outline pieces (none in this glyph) are
/// flattened to within 1e-10. \throw InputError when the font file is missing or unreadable.
std::vector<std::vector<Vec3>> letter_a_outline(const std::string& font_file = letter_font_file);

}  // namespace vamir::cases::models
