// Fuzz target: read_vdb_fractions on OpenVDB .vdb files. OpenVDB trusts the sizes it reads
// (vdb_fractions.h, "Damage"), so run.sh gives this target a malloc limit under which such an
// over-allocation is reported like any other finding.
#include "fuzz_input.h"
#include "vamir/levelset/vdb_fractions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = vamir_fuzz::write_input("input.vdb", vamir_fuzz::as_text(data, size));
  vamir_fuzz::accept_or_refuse([&] { vamir::levelset::read_vdb_fractions(path); });
  return 0;
}
