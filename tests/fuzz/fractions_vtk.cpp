// Fuzz target: read_fractions on VTK legacy (.vtk) STRUCTURED_POINTS and RECTILINEAR_GRID files, ASCII and BINARY
// (read_fractions recognizes the format by content, so this target differs from its siblings by
// its seed corpus, corpus/fractions_vtk/).
#include "fuzz_input.h"
#include "vamir/io/fraction_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vamir_fuzz::write_input("input.vtk", vamir_fuzz::as_text(data, size));
  vamir_fuzz::accept_or_refuse([&] { vamir::read_fractions(path); });
  return 0;
}
