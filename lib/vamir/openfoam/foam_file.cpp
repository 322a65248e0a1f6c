#include "vamir/openfoam/foam_file.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "vamir/error.h"
#include "vamir/openfoam/foam_scanner.h"

namespace vamir::inline openfoam {
namespace {

/// Largest file, after decompression, that is read into memory: about the ascii size of a
/// polyMesh at the mesh limits of limits.h, so a corrupt or malicious .gz cannot exhaust memory.
constexpr std::uint64_t max_file_bytes = std::uint64_t(1) << 34;

bool is_gzip(const std::string& bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string read_bytes(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot read the file (" + ec.message() + ")");
  if (size > max_file_bytes)
    throw InputError(path + ": the file has " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(max_file_bytes) + " vamir reads");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file (" + std::strerror(errno) + ")");
  std::string bytes(std::size_t(size), '\0');
  if (!in.read(bytes.data(), std::streamsize(size)))
    throw InputError(path + ": reading the file failed (" + std::strerror(errno) + ")");
  return bytes;
}

/// The decompressed content of a gzip stream (RFC 1952), refusing truncated or corrupt data.
std::string gunzip(const std::string& packed, const std::string& path) {
  z_stream z{};
  // 15 + 16: a gzip wrapper with the largest window (zlib manual, inflateInit2).
  if (inflateInit2(&z, 15 + 16) != Z_OK) throw InputError(path + ": zlib cannot start inflating");
  constexpr std::size_t chunk = std::size_t(1) << 20;
  std::string out;
  std::size_t fed = 0;
  int status = Z_OK;
  while (status == Z_OK) {
    if (out.size() > max_file_bytes) {
      inflateEnd(&z);
      throw InputError(path + ": the file decompresses to more than the " +
                       std::to_string(max_file_bytes) + " bytes vamir reads");
    }
    if (z.avail_in == 0 && fed < packed.size()) {
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data() + fed));
      z.avail_in = uInt(std::min(chunk, packed.size() - fed));
      fed += z.avail_in;
    }
    const std::size_t done = out.size();
    out.resize(done + chunk);
    z.next_out = reinterpret_cast<Bytef*>(out.data() + done);
    z.avail_out = uInt(chunk);
    status = inflate(&z, Z_NO_FLUSH);
    out.resize(out.size() - z.avail_out);
    if (status == Z_BUF_ERROR && z.avail_in == 0 && fed == packed.size()) break;
    if (status == Z_BUF_ERROR) status = Z_OK;
  }
  const std::string reason = z.msg ? z.msg : "";
  inflateEnd(&z);
  if (status != Z_STREAM_END)
    throw InputError(path + ": the gzip data is " +
                     (status == Z_BUF_ERROR || status == Z_OK ? std::string("truncated")
                                                              : "corrupt (" + reason + ")"));
  return out;
}

/// The width in bytes of `label=N` or `scalar=N` in an arch string.
int width_of(const std::string& arch, const std::string& key, int fallback, const Scanner& s) {
  const std::size_t at = arch.find(key + "=");
  if (at == std::string::npos) return fallback;
  const std::string bits = arch.substr(at + key.size() + 1, 2);
  if (bits == "32") return 4;
  if (bits == "64") return 8;
  s.fail("the header's arch \"" + arch + "\" gives " + key + " widths other than 32 or 64 bits");
}

FoamHeader parse_header(Scanner& s) {
  if (s.peek() == '\0' || s.word("the FoamFile header") != "FoamFile")
    s.fail("no FoamFile header; this is not an OpenFOAM data file");
  const auto entries = s.flat_dictionary("the FoamFile header");
  FoamHeader h;
  const auto entry = [&](const std::string& key) {
    const auto it = entries.find(key);
    return it == entries.end() ? std::string() : it->second;
  };
  const std::string format = entry("format");
  if (format == "binary")
    h.format = FoamFormat::binary;
  else if (format != "ascii" && !format.empty())
    s.fail("the header's format is '" + format + "'; OpenFOAM files are ascii or binary");
  h.class_name = entry("class");
  h.object = entry("object");
  std::string arch = entry("arch");
  if (arch.size() >= 2 && arch.front() == '"') arch = arch.substr(1, arch.size() - 2);
  if (arch.find("MSB") != std::string::npos) h.big_endian = true;
  h.label_bytes = width_of(arch, "label", 4, s);
  h.scalar_bytes = width_of(arch, "scalar", 8, s);
  return h;
}

}  // namespace

std::string existing_foam_path(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return path;
  if (std::filesystem::is_regular_file(path + ".gz", ec)) return path + ".gz";
  return {};
}

FoamFile read_foam_file(const std::string& path) {
  FoamFile file;
  file.path = existing_foam_path(path);
  if (file.path.empty()) throw InputError(path + ": no such file (nor " + path + ".gz)");
  file.content = read_bytes(file.path);
  if (is_gzip(file.content)) file.content = gunzip(file.content, file.path);
  Scanner s(file, 0);
  file.header = parse_header(s);
  file.body = s.position();
  return file;
}

}  // namespace vamir::openfoam
