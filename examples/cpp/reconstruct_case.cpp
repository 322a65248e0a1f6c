// A program on the installed library: reads a fraction file, reconstructs its interfaces with
// the paper's explicit strategy, writes the mesh, and scores the written file with the metric.
//
//   reconstruct_case FRACTIONS MESH     (e.g. reconstruct_case letter-a.vti letter-a.vtp)
#include <iomanip>
#include <iostream>

#include <vamir/vamir.h>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: reconstruct_case FRACTIONS MESH\n";
    return 2;
  }
  try {
    const vamir::Problem problem = vamir::read_problem(argv[1]);
    const vamir::ReconstructResult result = vamir::reconstruct(problem, {.strategy = "explicit"});
    vamir::write_result(problem, result, argv[2]);

    // The metric needs nothing but the fractions and the mesh: score the file as written.
    const vamir::Score s = vamir::score(problem, vamir::read_reconstruction(argv[2]));
    std::cout << argv[2] << ": " << s.faces << " faces, " << s.vertices << " vertices, "
              << result.iterations << " iterations; E = " << std::setprecision(4)
              << 100 * s.e_mixed << "% (metric), max " << 100 * s.e_max << "%, open edges "
              << s.open_edges << "\n";
  } catch (const std::exception& e) {
    std::cerr << "reconstruct_case: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
