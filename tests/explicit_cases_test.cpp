// The explicit strategy on the paper's 3D cases at their default resolutions (section 6): the
// metric's E below 0.5%, watertight output, and smoother than the blocky seed mesh. Slow (minutes
// per case): built only with -DVAMIR_SLOW_TESTS=ON and labelled `slow`.
#include <gtest/gtest.h>

#include <string>

#include "vamir/cases.h"
#include "vamir/mesh/explicit_strategy.h"
#include "vamir/mesh/seed_mesh.h"
#include "vamir/score.h"
#include "vamir/seed.h"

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
  EXPECT_LT(mean_normal_angle(result.reconstruction), mean_normal_angle(seed_mesh(labels)));
}

INSTANTIATE_TEST_SUITE_P(PaperCases, ExplicitCase,
                         testing::Values("sphere-box", "spheres", "heightfield", "swirler", "bubble"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace vamir
