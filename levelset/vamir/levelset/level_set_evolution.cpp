#include "vamir/levelset/level_set_evolution.h"

#include <openvdb/io/Stream.h>
#include <openvdb/math/Stencils.h>
#include <openvdb/tools/ChangeBackground.h>
#include <openvdb/tools/LevelSetTracker.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/levelset/detail/fields.h"
#include "vamir/levelset/detail/partition_geometry.h"
#include "vamir/strategy/annealing.h"

namespace vamir::levelset {
namespace {

using detail::Fields;
using FloatTree = openvdb::FloatTree;

void initialize_openvdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

void check_seed(const Problem& problem, const Seed& seed) {
  const auto fail = [](const std::string& what) {
    throw UsageError("Level-set strategy: the seed does not match the problem: " + what + ".");
  };
  const Grid& g = problem.grid;
  if (seed.grid.dimension != g.dimension || seed.grid.cells() != g.cells())
    fail("its grid differs");
  const std::size_t cells = std::size_t(g.cell_count());
  if (seed.cell_material.size() != cells || seed.subcell_offset.size() != cells)
    fail("its per-cell arrays do not have one entry per cell");
  if (seed.subdivisions < 1 || seed.subdivisions > 64) fail("D is outside 1..64");
  const std::int64_t per_cell = seed.subcells_per_cell();
  const int n = problem.material_count();
  for (std::size_t c = 0; c < cells; ++c) {
    const std::int64_t o = seed.subcell_offset[c];
    if (o < 0) {
      if (seed.cell_material[c] < 0 || seed.cell_material[c] >= n)
        fail("pure cell " + std::to_string(c) + " names material " +
             std::to_string(seed.cell_material[c]));
    } else if (o + per_cell > std::int64_t(seed.subcell_labels.size())) {
      fail("cell " + std::to_string(c) + " has a subcell offset past the labels");
    }
  }
  for (MaterialId l : seed.subcell_labels)
    if (l < 0 || l >= n) fail("a subcell names material " + std::to_string(l));
}

using MaskTree = FloatTree::ValueConverter<openvdb::ValueMask>::Type;

// The active voxels of `phi` that have no face neighbour of the other sign.
MaskTree away_from_interface(const openvdb::FloatGrid& phi) {
  MaskTree mask(phi.tree(), false, openvdb::TopologyCopy());
  openvdb::tree::LeafManager<MaskTree> leaves(mask);
  tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
    auto acc = phi.getConstUnsafeAccessor();
    for (auto leaf = range.begin(); leaf; ++leaf)
      for (auto it = leaf->beginValueOn(); it; ++it) {
        const openvdb::Coord c = it.getCoord();
        const bool inside = acc.getValue(c) < 0;
        bool next_to_interface = false;
        for (int a = 0; a < 3; ++a)
          for (int d = -1; d <= 1; d += 2) {
            openvdb::Coord n = c;
            n[a] += d;
            next_to_interface = next_to_interface || (acc.getValue(n) < 0) != inside;
          }
        if (next_to_interface) leaf->setValueOff(it.pos());
      }
  });
  return mask;
}

// Per cell of the volume table: eps(c, m) = measured - given fraction for every material that is
// measured or given there.
struct CellErrors {
  std::vector<std::int64_t> offsets{0};
  std::vector<MaterialFraction> entries;  // .fraction holds eps
  std::vector<double> max_error;          // per slot, max_m |eps|
};

CellErrors cell_errors(const Problem& problem, const detail::CellVolumeTable& table,
                       double cell_volume) {
  CellErrors errors;
  errors.max_error.reserve(table.cells.size());
  for (std::size_t s = 0; s < table.cells.size(); ++s) {
    const auto measured = table.volumes(std::int32_t(s));
    const auto given = problem.fractions.cell(table.cells[s]);
    double worst = 0;
    std::size_t i = 0, j = 0;
    while (i < measured.size() || j < given.size()) {
      MaterialId m;
      double eps = 0;
      if (j == given.size() || (i < measured.size() && measured[i].material < given[j].material)) {
        m = measured[i].material;
        eps = measured[i++].fraction / cell_volume;
      } else if (i == measured.size() || given[j].material < measured[i].material) {
        m = given[j].material;
        eps = -given[j++].fraction;
      } else {
        m = measured[i].material;
        eps = measured[i++].fraction / cell_volume - given[j++].fraction;
      }
      errors.entries.push_back({m, eps});
      worst = std::max(worst, std::abs(eps));
    }
    errors.offsets.push_back(std::int64_t(errors.entries.size()));
    errors.max_error.push_back(worst);
  }
  return errors;
}

// max_m |eps(c, m)| of a cell that is wholly material `label`.
double uniform_cell_error(std::span<const MaterialFraction> given, MaterialId label) {
  double worst = 0;
  bool seen = false;
  for (const MaterialFraction& f : given) {
    const double eps = f.material == label ? 1 - f.fraction : f.fraction;
    seen = seen || f.material == label;
    worst = std::max(worst, eps);
  }
  return seen ? worst : 1.0;
}

}  // namespace

// The volumes of one state of the fields and their errors against the problem.
struct Measurement {
  std::vector<CellIndex> active;
  detail::CellVolumeTable table;
  CellErrors errors;
  double error = 0;
};

struct LevelSetEvolution::State {
  const Problem& problem;
  LevelSetOptions options;
  Fields fields;
  std::vector<CellIndex> mixed;  // cells mixed in the problem
  std::vector<CellIndex> active;
  detail::CellVolumeTable table;
  CellErrors errors;
  double error = 0;
  int steps = 0;

  State(const Problem& p, const Seed& seed, const LevelSetOptions& o, const RunControl& control)
      : problem(p), options(o) {
    const int r = o.resolution > 0 ? o.resolution : seed.subdivisions;
    fields = detail::initial_fields(seed, voxel_lattice(p.grid, r), p.material_count(),
                                    o.half_width, control);
    for (CellIndex c = 0; c < p.grid.cell_count(); ++c)
      if (is_mixed(p.fractions.cell(c))) mixed.push_back(c);
    take(measure(fields, control));
  }

  double cell_volume() const { return fields.lattice.cell_volume(); }

  // Step 4 (and the start): the exact volumes of `f`'s partition and E.
  Measurement measure(const Fields& f, const RunControl& control) const {
    Measurement out;
    out.active = detail::active_cells(f);
    out.table = detail::cell_volumes(f, out.active, control);
    out.errors = cell_errors(problem, out.table, cell_volume());
    double sum = 0;
    for (CellIndex c : mixed) {
      const std::int32_t s = out.table.slot[c];
      sum += s >= 0 ? out.errors.max_error[s]
                    : uniform_cell_error(problem.fractions.cell(c), detail::uniform_label(f, c));
    }
    out.error = mixed.empty() ? 0 : sum / double(mixed.size());
    return out;
  }

  void take(Measurement&& m) {
    active = std::move(m.active);
    table = std::move(m.table);
    errors = std::move(m.errors);
    error = m.error;
  }

  // eps(c, m) after the last measurement.
  double eps(CellIndex c, MaterialId m) const {
    const std::int32_t s = table.slot[c];
    if (s < 0)
      return (detail::uniform_label(fields, c) == m ? 1.0 : 0.0) - problem.fractions.of(c, m);
    for (std::int64_t k = errors.offsets[s]; k < errors.offsets[s + 1]; ++k)
      if (errors.entries[k].material == m) return errors.entries[k].fraction;
    return 0;
  }

  // Step 1: every band voxel of the domain moves m's front in `next` (read from the previous
  // state, written to a second leaf buffer), eps from the last measurement.
  void move_front(Fields& next, MaterialId m, double alpha, double beta) const {
    openvdb::FloatGrid& phi = *next.phi[m];
    if (phi.tree().leafCount() == 0) return;
    const VoxelLattice& lattice = next.lattice;
    const double curvature_weight = alpha / (lattice.dimension() - 1);
    const double volume_weight = beta * lattice.resolution;
    const double limit = options.max_step;
    openvdb::tree::LeafManager<FloatTree> leaves(phi.tree(), 1);
    tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
      openvdb::math::CurvatureStencil<openvdb::FloatGrid, false> stencil(phi);
      for (auto leaf = range.begin(); leaf; ++leaf) {
        auto& out = leaf.buffer(1);
        CellIndex cached_cell = -1;
        double cached_eps = 0;
        for (auto it = leaf->cbeginValueOn(); it; ++it) {
          const VoxelCoord v = detail::voxel(it.getCoord());
          if (!lattice.contains(v)) continue;
          const CellIndex c = lattice.cell_index(v);
          if (c != cached_cell) {
            cached_cell = c;
            cached_eps = eps(c, m);
          }
          stencil.moveTo(it);
          // meanCurvatureNormGrad is H |grad phi|, H half the sum K of principal curvatures.
          const double smoothing = -curvature_weight * double(stencil.meanCurvatureNormGrad());
          const double outward = std::clamp(smoothing - volume_weight * cached_eps, -limit, limit);
          out.setValue(it.pos(), float(*it - outward));
        }
      }
    });
    leaves.swapLeafBuffer(1);
  }

  // Step 2: OpenVDB's tools rebuild the narrow band around the moved interface, as
  // LevelSetTracker::track does (dilate by a voxel, Eikonal iterations, trim to the half-width)
  // except that the voxels next to the interface keep their values: renormalizing them too moves
  // the interface a little every step (rounding corners and junctions), a drift that the volume
  // term has to undo and that wins once the weights are annealed.
  void renormalize(Fields& next, MaterialId m) const {
    openvdb::FloatGrid& phi = *next.phi[m];
    if (phi.tree().leafCount() == 0) return;
    openvdb::tools::dilateActiveValues(phi.tree(), 1, openvdb::tools::NN_FACE,
                                       openvdb::tools::IGNORE_TILES);
    const MaskTree away = away_from_interface(phi);
    openvdb::tools::LevelSetTracker<openvdb::FloatGrid> tracker(phi);
    tracker.setSpatialScheme(openvdb::math::HJWENO5_BIAS);
    tracker.setTemporalScheme(openvdb::math::TVD_RK1);
    tracker.setNormCount(options.normalize_iterations);
    tracker.normalize(&away);
    tracker.prune();
    detail::mirror_ghosts(phi, next.lattice);
  }

  // The stages run on a copy of the fields, taken only when the step is complete: a step
  // cancelled between its stages (after every material's move and renormalization, and inside
  // the measurement) leaves the evolution as it was. The copy costs about 1% of a step.
  void step(double alpha, double beta, const RunControl& control) {
    Fields next = detail::deep_copy(fields);
    const int materials = next.material_count();
    for (MaterialId m = 0; m < materials; ++m) {
      move_front(next, m, alpha, beta);
      control.check();
    }
    for (MaterialId m = 0; m < materials; ++m) {
      renormalize(next, m);
      control.check();
    }
    detail::project_to_partition(next);
    for (auto& phi : next.phi) detail::mirror_ghosts(*phi, next.lattice);
    control.check();
    Measurement measured = measure(next, control);
    fields = std::move(next);
    take(std::move(measured));
    ++steps;
  }
};

LevelSetEvolution::LevelSetEvolution(const Problem& problem, const Seed& seed,
                                     const LevelSetOptions& options, const RunControl& control) {
  check_options(options);
  check_seed(problem, seed);
  initialize_openvdb();
  state_ = std::make_unique<State>(problem, seed, options, control);
}

LevelSetEvolution::~LevelSetEvolution() = default;

void LevelSetEvolution::step(double alpha, double beta, const RunControl& control) {
  state_->step(alpha, beta, control);
}
double LevelSetEvolution::error() const { return state_->error; }
int LevelSetEvolution::steps() const { return state_->steps; }
int LevelSetEvolution::resolution() const { return state_->fields.lattice.resolution; }

RegionVolumes LevelSetEvolution::volumes() const {
  const State& s = *state_;
  const Grid& grid = s.problem.grid;
  RegionVolumes volumes;
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    const double scale = grid.cell_volume(c) / s.cell_volume();
    const std::int32_t slot = s.table.slot[c];
    if (slot < 0) {
      volumes.entries_.push_back({detail::uniform_label(s.fields, c), grid.cell_volume(c)});
    } else {
      for (const MaterialFraction& e : s.table.volumes(slot))
        if (e.fraction != 0) volumes.entries_.push_back({e.material, e.fraction * scale});
    }
    volumes.offsets_.push_back(std::int64_t(volumes.entries_.size()));
  }
  return volumes;
}

Reconstruction LevelSetEvolution::mesh() const {
  Reconstruction mesh = detail::partition_mesh(state_->fields, state_->active);
  mesh.materials = state_->problem.materials;
  return mesh;
}

PartitionDiagnostics LevelSetEvolution::diagnostics() const {
  const Fields& f = state_->fields;
  const detail::PartitionCounts counts = detail::partition_counts(f);
  PartitionDiagnostics d;
  d.domain_voxels = std::int64_t(f.lattice.voxels[0]) * f.lattice.voxels[1] * f.lattice.voxels[2];
  d.band_voxels = counts.band_voxels;
  d.one_negative = counts.one_negative;
  d.none_negative = counts.none_negative;
  d.many_negative = counts.many_negative;
  d.unlabeled = counts.unlabeled;
  for (const auto& phi : f.phi) d.active_voxels.push_back(std::int64_t(phi->activeVoxelCount()));
  return d;
}

namespace {

// The world voxel size per axis of a uniform grid's lattice (2D: z takes x's).
openvdb::Vec3d voxel_size(const VoxelLattice& lattice) {
  const Grid& g = lattice.grid;
  const CellCoord n = g.cells();
  openvdb::Vec3d v;
  for (int a = 0; a < 3; ++a)
    v[a] = (g.nodes[a].back() - g.nodes[a].front()) / n[a] / lattice.resolution;
  if (g.dimension == 2) v[2] = v[0];
  return v;
}

openvdb::FloatGrid::Ptr saved_grid(const openvdb::FloatGrid& phi, const VoxelLattice& lattice,
                                   const std::string& name, MaterialId id) {
  openvdb::FloatGrid::Ptr grid = phi.deepCopy();
  const VoxelCoord& n = lattice.voxels;
  grid->tree().clip(
      openvdb::CoordBBox(openvdb::Coord(0, 0, 0), openvdb::Coord(n[0] - 1, n[1] - 1, n[2] - 1)));
  std::string units = "voxels";
  if (lattice.grid.is_uniform()) {
    const openvdb::Vec3d v = voxel_size(lattice);
    const openvdb::Vec3d origin(lattice.grid.nodes[0][0], lattice.grid.nodes[1][0],
                                lattice.grid.dimension == 3 ? lattice.grid.nodes[2][0] : 0.0);
    auto transform = openvdb::math::Transform::createLinearTransform(1.0);
    transform->preScale(v);
    transform->postTranslate(origin + 0.5 * v);
    grid->setTransform(transform);
    const bool cubic =
        std::abs(v[1] - v[0]) <= 1e-12 * v[0] && std::abs(v[2] - v[0]) <= 1e-12 * v[0];
    if (cubic) {
      const float scale = float(v[0]);
      for (auto it = grid->beginValueOn(); it; ++it) it.setValue(*it * scale);
      openvdb::tools::changeLevelSetBackground(grid->tree(), grid->background() * scale);
      units = "world";
    }
  }
  grid->setName(name.empty() ? "material" + std::to_string(id) : name);
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  grid->insertMeta("vamir_material_id", openvdb::Int32Metadata(id));
  grid->insertMeta("vamir_voxels_per_cell", openvdb::Int32Metadata(lattice.resolution));
  grid->insertMeta("vamir_dimension", openvdb::Int32Metadata(lattice.dimension()));
  grid->insertMeta("vamir_distance_units", openvdb::StringMetadata(units));
  return grid;
}

}  // namespace

void LevelSetEvolution::save(const std::string& path) const {
  const State& s = *state_;
  openvdb::GridPtrVec grids;
  for (MaterialId m = 0; m < s.fields.material_count(); ++m) {
    const std::string name =
        m < int(s.problem.materials.size()) ? s.problem.materials[m] : std::string();
    grids.push_back(saved_grid(*s.fields.phi[m], s.fields.lattice, name, m));
  }
  write_atomically(path, [&](std::ostream& os) { openvdb::io::Stream(os).write(grids); });
}

LevelSetRun run_evolution(LevelSetEvolution& evolution, const LevelSetOptions& options,
                          const RunControl& control) {
  LevelSetRun run;
  AnnealingSchedule schedule({.stall_sweeps = options.stall_steps,
                              .stall_improvement = options.stall_improvement,
                              .alpha_factor = options.anneal_factor,
                              .beta_factor = options.anneal_factor,
                              .max_anneals = options.max_anneals},
                             options.alpha, options.beta, evolution.error());
  while (evolution.steps() < options.max_steps && schedule.best() > options.tolerance) {
    evolution.step(schedule.alpha(), schedule.beta(), control);
    const double e = evolution.error();
    run.trace.push_back({evolution.steps(), e});
    control.report(run.trace.back());
    if (e <= options.tolerance || !schedule.next(e)) break;
  }
  run.steps = evolution.steps();
  run.final_alpha = schedule.alpha();
  run.final_beta = schedule.beta();
  return run;
}

}  // namespace vamir::levelset
