#pragma once
// The volume-adaptive active interface (paper section 5): control points of the seed mesh move
// under a smoothing force and a volume force, while exact per-cell, per-material volumes are kept
// up to date from the swept triangles (2D) or tetrahedra (3D).
//
// One update of control point p (section 5):
//   F_int = d - p, d the mean of p's smoothing neighbours (interface_mesh.h: junction curves and
//           domain-boundary lines smooth within themselves);
//   F_ext(A) = eps(c, A) (h_c * n_A), c the cell holding p (or a cell around where A is held
//           but reduced to a trace: regrow_share_2d, _3d), h_c its widths along the axes and *
//           the product per axis, eps the reconstructed minus the given fraction of A in c, n_A
//           the mean of the unit normals of p's faces carrying A, each oriented into A, divided
//           by its length (at least min_normal_length, below). The paper calls the force "the
//           oriented average of the normals"; the widths put it in world
//           units so that beta = 1 moves a sheet crossing the cell normal to an axis by the
//           distance that removes its error in one sweep. On cubic cells this is h n_A; on flat
//           cells a single size (volume^(1/3)) moved sheets too little along the thin axis and
//           too far along the wide ones (heightfield 258^2 x 10: E 0.030% and a mean normal angle
//           of 0.0146 after 105 sweeps, against 0.0090% and 0.0049 after 94 with the widths);
//   A is one of p's materials (>= 0) drawn at random, F = alpha F_int + beta F_ext(A), p' = p + F,
//   with the coordinates of held axes (domain-boundary planes, interface_mesh.h) left unchanged
//   and F scaled down to at most max_step long (below). In the first sweeps (see
//   smoothing_sweeps) beta is 0: the seed's staircase is rounded before the volume force acts.
//
// Volumes: face (a, b, p) moving p -> p' sweeps the signed tetrahedron (a, b, p, p'), positive
// when p moves along the face's normal (towards its front): its part in each cell (clip.h) is
// added to the back material and taken from the front (the outside, -1, is not tracked). In 2D
// the swept triangle is (a, p', p) for a segment a -> p and (p, p', b) for p -> b. The volumes
// start from vamir::region_volumes of the initial mesh, so they stay equal to the metric's.
//
// A move is rejected (and retried with half and a quarter of the step) when it would
//  - put a free coordinate on or beyond the domain boundary;
//  - make an edge reach max_edge_extent along an axis;
//  - flip a face (3D: its normal turns by 90 degrees or more; 2D: the segment reverses), shrink
//    it below min_face_size, or (3D) bring a triangle below min_quality when it gets worse;
//  - inside a two-material sheet (3D): fold an edge of p's fan or an outer edge of it, i.e. turn
//    the consistently oriented normals of the two faces on the edge more than 150 degrees apart,
//    and further than before;
//  - against the faces near the move (a spatial index of the non-boundary faces, rebuilt every
//    sweep with boxes grown by max_step): carry p through a face (segment p p'), make a new face
//    cross one (new edges against the face, the face's edges against the new face, leaving out
//    contacts at shared vertices), or sweep over one of its vertices (a vertex strictly inside a
//    swept tetrahedron or triangle). Faces that provably meet a swept tetrahedron at most in
//    shared vertices (a separating plane of the tetrahedron) are passed over. For a sheet vertex
//    the faces touching its 1-ring are left to the fold test; for junction vertices (and in 2D)
//    they are tested, and p's 1-ring vertices are tested against the swept simplices too, which
//    catches sheets turning through each other about a junction edge. Faces lying in the domain
//    boundary are not indexed: no point can leave the domain, so none can cross them.
// The tests use plain double arithmetic (no exact predicates): they guard against folds and
// crossings made by a step, not against contacts at the last bit.
// Vertices whose faces all lie in one domain-boundary plane move within it, sweep no volume and
// are only checked for flips and degeneracy. Those more than two rings away from every vertex of
// an interface face or of faces of two materials are not updated at all: their moves would only
// reshape the triangles of a pure boundary patch.
//
// Parallel updates (deterministic for any thread count): cells are grouped into blocks of 2 per
// axis, coloured by the parity of the block coordinates (4 colours in 2D, 8 in 3D). At the start
// of a sweep every vertex is assigned the block of the cell holding it; the colours run one after
// another, and within a colour all blocks are updated in parallel, each block's vertices
// sequentially in an order drawn from (random seed, sweep, vertex). Invariant: every edge is
// shorter than max_edge_extent = 0.9 of the smallest cell width along each axis, and every step
// at most max_step = 0.1 of the smallest cell width over all axes long. Then a moving vertex's
// 1-ring, its swept region and every face it reads stay within its block grown by one cell, and two
// blocks of one colour, two cells apart, grown by one cell share no cell: concurrent updates touch
// disjoint cells and vertices. Each vertex's random choices come from a counter-based stream keyed
// by (seed, sweep, vertex). What the 3D regrowth reads of other vertices (the cells where a vertex
// of each material lies) is recorded at the start of the sweep.
#include <cstdint>
#include <memory>
#include <vector>

#include "vamir/metric/score.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/strategy/strategy.h"

namespace vamir::mesh {

/// Parameters of the active interface and their defaults (the one place they are set).
struct ActiveInterfaceOptions {
  /// Weight of F_int. Section 7's guide reads "D = 5, alpha = ?, beta = 1.5 alpha (decreased
  /// during runtime)" with the value of alpha lost in the text; 0.5 (half-way to the neighbours'
  /// mean per update) is the usual Laplacian relaxation and converged on every case tried.
  double alpha = 0.5;
  double beta = 0.75;  ///< weight of F_ext: the paper's beta = 1.5 alpha
  /// Subdivision threshold (section 5): the longest segment (2D, in cell widths) or the largest
  /// triangle area (3D, in cell widths squared) before it is split; the cell width is the mean
  /// cell size (domain volume / cells)^(1/dim). Very large: no subdivision; at least min_tau
  /// (limits.h: 1e-3).
  double tau = 0.5;
  /// Stop when the bookkeeping E is at most this (fraction units), 3D. 1e-4 (0.01%) is 50 times
  /// below the 0.5% the paper's 3D cases are held to; spheres 64^3 reaches it after 46 sweeps,
  /// where running on to the stall rule below takes 88 sweeps for E 0.0017%.
  double tolerance = 1e-4;
  /// The same in 2D, where a whole run takes a fraction of a second and the paper's junction
  /// (0.0043%) needs E well below 1e-4: in practice 2D runs end by the stall rule.
  double tolerance_2d = 1e-5;
  int max_sweeps = 400;  ///< cap on sweeps (a sweep: one update attempt per vertex)
  std::uint64_t random_seed = 1;
  /// Annealing (section 5: alpha and beta "decreased at a rate relative to the change in
  /// error"): when the best E has not fallen by stall_improvement (relative) for stall_sweeps
  /// sweeps, beta is multiplied by anneal_factor and alpha by alpha_anneal_factor. The paper keeps
  /// alpha proportional to beta; here alpha falls faster, because Laplacian smoothing shrinks
  /// curved interfaces and a fixed beta / alpha leaves a residual error proportional to alpha /
  /// beta times the curvature, whereas the interface is already smooth when the error stalls.
  /// beta falls only gently: on a two-material sheet the volume force has no random part to
  /// settle, and a weak beta is what made the last hundred sweeps of a run crawl (spheres 32^3,
  /// otherwise the former defaults: E 1e-4 after about 75 sweeps with 0.95, 185 with 0.6).
  int stall_sweeps = 4;
  double stall_improvement = 0.05;
  double anneal_factor = 0.95;
  double alpha_anneal_factor = 0.25;
  /// Stop (converged) after this many reductions. At 5, runs on solver output stopped while E was
  /// still falling by 1-2% a sweep (`dambreak3d-N48-t0.3`: 0.167% after 69 sweeps; at 20: 0.127%
  /// after 129); analytic cases that reach the tolerance stop as before, the others gain
  /// (swirler 64^3: E 0.018% -> 0.014% in 157 sweeps instead of 95; voronoi 32^3 0.030% ->
  /// 0.024%; in 2D letter-a 0.0024% -> 0.0017%, damBreak 96^2 at t = 0.6 s 0.0050% -> 0.0020%).
  int max_anneals = 20;
  int subdivision_interval = 10;  ///< sweeps between subdivision (and coarsening) passes
  /// Coarsening, the opposite of subdivision (the seed mesh is at subcell resolution, far finer
  /// than the interface needs; the paper only subdivides): after coarsen_after sweeps, and then
  /// with every subdivision pass, edges shorter than this many mean cell widths are collapsed
  /// where that keeps the topology, junctions and faces valid. 0: never. Applied in 3D only:
  /// 2D meshes are small, and keeping them fine keeps thin features and sharp corners.
  /// coarsen_after = 0 coarsens the blocky seed itself, mostly its flat parts (collapses there
  /// change no geometry), so that the first sweeps run on about a third of its vertices.
  double coarsening = 0.25;
  int coarsen_after = 0;
  /// With coarsen_after = 0: merge the seed's walls as flat patches (flat_patch_coarsening.h,
  /// edges up to half a cell) before those edge collapses. spheres 64^3: the collapses 8.6 s ->
  /// 7.5 s, the evolution's peak memory 655 -> 536 MiB (128^3: 2687 -> 2126 MiB), E as before
  /// (0.0087%), the largest cell error 0.25% -> 0.27%. Off by default: the changed start moved
  /// voronoi 32^3 from E 0.0244% and a largest cell error of 4.2% to 0.0269% and 5.6% (random
  /// seeds 2 and 3: 0.0296% and 3.5%, 0.0264% and 6.2%), sphere-box 64^3 from 2.0% to 2.3%.
  bool merge_seed_walls = false;
  /// Sweeps at the start with the volume force off (beta = 0), multiplied by the square of the
  /// mixed cells' mean aspect ratio (longest over shortest width) and capped at 30: 3 on cubic
  /// cells, 29 on heightfield's 258^2 x 10. The seed mesh is a staircase of subcell faces; with
  /// the volume force on from the first sweep its risers are pushed sideways before the smoothing
  /// has rounded them and fold into overhangs that later sweeps do not undo. Rounding a riser
  /// takes a time growing with the square of its height over its tread, and on flat cells the
  /// risers are as much taller as the cells are flat (heightfield 258^2 x 10, F_ext scaled by
  /// volume^(1/3): 3 smoothing sweeps left 2338 faces turned more than 120 degrees from up and a
  /// mean normal angle of 0.0146, 15 sweeps left 8 faces and 0.0033).
  int smoothing_sweeps = 3;
  /// A move may not take from a cell the last of a material whose fraction there is above this
  /// (apply_keeping_materials): the volume force acts only where an interface lies, so a cell
  /// the interface has left keeps its error for good. Solver output's films and slivers of 1-5%
  /// of a cell were lost that way in the smoothing sweeps (damBreak 96^2 at t = 0.8 s: largest
  /// cell error 4.8% -> 1.9%). Smaller fractions may go: on voronoi, holding every corner clip
  /// blocked the junctions (largest cell error 4.8% -> 5.1%).
  double keep_material_above = 0.012;
  /// The same in 2D, where every material is held: with slivers kept (DiscreteBoundaryOptions::
  /// sliver_drop_limit_2d) and regrown (regrow_share_2d), the films of 0.1-1.2% that a limit of
  /// 1.2% let go were the largest 2D errors left on solver output.
  double keep_material_above_2d = 0;
  /// A held material can still be reduced to a trace whose faces' vertices lie in the cells
  /// around, where F_ext reads other cells' errors: nothing then regrows it. So where one of
  /// the faces of p carrying A passes (at a quarter, half or three quarters of its length)
  /// through another cell c' whose volume of A is short of its fraction by more than this share
  /// of it, F_ext(A) takes c''s error when that asks for more of A than eps(c, A) does. 2D (0:
  /// off; 3D: regrow_share_3d). damBreak 96^2 at t = 0.6 s, slivers kept and materials above
  /// 2e-4 held: E 0.0074%, largest cell error 0.76%; with this and every material held: 0.0050%
  /// and 0.20% (letter-a 0.0032% -> 0.0024%).
  double regrow_share_2d = 0.5;
  /// The same in 3D (0: off), sampled at each face's centroid and at the three points half-way
  /// between it and a corner, and only into a cell c' where no vertex of a face carrying A lay
  /// at the start of the sweep (a vertex there is moved by c''s own error). Without that condition
  /// the regrowth made voronoi's junction cells worse (E 0.0304% -> 0.0328%, largest cell error
  /// 4.1% -> 4.2%, regrowing only into two-material cells; the loss sat in the three-material
  /// cells next to them, 0.116 of the 0.132 added error sum) although it helped the 3D damBreak
  /// more (`dambreak3d-N48-t0.6`, no noise floor: E 0.222% -> 0.166%). With it: that file
  /// 0.222% -> 0.206% (largest cell error 11.6% -> 9.9%), sphere-box 64^3 0.0181% -> 0.0099%,
  /// swirler 64^3 0.021% -> 0.018% (9.4% -> 5.1%), voronoi 0.0304% -> 0.0302%.
  double regrow_share_3d = 0.5;
  /// The 3D regrowth also reads the cell beside each face's centroid on the side away from A, this
  /// share of the edge-extent limit off the face (at most 1/3: the point stays within the
  /// block grown by one cell; 0: off). Solver output's smeared surfaces leave a few percent of
  /// the upper material in the cell below a cell the surface crosses (damBreak 3D: 6.8% of air
  /// under 76%), fractions no plane matches: the surface settles on the cells' shared face, where
  /// no face passes through the lower cell and the one vertex of a face carrying A in it sits at
  /// its corner. `dambreak3d-N48-t0.3`, no noise floor: E 0.167% -> 0.149% (max_anneals 5),
  /// 0.127% -> 0.111% (max_anneals 20); with both changes, against neither: sphere-box 64^3 E
  /// 0.0099% (largest cell error 4.0% -> 2.0%), swirler 64^3 0.018% -> 0.014% (5.1% -> 3.8%),
  /// voronoi 32^3 0.030% -> 0.024% (4.09% -> 4.16%, from the anneals), spheres and bubble as before.
  /// Taking such a cell even where a vertex of A lies in it (not kept: the carried_in condition
  /// stays) helped the dambreak more (0.078%) but overfed voronoi's junction cells (largest cell
  /// error 4.1% -> 5.5%, 5.3-8.1% over three random seeds, against 4.1-5.5%).
  double regrow_reach_3d = 1.0 / 3;
  /// n_A in F_ext is the mean of the vertex's faces' unit normals into A divided by its length,
  /// but by no less than this: the mean is short at tips, creases and junctions, where the
  /// unnormalized mean weakened the volume force (four-phase damBreak 96^2 at t = 0.5 s: largest
  /// cell error 3.3% -> 2.8%; voronoi E 0.0447% -> 0.0304%), and near 0 on folds, where a full
  /// unit normal made voronoi's junction cells worse (largest error 4.8% -> 6.0% with no bound).
  double min_normal_length = 0.25;
  double min_face_size = 1e-3;  ///< cell widths (2D length) or cell widths squared (3D area)
  double min_quality = 0.05;    ///< 3D triangle quality 4 sqrt(3) area / sum of squared edges
};

struct SweepStatistics {
  std::int64_t attempted = 0;  ///< vertices tried
  std::int64_t accepted = 0;   ///< moves made (after at most two step halvings)
};

/// The evolving interface with its incremental volumes (state kept across sweeps).
class ActiveInterface {
 public:
  /// Starts from `seed_mesh` (world units, every region closed, domain-boundary faces carrying
  /// -1 outside). Coordinates within 1e-9 cell widths of the domain boundary are snapped onto it,
  /// then faces are subdivided to meet tau and the edge-extent invariant.
  /// \pre problem outlives this object. \throw UsageError when the mesh's dimension differs from
  /// the grid's, an option is out of range, or a face names a vertex out of range.
  ActiveInterface(const Problem& problem, Reconstruction seed_mesh,
                  const ActiveInterfaceOptions& options = {});
  ~ActiveInterface();
  ActiveInterface(const ActiveInterface&) = delete;
  ActiveInterface& operator=(const ActiveInterface&) = delete;

  /// One sweep with the given weights.
  SweepStatistics sweep(double alpha, double beta);
  /// A subdivision pass (tau and the invariant); returns the number of edges split.
  int subdivide();
  /// The subdivision threshold of the next subdivide() passes (ActiveInterfaceOptions::tau). The
  /// mesh, its incremental volumes and the sweep count, which keys the random streams, are kept:
  /// with no pass in between, a change undone leaves the evolution as it was.
  /// \throw UsageError unless tau is finite and >= min_tau (limits.h).
  void set_tau(double tau);
  double tau() const;
  /// A coarsening pass (edge collapses, see ActiveInterfaceOptions::coarsening); returns the
  /// number of collapses. Volumes stay exact: a collapse is a move swept like any other.
  int coarsen();
  /// The paper's E from the incremental volumes: mean over mixed cells of max_i |eps(c, i)|.
  double error() const;
  const Reconstruction& mesh() const;
  /// The incremental volumes in the metric's layout (entries of exactly 0 omitted).
  RegionVolumes volumes() const;
  int sweeps() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

struct ActiveInterfaceResult {
  Reconstruction mesh;
  int sweeps = 0;
  std::vector<TracePoint> trace;  ///< bookkeeping E after each sweep
  int smoothing_sweeps = 0;       ///< sweeps run with the volume force off (see the options)
  double final_alpha = 0, final_beta = 0;
  std::int64_t attempted = 0, accepted = 0;
};

/// The smoothing-only sweeps evolve_active_interface runs before the volume force:
/// options.smoothing_sweeps times the mixed cells' mean squared aspect ratio (longest over
/// shortest cell width), rounded, at most 30.
int smoothing_only_sweeps(const Problem& problem, const ActiveInterfaceOptions& options);

/// Coarsening passes until one merges fewer than 1% of the vertices (at most 8), as
/// evolve_active_interface coarsens the blocky seed mesh before its first sweep; `control` is
/// checked after every pass.
void coarsen_fully(ActiveInterface& interface, const RunControl& control = {});

/// Evolves `seed_mesh` until the bookkeeping E reaches options.tolerance (2D: tolerance_2d), the
/// weights have been annealed max_anneals times (strategy/annealing.h), or max_sweeps sweeps have
/// run; `control` gets each sweep's E and may cancel the run.
ActiveInterfaceResult evolve_active_interface(const Problem& problem, Reconstruction seed_mesh,
                                              const ActiveInterfaceOptions& options = {},
                                              const RunControl& control = {});

}  // namespace vamir::mesh
