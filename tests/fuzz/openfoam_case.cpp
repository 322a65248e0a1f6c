// Fuzz target: the OpenFOAM case reader (read_case: the polyMesh files, the lattice made of them,
// the phases list, the phase fractions and their cleaning).
//
// Input: the case's files one after another, each ended by the line `#vamir-fuzz-next-file`, in
// the order of `case_files` below; a file left out is missing from the case. The fuzzer can
// change any of them, or their number, and the reader sees a case directory of that content.
#include <array>

#include "fuzz_input.h"
#include "vamir/openfoam/case_reader.h"

namespace {

constexpr std::string_view separator = "#vamir-fuzz-next-file\n";

constexpr std::array<std::string_view, 7> case_files = {
    "constant/polyMesh/points",   "constant/polyMesh/faces",
    "constant/polyMesh/owner",    "constant/polyMesh/neighbour",
    "constant/polyMesh/boundary", "constant/transportProperties",
    "0/alpha.water",
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path dir = vamir_fuzz::scratch_directory() / "case";
  std::filesystem::remove_all(dir);
  std::string_view rest = vamir_fuzz::as_text(data, size);
  for (const std::string_view name : case_files) {
    if (rest.empty()) break;
    const std::size_t end = rest.find(separator);
    const std::string_view file = rest.substr(0, end);
    vamir_fuzz::write_input("case/" + std::string(name), file);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + separator.size());
  }
  vamir_fuzz::accept_or_refuse([&] { vamir::read_case(dir.string()); });
  return 0;
}
