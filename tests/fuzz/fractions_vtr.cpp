// Fuzz target: read_fractions on VTK XML RectilinearGrid (.vtr): ascii, base64, raw appended, zlib
// (read_fractions recognizes the format by content, so this target differs from its siblings by
// its seed corpus, corpus/fractions_vtr/).
#include "fuzz_input.h"
#include "vamir/io/fraction_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vamir_fuzz::write_input("input.vtr", vamir_fuzz::as_text(data, size));
  vamir_fuzz::accept_or_refuse([&] { vamir::read_fractions(path); });
  return 0;
}
