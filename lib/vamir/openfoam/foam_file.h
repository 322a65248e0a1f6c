#pragma once
// One OpenFOAM file in memory: the FoamFile header and the text (or bytes) after it.
//
// Every OpenFOAM data file starts with a `FoamFile { ... }` dictionary (OpenFOAM User Guide,
// "File header"). Its `format` says whether lists are written as text or as raw bytes, `class`
// what the file holds (vectorField, faceCompactList, labelList, volScalarField, ...), and `arch`
// ("LSB;label=32;scalar=64") the byte order and the widths of labels and scalars in binary lists.
// A file may be gzip-compressed (OpenFOAM's `writeCompression on` writes `name.gz`); it is then
// decompressed whole before parsing.
#include <cstdint>
#include <string>

namespace vamir::inline openfoam {

enum class FoamFormat { ascii, binary };

struct FoamHeader {
  FoamFormat format = FoamFormat::ascii;
  std::string class_name;   ///< the `class` entry, e.g. volScalarField
  std::string object;       ///< the `object` entry, e.g. alpha.water
  int label_bytes = 4;      ///< from arch "label=32" or "label=64" (default 32)
  int scalar_bytes = 8;     ///< from arch "scalar=32" or "scalar=64" (default 64)
  bool big_endian = false;  ///< arch "MSB"
};

/// A whole file, decompressed, with its header parsed.
struct FoamFile {
  std::string path;  ///< the file actually read (ending in .gz when compressed), for messages
  FoamHeader header;
  std::string content;   ///< the whole decompressed file
  std::size_t body = 0;  ///< offset of the first character after the header dictionary
};

/// `path` when that file exists, else `path.gz` when that one does, else an empty string.
std::string existing_foam_path(const std::string& path);

/// Reads `path` (or `path.gz`, see existing_foam_path) and parses its FoamFile header.
/// \throw InputError with a one-line message starting with the file's path when neither file
/// exists or can be read, the gzip data is corrupt or truncated, the file is larger than vamir
/// reads, there is no FoamFile header or it is malformed, or format/arch name something else
/// than ascii/binary, LSB/MSB and label or scalar widths of 32 or 64 bits.
FoamFile read_foam_file(const std::string& path);

}  // namespace vamir::openfoam
