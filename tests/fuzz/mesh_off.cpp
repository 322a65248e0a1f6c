// Fuzz target: the .off mesh reader, as a region surface of either dimension (reconstruction_io.h;
// .off holds no materials, so it is never a reconstruction file).
#include "fuzz_input.h"
#include "vamir/meshio/reconstruction_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vamir_fuzz::write_input("input.off", vamir_fuzz::as_text(data, size));
  vamir_fuzz::accept_or_refuse([&] { vamir::read_region(path, 0, 3); });
  vamir_fuzz::accept_or_refuse([&] { vamir::read_region(path, 1, 2); });
  return 0;
}
