#pragma once
// What every fuzz target shares: the bytes libFuzzer gives, written where a path-based reader can
// read them, and the rule of the targets: refusing bad input with an InputError is correct, any
// other exception (std::bad_alloc, std::out_of_range, a UsageError for file content, ...) and any
// sanitizer report is a finding.
//
// The readers take paths, and the public path-based entry points are the ones the CLI calls (they
// include the checks after parsing: fraction rules, validate, reconstruction rules), so the
// targets go through them with a per-process temporary directory, removed at exit.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "vamir/error.h"

namespace vamir_fuzz {

/// This process's temporary directory (under $TMPDIR, else the system's), made on first use and
/// removed with its contents when the process exits normally. libFuzzer's -fork and -jobs modes
/// run one process per worker, so workers never share a file.
const std::filesystem::path& scratch_directory();

inline std::filesystem::path make_scratch_directory() {
  std::string pattern = (std::filesystem::temp_directory_path() / "vamir-fuzz-XXXXXX").string();
  if (!mkdtemp(pattern.data())) std::abort();
  return pattern;
}

inline void remove_scratch_directory() {
  std::error_code ignored;
  std::filesystem::remove_all(scratch_directory(), ignored);
}

inline const std::filesystem::path& scratch_directory() {
  static const std::filesystem::path dir = make_scratch_directory();
  // Registered after `dir` is made, so it runs before `dir` is destroyed.
  static const bool removed_at_exit = std::atexit(remove_scratch_directory) == 0;
  (void)removed_at_exit;
  return dir;
}

/// Writes `bytes` to `name` in the scratch directory (replacing it) and returns its path.
inline std::string write_input(std::string_view name, std::string_view bytes) {
  const std::filesystem::path path = scratch_directory() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.close();
  if (!out) std::abort();  // the machine's problem, not the reader's
  return path.string();
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `read`; an InputError (a clear refusal) is a pass, everything else escapes to libFuzzer.
template <class Read>
void accept_or_refuse(Read&& read) {
  try {
    read();
  } catch (const vamir::InputError&) {
  }
}

}  // namespace vamir_fuzz
