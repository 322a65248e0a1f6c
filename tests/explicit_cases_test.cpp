// The explicit strategy on the paper's 3D cases at their default resolutions (section 6): the
// metric's E below 0.5%, watertight output, pure cells kept pure (the mean error over all cells
// below E), and far smoother than the blocky seed mesh (at least 2x by the mean normal angle; the
// cases give 3-27x). Slow (minutes per case): built only with -DVAMIR_SLOW_TESTS=ON and labelled
// `slow`.
#include <gtest/gtest.h>

#include <string>

#include "case_test_name.h"
#include "vamir/cases/cases.h"
#include "vamir/mesh/explicit_strategy.h"
#include "vamir/topology/seed_mesh.h"
#include "vamir/metric/score.h"
#include "vamir/topology/seed.h"

namespace vamir {
namespace {

class ExplicitCase : public testing::TestWithParam<std::string> {};

TEST_P(ExplicitCase, ReachesHalfAPercentAndStaysClosed) {
  const Problem problem = generate_case(GetParam());
  const Seed labels = seed(problem);
  const mesh::ExplicitStrategy strategy(EvolutionParameters{});
  const StrategyResult result = strategy.evolve(problem, labels);
  const Score s = score(problem, result.reconstruction);
  EXPECT_LT(s.e_mixed, 0.005);
  EXPECT_EQ(s.open_edges, 0);
  EXPECT_LT(s.partition_defect, 1e-9);
  EXPECT_LT(s.e_all, s.e_mixed);
  const double seed_angle = mean_normal_angle(seed_mesh(labels));
  EXPECT_LT(mean_normal_angle(result.reconstruction), seed_angle / 2) << "seed " << seed_angle;
}

INSTANTIATE_TEST_SUITE_P(PaperCases, ExplicitCase,
                         testing::Values("sphere-box", "spheres", "heightfield", "swirler",
                                         "bubble"),
                         [](const auto& info) { return case_test_name(info.param); });

}  // namespace
}  // namespace vamir
