#pragma once
// Internal to the baselines: a small polyhedral complex, convex pieces that share one vertex table
// and their facets, cut by planes (PLIC) or by a piecewise linear function (the isosurface's upper
// envelope) so that neighbouring pieces keep sharing vertices and edges exactly. Every piece stays
// closed by construction, with no T-junctions, whatever the rounding: splits are propagated to
// every facet holding the split edge, and a cut facet is the boundary its piece lacks.
#include <cstdint>
#include <span>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/reconstruction.h"
#include "vamir/vec.h"

namespace vamir::inline geometry::detail {

enum class FacetKind : std::uint8_t {
  inner,   ///< between two pieces of the complex
  outer,   ///< on the complex's boundary inside the domain (a cell face, a simplex face)
  domain,  ///< on the complex's boundary and on the domain boundary
  cap,     ///< the bottom or top of a 2D complex, a slab one unit thick in z: never output
};

struct Facet {
  std::uint32_t begin = 0;  ///< first vertex of the loop in PolyComplex::loops
  std::uint32_t size = 0;   ///< loop vertices, counter-clockwise seen from the front
  int back = -1;            ///< the piece behind (the normal points away from it)
  int front = -1;           ///< the piece in front; -1 unless kind is inner
  FacetKind kind = FacetKind::inner;
  /// Outer facets: the material of this part of the complex's boundary as a region of that
  /// face, set from the facet's own vertices only (see PolyComplex::split), so two complexes
  /// sharing the face agree on it bit for bit. Other kinds: unused.
  MaterialId face_material = -1;
};

/// Pieces, points and facets; points may carry `values_per_point` values each, interpolated
/// linearly along split edges (the isosurface's per-material vertex fractions).
class PolyComplex {
 public:
  /// Empties the complex, keeping its storage.
  void clear(int values_per_point);

  std::uint32_t add_point(const Vec3& p, const double* values = nullptr);
  int add_piece(MaterialId material);
  /// `loop` counter-clockwise seen from the front.
  void add_facet(std::span<const std::uint32_t> loop, int back, int front, FacetKind kind,
                 MaterialId face_material = -1);

  /// Splits each of `pieces` by the sign of d (one value per point; the vector grows by one 0
  /// per new point): the part where d <= 0 becomes a new piece of `material`, the rest keeps the
  /// piece. Edges whose end points have strictly opposite signs get a new point where d = 0,
  /// found from the end points in a canonical order (lexicographic by position), so the same edge
  /// in another complex splits at the same point bit for bit. Then:
  /// - a piece without a vertex of d < 0 is left alone;
  /// - a piece without a vertex of d > 0 goes to `material` whole (it keeps its index);
  /// - otherwise its facets go to the new piece where they have a vertex of d < 0 and none of
  ///   d > 0, are split where they have both, and stay otherwise; the new piece is closed by a
  ///   cut facet (inner, back = new piece, front = the old one) made of the edges it lacks.
  /// Outer facets take `material` as face_material exactly where they (or their split part) have
  /// a vertex of d < 0, whatever happens to their piece.
  /// Returns, per entry of `pieces`, the piece holding its d <= 0 part: a new index, the piece
  /// itself (gone whole), or -1 (left alone).
  std::vector<int> split(std::vector<double>& d, std::span<const int> pieces, MaterialId material);

  /// The volume of a piece (divergence theorem over its facets), world units.
  double volume(int piece) const;

  /// The loop of facet f.
  std::span<const std::uint32_t> loop(const Facet& f) const {
    return {loops.data() + f.begin, f.size};
  }

  int values_per_point = 0;
  std::vector<Vec3> points;
  std::vector<double> values;  ///< points.size() * values_per_point
  std::vector<std::uint32_t> loops;
  std::vector<Facet> facets;
  std::vector<MaterialId> material;  ///< per piece

 private:
  struct EdgeSplit {
    std::uint32_t a, b, point;  // a < b
  };
  std::uint32_t split_point(std::uint32_t a, std::uint32_t b, std::vector<double>& d);
  void insert_split_points();
  void close_piece(int piece, int other);
  void set_loop(Facet& f, std::span<const std::uint32_t> loop);

  std::vector<EdgeSplit> splits_;
  std::vector<std::uint32_t> scratch_, scratch2_;
  std::vector<double> value_scratch_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;
};

/// The corners of a box are numbered bx + 2 by + 4 bz (b = 0 at lo, 1 at hi); its faces, in the
/// order of the directions 2 * axis + (side is hi), as loops of corners, counter-clockwise seen
/// from outside.
inline constexpr int box_faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                        {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
Vec3 box_corner(const Box& box, int corner);

/// Resets `complex` to `box` as one piece of `material` (no point values): its faces outer, or in
/// 2D the z faces caps, face_material = material.
void make_box_complex(const Box& box, int dimension, MaterialId material, PolyComplex& complex);

/// Polygons of reconstruction faces gathered before welding: loops of points, counter-clockwise
/// seen from the front (3D), or segments p -> q with the front on the side of the normal
/// (q.y - p.y, p.x - q.x) (2D).
struct PolygonSoup {
  std::vector<Vec3> points;          ///< the loops' vertices, concatenated
  std::vector<std::uint32_t> sizes;  ///< per polygon
  std::vector<MaterialId> back, front;

  void add(std::span<const Vec3> loop, MaterialId back_material, MaterialId front_material);
};

/// Adds facet f of `complex` to `soup` with the given materials: in 3D its loop; in 2D (a slab
/// complex, bottom at z = z_bottom) the segments of its bottom edge chain.
void add_to_soup(const PolyComplex& complex, const Facet& f, MaterialId back, MaterialId front,
                 int dimension, double z_bottom, PolygonSoup& soup);

/// Adds face `direction` of `box` to `soup`, its normal pointing out of the box (3D: the square;
/// 2D: its bottom edge as a segment).
void add_box_face(const Box& box, int direction, MaterialId back, MaterialId front, int dimension,
                  PolygonSoup& soup);

/// The reconstruction of `soups` taken in order: points with identical coordinates welded into
/// one vertex (2D: z set to 0), consecutive repeated vertices dropped, polygons of fewer than
/// three distinct vertices (segments of two) dropped; 3D loops fanned from their first vertex,
/// or from an added centroid when some fan triangle would be degenerate (a loop with collinear
/// vertices), so no triangle of zero area is emitted. Deterministic.
Reconstruction assemble_reconstruction(int dimension, std::span<const PolygonSoup> soups);

}  // namespace vamir::geometry::detail
