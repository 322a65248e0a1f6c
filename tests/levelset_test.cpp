// The level-set strategy on hand-built Seeds: initial level sets, the partition, the extracted
// mesh's closure, convergence, determinism, saving, and the mapping of common parameters.
#include "vamir/levelset/levelset_strategy.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "vamir/error.h"
#include "vamir/levelset/voxel_lattice.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/metric/score.h"

using namespace vamir;
using namespace vamir::analysis;
using namespace vamir::levelset;

namespace {

// A material for every point of the domain (world units).
using Model = std::function<MaterialId(const Vec3&)>;

// The Seed whose subcells take the model's material at their centres; cells whose subcells all
// agree are stored pure.
Seed model_seed(const Grid& grid, int d, const Model& model) {
  Seed s;
  s.grid = grid;
  s.subdivisions = d;
  const int dz = grid.dimension == 3 ? d : 1;
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    const Box b = grid.cell_box(grid.coord(c));
    std::vector<MaterialId> labels;
    for (int sz = 0; sz < dz; ++sz)
      for (int sy = 0; sy < d; ++sy)
        for (int sx = 0; sx < d; ++sx) {
          const Vec3 p{b.lo.x + (sx + 0.5) / d * (b.hi.x - b.lo.x), b.lo.y + (sy + 0.5) / d * (b.hi.y - b.lo.y),
                       grid.dimension == 3 ? b.lo.z + (sz + 0.5) / d * (b.hi.z - b.lo.z) : 0.0};
          labels.push_back(model(p));
        }
    const bool pure = std::all_of(labels.begin(), labels.end(), [&](MaterialId m) { return m == labels[0]; });
    s.cell_material.push_back(pure ? labels[0] : -1);
    s.subcell_offset.push_back(pure ? -1 : std::int64_t(s.subcell_labels.size()));
    s.stage.push_back(pure ? SeedStage::pure : SeedStage::discrete);
    if (!pure) s.subcell_labels.insert(s.subcell_labels.end(), labels.begin(), labels.end());
  }
  return s;
}

// The model's fractions by midpoint sampling (`samples` per cell axis): the target the evolution
// approaches; its sampling error does not matter to the properties tested.
Problem model_problem(const Grid& grid, int materials, const Model& model, int samples) {
  Problem p;
  p.grid = grid;
  for (int m = 0; m < materials; ++m) p.materials.push_back("m" + std::to_string(m));
  const int sz_count = grid.dimension == 3 ? samples : 1;
  std::vector<std::vector<MaterialFraction>> cells(grid.cell_count());
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    const Box b = grid.cell_box(grid.coord(c));
    std::vector<double> count(materials, 0);
    for (int sz = 0; sz < sz_count; ++sz)
      for (int sy = 0; sy < samples; ++sy)
        for (int sx = 0; sx < samples; ++sx) {
          const Vec3 q{b.lo.x + (sx + 0.5) / samples * (b.hi.x - b.lo.x),
                       b.lo.y + (sy + 0.5) / samples * (b.hi.y - b.lo.y),
                       grid.dimension == 3 ? b.lo.z + (sz + 0.5) / samples * (b.hi.z - b.lo.z) : 0.0};
          count[model(q)] += 1;
        }
    const double total = double(samples) * samples * sz_count;
    for (int m = 0; m < materials; ++m)
      if (count[m] > 0) cells[c].push_back({m, count[m] / total});
  }
  p.fractions = Fractions::from_cells(std::move(cells));
  return p;
}

Grid unit_grid(int dimension, int n) {
  return make_uniform_grid(dimension, {n, n, dimension == 3 ? n : 1}, {0, 0, 0},
                           {1.0 / n, 1.0 / n, 1.0 / n});
}

MaterialId disc(const Vec3& p) {
  const Vec3 d = p - Vec3{0.5, 0.5, 0.5};
  return d.x * d.x + d.y * d.y < 0.3 * 0.3 ? 1 : 0;
}
MaterialId ball(const Vec3& p) {
  const Vec3 d = p - Vec3{0.5, 0.5, 0.5};
  return dot(d, d) < 0.3 * 0.3 ? 1 : 0;
}
// Three sectors of 120 degrees about (0.45, 0.55): a triple junction (a line along z in 3D).
MaterialId sectors(const Vec3& p) {
  const double angle = std::atan2(p.y - 0.55, p.x - 0.45) + std::numbers::pi;
  return std::min(2, int(angle / (2 * std::numbers::pi / 3)));
}
// The sectors with a ball of a fourth material on the junction line: four materials meet.
MaterialId sectors_and_ball(const Vec3& p) {
  const Vec3 d = p - Vec3{0.45, 0.55, 0.6};
  return dot(d, d) < 0.2 * 0.2 ? 3 : sectors(p);
}

// A deterministic cheap option set for the unit tests.
LevelSetOptions quick_options(int steps) {
  LevelSetOptions o;
  o.max_steps = steps;
  return o;
}

void expect_closed_partition(const Problem& problem, const Reconstruction& mesh) {
  const Score s = score(problem, mesh);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_LT(s.partition_defect, 1e-9);
}

double max_abs_difference(const RegionVolumes& a, const RegionVolumes& b, const Problem& problem) {
  double worst = 0;
  for (CellIndex c = 0; c < problem.grid.cell_count(); ++c)
    for (MaterialId m = 0; m < problem.material_count(); ++m)
      worst = std::max(worst, std::abs(a.of(c, m) - b.of(c, m)) / problem.grid.cell_volume(c));
  return worst;
}

// Per cell and material, the seed's subcell count as a volume (world units).
RegionVolumes seed_volumes(const Seed& seed, int materials) {
  RegionVolumes v;
  const Grid& grid = seed.grid;
  const int n = seed.subcells_per_cell();
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    std::vector<double> count(materials, 0);
    if (seed.subcell_offset[c] < 0) {
      count[seed.cell_material[c]] = n;
    } else {
      for (int k = 0; k < n; ++k) count[seed.subcell_labels[seed.subcell_offset[c] + k]] += 1;
    }
    for (int m = 0; m < materials; ++m)
      if (count[m] > 0) v.entries_.push_back({m, count[m] / n * grid.cell_volume(c)});
    v.offsets_.push_back(std::int64_t(v.entries_.size()));
  }
  return v;
}

TEST(VoxelLattice, MapsIndexSpaceOntoNonUniformCells) {
  const Grid grid = make_grid(2, {std::vector<double>{0, 1, 3}, std::vector<double>{0, 2}, {}}, "test");
  const VoxelLattice lattice = voxel_lattice(grid, 4);
  EXPECT_EQ(lattice.voxels, (VoxelCoord{8, 4, 1}));
  EXPECT_EQ(lattice.world({4, 2, 0}).x, 1.0);
  EXPECT_DOUBLE_EQ(lattice.world({6, 2, 0}).x, 2.0);
  EXPECT_DOUBLE_EQ(lattice.world({2, 1, 0}).x, 0.5);
  EXPECT_DOUBLE_EQ(lattice.world({2, 1, 0}).y, 0.5);
  EXPECT_EQ(lattice.world({8, 4, 0}).x, 3.0);
  EXPECT_EQ(mirror_index(-1, 5), 0);
  EXPECT_EQ(mirror_index(5, 5), 4);
  EXPECT_EQ(mirror_index(-3, 1), 0);
  EXPECT_EQ(mirror_index(2, 1), 0);
  EXPECT_THROW(voxel_lattice(grid, 0), UsageError);
}

// A plane on subcell faces: the surface net of the seed's labels is the seed itself, so the
// measured volumes are the subcell counts exactly.
TEST(LevelSetEvolution, InitialLevelSetsReproduceAPlanarSeedExactly) {
  for (int dimension : {2, 3}) {
    const Grid grid = unit_grid(dimension, 5);
    const Model half = [](const Vec3& p) { return p.x < 0.44 ? 0 : 1; };  // subcell face at 0.44
    const Seed seed = model_seed(grid, 5, half);
    const Problem problem = model_problem(grid, 2, half, 25);
    const LevelSetEvolution evolution(problem, seed);
    EXPECT_LT(max_abs_difference(evolution.volumes(), seed_volumes(seed, 2), problem), 1e-12) << dimension;
    EXPECT_LT(evolution.error(), 1e-12) << dimension;
  }
}

// A curved seed: the voxels keep the seed's labels and only the surface net rounds the staircase,
// by less than half a subcell layer per cell; the total volumes stay within a few percent.
TEST(LevelSetEvolution, InitialLevelSetsFollowACurvedSeed) {
  for (int dimension : {2, 3}) {
    const Grid grid = unit_grid(dimension, dimension == 2 ? 10 : 6);
    const Model model = dimension == 2 ? Model(disc) : Model(ball);
    const Seed seed = model_seed(grid, 4, model);
    const Problem problem = model_problem(grid, 2, model, 8);
    const LevelSetEvolution evolution(problem, seed);
    const RegionVolumes measured = evolution.volumes(), counted = seed_volumes(seed, 2);
    EXPECT_LT(max_abs_difference(measured, counted, problem), 0.5 / 4) << dimension;
    double inside_measured = 0, inside_counted = 0;
    for (CellIndex c = 0; c < grid.cell_count(); ++c) {
      inside_measured += measured.of(c, 1);
      inside_counted += counted.of(c, 1);
    }
    EXPECT_NEAR(inside_measured / inside_counted, 1.0, 0.05) << dimension;
    const PartitionDiagnostics d = evolution.diagnostics();
    EXPECT_GT(d.band_voxels, 0);
    EXPECT_EQ(d.one_negative, d.band_voxels) << dimension;
  }
}

// After projection every voxel of the united band has exactly one negative value and a label,
// through several steps and at triple and quadruple junctions; the measured volumes tile every
// cell.
TEST(LevelSetEvolution, ProjectionKeepsAPartition) {
  for (int dimension : {2, 3}) {
    const Grid grid = unit_grid(dimension, dimension == 2 ? 10 : 6);
    const Model model = dimension == 2 ? Model(sectors) : Model(sectors_and_ball);
    const int materials = dimension == 2 ? 3 : 4;
    const Seed seed = model_seed(grid, 4, model);
    const Problem problem = model_problem(grid, materials, model, 8);
    LevelSetEvolution evolution(problem, seed);
    for (int step = 0; step < 6; ++step) {
      evolution.step(0.5, 0.75);
      const PartitionDiagnostics d = evolution.diagnostics();
      EXPECT_EQ(d.unlabeled, 0);
      EXPECT_EQ(d.many_negative, 0);
      EXPECT_EQ(d.one_negative + d.none_negative, d.band_voxels);
      EXPECT_LT(d.none_negative, d.band_voxels / 1000 + 1) << "exact ties only";
      const RegionVolumes v = evolution.volumes();
      double worst = 0;
      for (CellIndex c = 0; c < grid.cell_count(); ++c) {
        double sum = 0;
        for (const MaterialFraction& e : v.cell(c)) sum += e.fraction;
        worst = std::max(worst, std::abs(sum / grid.cell_volume(c) - 1));
      }
      EXPECT_LT(worst, 1e-9) << dimension << " step " << step;
    }
  }
}

// The mesh closes every region with shared interfaces, at junctions and on non-uniform grids,
// and the metric's volumes are the evolution's own.
TEST(LevelSetEvolution, ExtractsAWatertightPartitionWhoseVolumesTheMetricConfirms) {
  for (int dimension : {2, 3}) {
    const Grid grid = unit_grid(dimension, dimension == 2 ? 10 : 6);
    const Model model = dimension == 2 ? Model(sectors) : Model(sectors_and_ball);
    const int materials = dimension == 2 ? 3 : 4;
    const Seed seed = model_seed(grid, 4, model);
    const Problem problem = model_problem(grid, materials, model, 8);
    LevelSetEvolution evolution(problem, seed);
    for (int step = 0; step < 3; ++step) {
      const Reconstruction mesh = evolution.mesh();
      expect_closed_partition(problem, mesh);
      EXPECT_LT(max_abs_difference(region_volumes(grid, mesh), evolution.volumes(), problem), 1e-9)
          << dimension << " step " << step;
      EXPECT_NEAR(score(problem, mesh).e_mixed, evolution.error(), 1e-9);
      for (MaterialId m = 0; m < materials; ++m)
        EXPECT_EQ(region_components(mesh, m).solid_components, 1) << dimension << " material " << m;
      evolution.step(0.5, 0.75);
    }
  }
  const Grid stretched = make_grid(3, {std::vector<double>{0, 0.1, 0.3, 0.6, 1.0},
                                       std::vector<double>{0, 0.5, 0.7, 1.0},
                                       std::vector<double>{0, 0.25, 0.5, 0.75, 1.0}},
                                   "test");
  const Seed seed = model_seed(stretched, 3, sectors_and_ball);
  const Problem problem = model_problem(stretched, 4, sectors_and_ball, 6);
  LevelSetEvolution evolution(problem, seed);
  evolution.step(0.5, 0.75);
  expect_closed_partition(problem, evolution.mesh());
}

// A disc and a ball from their blocky seeds: the measured error falls under evolution.
TEST(LevelSetEvolution, ErrorDecreasesOnADiscAndABall) {
  for (int dimension : {2, 3}) {
    const Grid grid = unit_grid(dimension, dimension == 2 ? 12 : 8);
    const Model model = dimension == 2 ? Model(disc) : Model(ball);
    const Seed seed = model_seed(grid, 4, model);
    const Problem problem = model_problem(grid, 2, model, 16);
    LevelSetEvolution evolution(problem, seed);
    const double initial = evolution.error();
    const LevelSetRun run = run_evolution(evolution, quick_options(40));
    EXPECT_LT(evolution.error(), 0.5 * initial) << dimension;
    EXPECT_EQ(run.trace.size(), std::size_t(run.steps));
    const Reconstruction mesh = evolution.mesh();
    expect_closed_partition(problem, mesh);
    EXPECT_NEAR(score(problem, mesh).e_mixed, evolution.error(), 1e-9);
  }
}

bool same_mesh(const Reconstruction& a, const Reconstruction& b) {
  if (a.points != b.points || a.faces.size() != b.faces.size()) return false;
  for (std::size_t f = 0; f < a.faces.size(); ++f)
    if (a.faces[f].vertex != b.faces[f].vertex || a.faces[f].front != b.faces[f].front ||
        a.faces[f].back != b.faces[f].back)
      return false;
  return true;
}

// A step cancelled part-way leaves the evolution as it was: the next steps are those of an
// evolution never cancelled, bit for bit. A set flag also stops the construction.
TEST(LevelSetEvolution, CancelledStepLeavesTheEvolutionAsItWas) {
  const Grid grid = unit_grid(3, 6);
  const Seed seed = model_seed(grid, 4, sectors_and_ball);
  const Problem problem = model_problem(grid, 4, sectors_and_ball, 6);
  CancelFlag cancel{true};
  const RunControl cancelled(Observer{}, &cancel);
  EXPECT_THROW(LevelSetEvolution(problem, seed, {}, cancelled), Cancelled);
  LevelSetEvolution reference(problem, seed), interrupted(problem, seed);
  reference.step(0.5, 0.75);
  interrupted.step(0.5, 0.75);
  const double error = interrupted.error();
  const Reconstruction before = interrupted.mesh();
  EXPECT_THROW(interrupted.step(0.5, 0.75, cancelled), Cancelled);
  EXPECT_EQ(interrupted.steps(), 1);
  EXPECT_EQ(interrupted.error(), error);
  EXPECT_TRUE(same_mesh(interrupted.mesh(), before));
  for (int i = 0; i < 2; ++i) {
    reference.step(0.5, 0.75);
    interrupted.step(0.5, 0.75);
  }
  EXPECT_EQ(interrupted.steps(), 3);
  EXPECT_EQ(interrupted.error(), reference.error());
  EXPECT_TRUE(same_mesh(interrupted.mesh(), reference.mesh()));
}

Reconstruction evolved_mesh(const Problem& problem, const Seed& seed, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  LevelSetEvolution evolution(problem, seed);
  run_evolution(evolution, quick_options(5));
  return evolution.mesh();
}

TEST(LevelSetEvolution, IsTheSameForOneAndTwoThreads) {
  const Grid grid = unit_grid(3, 6);
  const Seed seed = model_seed(grid, 4, sectors_and_ball);
  const Problem problem = model_problem(grid, 4, sectors_and_ball, 6);
  const Reconstruction one = evolved_mesh(problem, seed, 1);
  const Reconstruction two = evolved_mesh(problem, seed, 2);
  ASSERT_EQ(one.points.size(), two.points.size());
  ASSERT_EQ(one.faces.size(), two.faces.size());
  EXPECT_TRUE(one.points == two.points);
  for (std::size_t f = 0; f < one.faces.size(); ++f) {
    EXPECT_EQ(one.faces[f].vertex, two.faces[f].vertex);
    EXPECT_EQ(one.faces[f].front, two.faces[f].front);
    EXPECT_EQ(one.faces[f].back, two.faces[f].back);
  }
}

TEST(LevelSetStrategy, EvolvesThroughTheRegistryAndSavesTheLevelSets) {
  const auto path = std::filesystem::temp_directory_path() / "vamir_levelset_test.vdb";
  std::filesystem::remove(path);
  StrategyRegistry registry;
  LevelSetOptions defaults;
  defaults.save_path = path.string();
  register_levelset_strategy(registry, defaults);
  EvolutionParameters parameters;
  parameters.max_sweeps = 3;
  const auto strategy = registry.create("levelset", parameters);
  EXPECT_EQ(strategy->name(), "levelset");
  const Grid grid = unit_grid(2, 8);
  const Seed seed = model_seed(grid, 4, sectors);
  const Problem problem = model_problem(grid, 3, sectors, 8);
  const StrategyResult result = strategy->evolve(problem, seed);
  EXPECT_EQ(result.iterations, 3);
  EXPECT_EQ(result.trace.size(), 3u);
  EXPECT_EQ(result.reconstruction.materials, problem.materials);
  expect_closed_partition(problem, result.reconstruction);
  ASSERT_TRUE(std::filesystem::exists(path));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes.substr(0, 4), std::string("\x20\x42\x44\x56", 4)) << "OpenVDB's magic number";
  for (const std::string& name : problem.materials) EXPECT_NE(bytes.find(name), std::string::npos);
  std::filesystem::remove(path);
}

// OpenVDB's own reader (vdb_print, from Debian's libopenvdb-tools) finds one level-set grid per
// material, named after it, in world units on a uniform grid of cubic cells.
TEST(LevelSetEvolution, SavedLevelSetsReadBackInOpenVdbsTools) {
  if (std::system("command -v vdb_print > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "vdb_print (Debian package libopenvdb-tools) is not installed";
  const auto dir = std::filesystem::temp_directory_path();
  const auto path = dir / "vamir_levelset_print_test.vdb", listing = dir / "vamir_levelset_print_test.txt";
  const Grid grid = unit_grid(3, 6);
  const Seed seed = model_seed(grid, 4, sectors_and_ball);
  const Problem problem = model_problem(grid, 4, sectors_and_ball, 4);
  LevelSetEvolution evolution(problem, seed);
  evolution.step(0.5, 0.75);
  evolution.save(path.string());
  const std::string command = "vdb_print -l '" + path.string() + "' > '" + listing.string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(listing);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string& name : problem.materials) EXPECT_NE(text.find("Name: " + name + "\n"), std::string::npos) << text;
  std::size_t level_sets = 0;
  for (std::size_t at = text.find("class: level set"); at != std::string::npos; at = text.find("class: level set", at + 1))
    ++level_sets;
  EXPECT_EQ(level_sets, problem.materials.size());
  EXPECT_NE(text.find("vamir_distance_units: world"), std::string::npos);
  EXPECT_NE(text.find("voxel size: 0.0417"), std::string::npos) << "a cell of 1/6 over R = 4 voxels";
  std::filesystem::remove(path);
  std::filesystem::remove(listing);
}

TEST(LevelSetStrategy, MapsCommonParametersOntoItsOptions) {
  EvolutionParameters p;
  p.alpha = 0.2;
  p.max_sweeps = 7;
  p.tau = 0.1;
  p.random_seed = 9;
  const LevelSetOptions o = levelset_options(p);
  const LevelSetOptions defaults;
  EXPECT_EQ(o.alpha, 0.2);
  EXPECT_DOUBLE_EQ(o.beta / o.alpha, defaults.beta / defaults.alpha);
  EXPECT_EQ(o.max_steps, 7);
  EXPECT_EQ(o.random_seed, 9u);
  p.beta = -1;
  EXPECT_THROW(levelset_options(p), UsageError);
  LevelSetOptions bad;
  bad.max_step = 1.5;
  EXPECT_THROW(check_options(bad), UsageError);
  const LevelSetStrategy s(EvolutionParameters{});
  bool echoed_r = false;  // 0: the Seed's D, which the strategy does not hold
  for (const auto& [name, value] : s.parameters()) echoed_r = echoed_r || (name == "R" && value == 0);
  EXPECT_TRUE(echoed_r);
}

TEST(LevelSetStrategy, RejectsASeedOfAnotherGrid) {
  const Seed seed = model_seed(unit_grid(2, 6), 4, disc);
  const Problem problem = model_problem(unit_grid(2, 8), 2, disc, 4);
  EXPECT_THROW(LevelSetEvolution(problem, seed), UsageError);
}

}  // namespace
