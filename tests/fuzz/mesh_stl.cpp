// Fuzz target: the .stl mesh reader (ascii or binary), as a region surface of either dimension (reconstruction_io.h;
// .stl holds no materials, so it is never a reconstruction file).
#include "fuzz_input.h"
#include "vamir/meshio/reconstruction_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vamir_fuzz::write_input("input.stl", vamir_fuzz::as_text(data, size));
  vamir_fuzz::accept_or_refuse([&] { vamir::read_region(path, 0, 3); });
  vamir_fuzz::accept_or_refuse([&] { vamir::read_region(path, 1, 2); });
  return 0;
}
