#pragma once
// Internal to the active interface (active_interface.h): the state kept across sweeps (the mesh,
// its connectivity, the incremental per-cell volumes) and the operations on it, defined by
// concern:
//  - active_interface_state.cpp: set-up, connectivity, volumes and the swept-volume update;
//  - active_interface_move_checks.cpp: whether a candidate move is acceptable (domain, edge
//    extent, flips and quality, folds, crossings of nearby faces);
//  - active_interface_sweep.cpp: the forces and the coloured parallel sweep;
//  - active_interface_coarsening.cpp: edge collapses.
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/grid.h"
#include "vamir/mesh/active_interface.h"
#include "vamir/mesh/detail/random_stream.h"
#include "vamir/mesh/interface_mesh.h"
#include "vamir/mesh/spatial_hash.h"
#include "vamir/metric/score.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"

namespace vamir::mesh::detail {

inline constexpr std::uint32_t no_vertex = ~std::uint32_t(0);
// Coarsening makes edges of at most this many smallest cell widths (below subdivision_extent in
// active_interface_state.cpp, so that a collapse is never undone by a split).
inline constexpr double coarsening_edge_limit = 0.7;

using CellVolumes = std::vector<MaterialFraction>;  // sorted by material; .fraction = volume

inline void add_volume(CellVolumes& cell, MaterialId m, double v) {
  auto it =
      std::lower_bound(cell.begin(), cell.end(), m,
                       [](const MaterialFraction& e, MaterialId x) { return e.material < x; });
  if (it != cell.end() && it->material == m)
    it->fraction += v;
  else
    cell.insert(it, {m, v});
}

inline double volume_of(const CellVolumes& cell, MaterialId m) {
  for (const auto& e : cell)
    if (e.material == m) return e.fraction;
  return 0;
}

// One face of the moving vertex: its other vertices (see Opposite) and the box of its sweep.
struct SweptFace {
  std::uint32_t a = 0, b = 0;
  bool v_is_head = false;
  Box box;
};

// Per-thread buffers of the move checks and the sweep.
// A (cell, material) volume a move changed, with its volume before the move.
struct VolumeTouch {
  CellIndex cell;
  MaterialId material;
  double before;
};

struct Scratch {
  std::vector<VolumeTouch> touched;
  std::vector<std::uint32_t> candidates;
  std::vector<MaterialId> materials;
  std::vector<SweptFace> swept;
  std::vector<Vec3> normals_before, normals_after;  // the fold test's fan normals
  std::vector<std::uint32_t> ring_mark;  // per vertex: the stamp of the last query it was in
  std::uint32_t stamp = 0;
};

// The vertices of `face` other than v, in the order that keeps the face's orientation:
// 3D (a, b) with (a, b, v) a rotation of the face; 2D the other end and whether v is the head.
struct Opposite {
  std::uint32_t a = 0, b = 0;
  bool v_is_head = false;  // 2D: the segment is a -> v
};

inline Opposite opposite(const Face& f, std::uint32_t v, int dimension) {
  if (dimension == 2)
    return f.vertex[1] == v ? Opposite{f.vertex[0], 0, true} : Opposite{f.vertex[1], 0, false};
  const int k = f.vertex[0] == v ? 0 : (f.vertex[1] == v ? 1 : 2);
  return {f.vertex[(k + 1) % 3], f.vertex[(k + 2) % 3], false};
}

inline bool has_vertex(const Face& f, std::uint32_t v, int dimension) {
  return f.vertex[0] == v || f.vertex[1] == v || (dimension == 3 && f.vertex[2] == v);
}

struct ActiveInterfaceState {
  const Problem& problem;
  const Grid& grid;
  ActiveInterfaceOptions options;
  Reconstruction mesh;
  InterfaceMesh topology;
  std::vector<std::uint32_t> movable;                  // ascending (see movable_vertices)
  bool topology_current = false;                       // topology and movable describe the mesh
  tbb::enumerable_thread_specific<Scratch> scratches;  // kept across sweeps: no reallocation
  FaceHash hash;
  std::vector<CellVolumes> volumes;
  std::vector<CellIndex> mixed_cells;
  Box domain;
  Vec3 max_edge, split_extent;
  double max_step = 0;    // the longest move, world units, in every direction
  double cell_width = 1;  // mean cell size, world units
  double min_face_size = 0;
  double max_face_size = 0;   // tau in world units
  double smallest_width = 1;  // the smallest cell width over all axes, world units
  int sweeps = 0;
  std::vector<char> dead_faces;  // during coarsening: faces a collapse removed
  // (cell, material) where a vertex of a face carrying the material lies, sorted: taken at the
  // start of each sweep, so that the regrowth reads the same for any thread count.
  std::vector<std::pair<CellIndex, MaterialId>> carried;

  // --- Set-up, connectivity and volumes (active_interface_state.cpp) ---------------------------

  /// Snaps the seed onto the domain, subdivides it and measures its volumes.
  ActiveInterfaceState(const Problem& p, Reconstruction seed_mesh, const ActiveInterfaceOptions& o);

  /// A subdivision pass (tau and the edge-extent invariant); returns the edges split.
  int subdivide_mesh();
  /// Merges the seed mesh's flat wall patches (before the first subdivision; see
  /// coarsen_seed_walls in active_interface_state.cpp).
  void coarsen_seed_walls();
  /// Sets options.tau and max_face_size, its world-unit form; nothing else changes.
  void set_tau(double tau);
  /// Rebuilds the connectivity and the movable vertices if the mesh changed since.
  void update_topology();
  /// The vertices a sweep updates: those within idle_rings rings of a vertex on an interface face
  /// or between faces of different materials, unless fixed, ascending.
  std::vector<std::uint32_t> movable_vertices() const;
  void initialize_volumes();

  CellCoord cell_holding(const Vec3& p) const {
    return {grid.locate(0, p.x), grid.locate(1, p.y),
            grid.dimension == 3 ? grid.locate(2, p.z) : 0};
  }
  double fraction_error(CellIndex c, MaterialId m) const {
    return volume_of(volumes[c], m) / grid.cell_volume(c) - problem.fractions.of(c, m);
  }
  /// The fraction above which a material is held in a cell (ActiveInterfaceOptions::
  /// keep_material_above, 2D: keep_material_above_2d).
  double keep_limit() const {
    return grid.dimension == 3 ? options.keep_material_above : options.keep_material_above_2d;
  }
  /// The paper's E from the incremental volumes.
  double error() const;
  /// The incremental volumes in the metric's layout (entries of exactly 0 omitted).
  RegionVolumes region_volume_table() const;

  /// Moves v to q and updates the volumes of the cells its faces sweep (section 5, Fig. 5c).
  /// `block` is the block being updated (checked in debug builds: the sweep stays within it
  /// grown by one cell).
  /// `touched`, when given, receives each (cell, material) the move changes, once, with its
  /// volume before.
  void apply(std::uint32_t v, const Vec3& q, const CellCoord& block,
             std::vector<VolumeTouch>* touched = nullptr);
  /// apply, unless the move would take from a cell the last of a material its fraction (above
  /// the mixed threshold) gives it: then nothing moves and it returns false. A cell left with
  /// no interface of a material it holds is lost to the volume force for good (it acts only
  /// where an interface lies), which is how thin films and slivers of solver output lost their
  /// few percent of a cell.
  bool apply_keeping_materials(std::uint32_t v, const Vec3& q, const CellCoord& block,
                               Scratch& scratch);
  bool within_block_neighbourhood(CellIndex c, const CellCoord& block) const;

  // --- Move checks (active_interface_move_checks.cpp) ------------------------------------------

  /// Whether moving v to q keeps every face of v unflipped, at least min_face_size and (3D) of
  /// min_quality unless it improves. `collapsing_onto`: in an edge collapse, the vertex v merges
  /// with; its faces with v vanish.
  bool face_stays_valid(std::uint32_t v, const Vec3& q,
                        std::uint32_t collapsing_onto = no_vertex) const;
  bool stays_in_domain(std::uint32_t v, const Vec3& q) const;
  bool edges_stay_short(std::uint32_t v, const Vec3& q) const;
  Box face_box(const Face& g) const;
  /// 3D: whether face g provably meets the swept tetrahedron (a, b, p, q) at most in shared
  /// vertices.
  bool separated(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& q, const Face& g,
                 const SweptFace& o, std::uint32_t q_vertex) const;
  /// Whether moving v to q makes one of its faces cross face g or sweep over a vertex of g.
  /// `q_vertex` is the vertex at q in an edge collapse (no_vertex for a move).
  bool crosses_3d(std::uint32_t v, const Vec3& q, std::uint32_t q_vertex, const Face& g,
                  const Box& gbox, const Scratch& scratch) const;
  bool crosses_2d(std::uint32_t v, const Vec3& q, std::uint32_t q_vertex, const Face& g,
                  const Box& gbox, const Scratch& scratch) const;
  /// Whether a vertex of v's 1-ring lies in a simplex swept by the move.
  bool ring_swept_over(std::uint32_t v, const Vec3& q, const Scratch& scratch) const;
  /// Whether moving v to q folds a sheet or crosses, or sweeps over, a face near the move (the
  /// faces in `hash`).
  bool crosses_nearby_faces(std::uint32_t v, const Vec3& q, Scratch& scratch,
                            std::uint32_t q_vertex = no_vertex) const;
  /// The normal of face f with v at position pv, oriented towards the lower of its two
  /// materials, so that the faces of one sheet are oriented alike.
  Vec3 oriented_normal(std::uint32_t f, std::uint32_t v, const Vec3& pv) const;
  /// 3D sheet vertex: whether moving v to q folds an edge of its fan or an outer edge of it.
  /// Faces through `skip` (a collapse) are ignored.
  bool folds(std::uint32_t v, const Vec3& q, std::uint32_t skip, Scratch& scratch) const;
  /// All the tests of a move of v to q (active_interface.h).
  bool acceptable(std::uint32_t v, const Vec3& q, Scratch& scratch) const;

  // --- Forces and the sweep (active_interface_sweep.cpp) ---------------------------------------

  Vec3 unit_normal(const Face& f) const;
  /// F_int = d - p over the smoothing neighbours (section 5).
  Vec3 internal_force(std::uint32_t v) const;
  /// F_ext(A) = eps(c, A) (mean unit normal into A) with each component scaled by c's width
  /// along its axis, world units (see active_interface.h).
  Vec3 external_force(std::uint32_t v, MaterialId material, CellIndex c) const;
  /// eps(c, A), or the error of a cell that a face of v carrying A passes through (3D: or that
  /// lies beside the face's centroid, away from A: regrow_reach_3d), where A is
  /// held and short of its fraction by more than regrow_share_2d (3D: regrow_share_3d) of it
  /// and, in 3D, no vertex of a face carrying A lies (carried_in), when that is more negative
  /// (ActiveInterfaceOptions::regrow_share_2d, regrow_share_3d).
  double volume_force_error(std::uint32_t v, MaterialId material, CellIndex c) const;
  /// The offset from a point of `face` into the cell beside it on the side away from `material`
  /// (ActiveInterfaceOptions::regrow_reach_3d).
  Vec3 off_face(const Face& face, MaterialId material) const;
  /// Whether a vertex of a face carrying `material` lay in `cell` at the start of the sweep.
  bool carried_in(CellIndex cell, MaterialId material) const;
  /// Appends to `out` the (cell holding v, material) pairs of v's faces' materials, each once.
  void append_carried(std::uint32_t v, std::vector<std::pair<CellIndex, MaterialId>>& out) const;
  /// Records `carried` at the start of a sweep (3D with regrow_share_3d > 0; else empty).
  void record_carried();
  /// One update of control point v (section 5): a random material, F, p' = p + F. Returns
  /// whether v moved.
  bool update_vertex(std::uint32_t v, RandomStream& random, double alpha, double beta,
                     const CellCoord& block, Scratch& scratch);
  SweepStatistics sweep(double alpha, double beta);

  // --- Coarsening (active_interface_coarsening.cpp) --------------------------------------------

  /// Whether v may be merged into a neighbour: inside a two-material sheet or a flat boundary
  /// patch.
  bool collapsible(std::uint32_t v) const;
  bool link_condition(std::uint32_t v, std::uint32_t u) const;
  bool collapse_allowed(std::uint32_t v, std::uint32_t u, Scratch& scratch) const;
  /// Whether all of v's faces lie exactly in one plane (the flat parts of a blocky seed mesh).
  bool flat_fan(std::uint32_t v) const;
  /// Merges v into u; false (and nothing changes) where moving v onto u would take the last of a
  /// material from a cell (apply_keeping_materials).
  bool collapse(std::uint32_t v, std::uint32_t u, Scratch& scratch);
  /// Drops removed faces and unused points, keeping the order of the rest.
  void compact();
  /// One pass of edge collapses; returns the merges made.
  int coarsen();
};

}  // namespace vamir::mesh::detail
