// `import vamir`: the facade (vamir/vamir.h) on NumPy arrays. Everything is computed by the C++
// library; this module only converts arrays and maps exceptions.
#include "bindings.h"

PYBIND11_MODULE(vamir, m) {
  m.doc() =
      "Smooth, watertight, volume-accurate multi-material interfaces from cell volume fractions "
      "(Anderson et al., TVCG 2010).\n\n"
      "  problem = vamir.generate('spheres', res=32)\n"
      "  mesh = vamir.reconstruct(problem)          # the explicit strategy\n"
      "  print(vamir.score(problem, mesh)['e_mixed'])  # the metric's E, from the mesh alone\n"
      "  mesh.write('spheres.vtp')\n";
  using namespace vamir::python;
  bind_errors(m);
  bind_problem(m);
  bind_reconstruction(m);
  bind_score(m);
  bind_reconstruct(m);
  bind_evolution(m);
  bind_truth(m);
}
