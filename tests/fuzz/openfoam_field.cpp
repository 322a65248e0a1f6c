// Fuzz target: the OpenFOAM field reader (read_cell_values: the FoamFile header, `uniform` and
// `nonuniform List<scalar|vector>` internal fields, ascii or binary, plain or gzip).
//
// Input: two bytes, the mesh's cell count (little-endian; the reader checks the field against
// it), then the file. A file starting with gzip's magic bytes is written as `alpha.water.gz`, as
// OpenFOAM's writeCompression does, so the decompression is fuzzed too.
#include "fuzz_input.h"
#include "vamir/openfoam/fields.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::int64_t cells = data[0] | data[1] << 8;
  const std::string_view file = vamir_fuzz::as_text(data + 2, size - 2);
  const bool gzip = file.size() >= 2 && file[0] == '\x1f' && file[1] == '\x8b';
  std::filesystem::remove(vamir_fuzz::scratch_directory() / "alpha.water");
  std::filesystem::remove(vamir_fuzz::scratch_directory() / "alpha.water.gz");
  const std::string path = vamir_fuzz::write_input(gzip ? "alpha.water.gz" : "alpha.water", file);
  const std::string plain = gzip ? path.substr(0, path.size() - 3) : path;
  vamir_fuzz::accept_or_refuse([&] { vamir::read_cell_values(plain, cells); });
  return 0;
}
