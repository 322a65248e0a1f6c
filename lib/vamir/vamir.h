#pragma once
// vamir's front door: everything a program needs to read fractions, reconstruct smooth,
// volume-accurate interfaces, score them exactly and write them (docs/ARCHITECTURE.md).
//
//   vamir::Problem problem = vamir::read_problem("case.vti");
//   vamir::ReconstructResult result = vamir::reconstruct(problem, {.strategy = "explicit"});
//   std::cout << result.score.e_mixed;  // the metric's E, from the output mesh alone
//   vamir::write_result(problem, result, "case.vtp");
#include "vamir/api/memory_estimate.h"
#include "vamir/api/problem_files.h"
#include "vamir/api/reconstruct.h"
#include "vamir/api/registry.h"
#include "vamir/api/result_files.h"
#include "vamir/api/series_inputs.h"
#include "vamir/api/truth_files.h"
#include "vamir/cases/cases.h"
#include "vamir/error.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/metric/interface_mismatch.h"
#include "vamir/metric/score.h"
#include "vamir/picture/picture.h"
#include "vamir/picture/render3d.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/strategy/compare.h"
#include "vamir/strategy/strategy.h"
#include "vamir/topology/seed.h"
#include "vamir/truth/case_truth.h"
#include "vamir/truth/interface_distance.h"
