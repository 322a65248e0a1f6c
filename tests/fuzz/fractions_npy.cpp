// Fuzz target: read_npy_fractions on NumPy .npy files (versions 1.0-3.0, float32/float64 of either
// byte order, C or Fortran order).
#include "fuzz_input.h"
#include "vamir/io/npy_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vamir_fuzz::write_input("input.npy", vamir_fuzz::as_text(data, size));
  vamir_fuzz::accept_or_refuse([&] { vamir::read_npy_fractions(path); });
  return 0;
}
