// The corpus of solver runs (data/corpus): every file is read within the solver tolerance, and
// the noise floor takes the speck regions out of interFoam's haze.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "problem_block.h"
#include "vamir/analysis/region_surfaces.h"
#include "vamir/api/problem_files.h"
#include "vamir/api/reconstruct.h"
#include "vamir/mesh/active_interface.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"
#include "vamir/topology/seed_mesh.h"
#include "vamir/validate.h"

using namespace vamir;

namespace {

const std::filesystem::path corpus = VAMIR_CORPUS_DIR;

std::vector<std::string> corpus_files() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(corpus))
    if (entry.path().extension() == ".vti") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(0, info.param.size() - 4);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

MaterialId material_named(const Problem& problem, const std::string& name) {
  for (int m = 0; m < problem.material_count(); ++m)
    if (problem.materials[m] == name) return m;
  ADD_FAILURE() << "no material " << name;
  return 0;
}

class CorpusFile : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(Corpus, HoldsTheBundledRuns) { EXPECT_EQ(corpus_files().size(), 13u); }

TEST_P(CorpusFile, IsReadWithinTheSolverTolerance) {
  const Problem p = read_problem((corpus / GetParam()).string());
  const ValidationReport& r = p.validation;
  EXPECT_LT(r.max_outside, ValidationOptions{}.solver_tolerance);
  EXPECT_LT(r.max_sum_deviation, ValidationOptions{}.solver_tolerance);
  EXPECT_LT(r.max_change, ValidationOptions{}.solver_tolerance);
  // The OpenFOAM runs write alpha below 0 (README statistics); Gerris keeps T within [0, 1].
  const bool openfoam = GetParam().starts_with("dambreak");
  EXPECT_EQ(r.clipped_cells > 0, openfoam);
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    double sum = 0;
    for (const auto& e : p.fractions.cell(c)) {
      ASSERT_GE(e.fraction, 0.0);
      ASSERT_LE(e.fraction, 1.0);
      sum += e.fraction;
    }
    ASSERT_NEAR(sum, 1.0, 4 * std::numeric_limits<double>::epsilon()) << "cell " << c;
  }
}

INSTANTIATE_TEST_SUITE_P(Every, CorpusFile, ::testing::ValuesIn(corpus_files()), test_name);

TEST(Corpus, TheNoiseFloorTakesTheSpecksOutOfTheDamBreak) {
  const Problem p = read_problem((corpus / "dambreak-N96-t0.8.vti").string());
  const MaterialId water = material_named(p, "water");
  ReconstructOptions options;
  options.seed.noise_floor = 0;
  const ReconstructResult kept = reconstruct(p, options);
  options.seed.noise_floor = 1e-3;
  const ReconstructResult cleaned = reconstruct(p, options);
  const int kept_pieces = analysis::region_components(kept.reconstruction, water).solid_components;
  const int pieces = analysis::region_components(cleaned.reconstruction, water).solid_components;
  EXPECT_LT(pieces, kept_pieces / 2) << kept_pieces << " pieces without the floor";
  EXPECT_GT(cleaned.noise_floor.cleaned_cells, 0);
  EXPECT_GT(cleaned.noise_floor.set_aside[std::size_t(water)], 0.0);
  EXPECT_EQ(cleaned.score.open_edges, 0);
}

// Cells holding between `least` and `most` of a material, and those of them left with less than
// half of it by `mesh`.
struct Traces {
  int cells = 0, traces = 0;
};

Traces traces_left(const Problem& p, const Reconstruction& mesh, double least, double most) {
  const RegionVolumes volumes = region_volumes(p.grid, mesh);
  Traces t;
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c)
    for (const MaterialFraction& e : p.fractions.cell(c)) {
      if (e.fraction < least || e.fraction > most) continue;
      ++t.cells;
      t.traces += volumes.of(c, e.material) < 0.5 * e.fraction * p.grid.cell_volume(c);
    }
  return t;
}

TEST(Corpus, ThinFilmsOfTheDamBreakKeepTheirVolume) {
  // interFoam smears the free surface over two or three cells, leaving films of a few percent of
  // a cell above it. Before the evolution held and regrew them, their cells lost the water
  // altogether (largest cell error 5.8%, E 0.069%; with slivers of up to 1.2% dropped and held
  // only above 1.2%: 1.16%, E 0.018%).
  const Problem p = read_problem((corpus / "dambreak-N96-t0.6.vti").string());
  const ReconstructResult r = reconstruct(p);
  EXPECT_EQ(r.score.open_edges, 0);
  EXPECT_LT(r.score.partition_defect, 1e-12);
  EXPECT_LT(r.score.e_max, 0.005);
  EXPECT_LT(r.score.e_mixed, 1e-4);
  // Films of 0.1-5% keep at least half of their material, all but a few, which the regrowth
  // does not reach (2 of 324 with the defaults).
  const auto [films, traces] = traces_left(p, r.reconstruction, 1e-3, 0.05);
  EXPECT_GT(films, 300);
  EXPECT_LT(traces, films / 50) << traces << " of " << films << " films left as traces";
}

TEST(Corpus, TheThreeDimensionalDamBreakRegrowsItsTraces) {
  // In 3D the smoothing moves the thin sheets of the smeared surface out of their cells, and a
  // held trace whose faces' vertices lie in the cells around is regrown only by
  // regrow_share_3d (E 0.222% and a largest cell error of 11.6% without it, no noise floor; 0.206%
  // with it and max_anneals 5, 0.150% with 20 and regrow_reach_3d).
  const Problem p = read_problem((corpus / "dambreak3d-N48-t0.6.vti").string());
  const ReconstructResult r = reconstruct(p);
  EXPECT_EQ(r.score.open_edges, 0);
  EXPECT_LT(r.score.partition_defect, 1e-12);
  EXPECT_LT(r.score.e_mixed, 1.6e-3);
  EXPECT_LT(r.score.e_max, 0.105);
}

TEST(Corpus, SmearedSurfacesRegrowTheCellsBelow) {
  // interFoam leaves a few percent of air in the cell below a cell the surface crosses; the
  // surface settles on the face between them, where none of its faces passes through the lower
  // cell, and only the cell read beside each face (regrow_reach_3d) asks for the air back. A
  // block of the 3D damBreak by its floor, 16 x 12 x 16 cells.
  const Problem p = vamir::testing::problem_block(
      read_problem((corpus / "dambreak3d-N48-t0.3.vti").string()), {0, 0, 4}, {16, 12, 20});
  const Reconstruction start = topology::seed_mesh(topology::seed(p));
  mesh::ActiveInterfaceOptions flat;
  flat.regrow_reach_3d = 0;
  const Reconstruction reached = mesh::evolve_active_interface(p, start).mesh;
  const Reconstruction unreached = mesh::evolve_active_interface(p, start, flat).mesh;
  const Score with = score(p, reached), without = score(p, unreached);
  EXPECT_EQ(with.open_edges, 0);
  EXPECT_LT(with.partition_defect, 1e-12);
  // Measured: E 0.106% against 0.112%, largest cell error 5.6% against 6.4%, 16 cells of 2-10%
  // of a material left with less than half of it against 20.
  EXPECT_LT(with.e_mixed, 0.97 * without.e_mixed);
  EXPECT_LT(with.e_max, without.e_max);
  EXPECT_LT(traces_left(p, reached, 0.02, 0.1).traces, traces_left(p, unreached, 0.02, 0.1).traces);
}

TEST(Corpus, TheFourPhaseDamBreakKeepsItsThinLayers) {
  const Problem p = read_problem((corpus / "dambreak4phase-N96-t0.5.vti").string());
  const ReconstructResult r = reconstruct(p);
  EXPECT_EQ(r.score.open_edges, 0);
  EXPECT_LT(r.score.partition_defect, 1e-12);
  EXPECT_LT(r.score.e_max, 0.01);
  EXPECT_LT(r.score.e_mixed, 3e-4);
}

TEST(Corpus, BridgesJoinTheSprayOfTheDamBreak) {
  const Problem p = read_problem((corpus / "dambreak-N96-t0.6.vti").string());
  const MaterialId water = material_named(p, "water");
  ReconstructOptions options;
  options.seed.noise_floor = 1e-3;
  const ReconstructResult apart = reconstruct(p, options);
  options.seed.bridge_islands = true;
  const ReconstructResult joined = reconstruct(p, options);
  const int before = analysis::region_components(apart.reconstruction, water).solid_components;
  const int after = analysis::region_components(joined.reconstruction, water).solid_components;
  EXPECT_LT(after, before / 4) << before << " pieces without bridges";
  EXPECT_GT(joined.seed_statistics.bridged_islands, 0);
  EXPECT_EQ(joined.score.open_edges, 0);
  EXPECT_LT(joined.score.partition_defect, 1e-12);
}
