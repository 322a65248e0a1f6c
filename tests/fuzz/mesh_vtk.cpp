// Fuzz target: the .vtk mesh reader, as a reconstruction file (materials) and as a region surface
// of either dimension (reconstruction_io.h), the two rule sets applied after parsing.
#include "fuzz_input.h"
#include "vamir/meshio/reconstruction_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vamir_fuzz::write_input("input.vtk", vamir_fuzz::as_text(data, size));
  vamir_fuzz::accept_or_refuse([&] { vamir::read_reconstruction_file(path); });
  vamir_fuzz::accept_or_refuse([&] { vamir::read_region(path, 0, 3); });
  vamir_fuzz::accept_or_refuse([&] { vamir::read_region(path, 1, 2); });
  return 0;
}
