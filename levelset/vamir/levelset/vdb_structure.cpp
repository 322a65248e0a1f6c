#include "vamir/levelset/detail/vdb_structure.h"

#include <openvdb/Metadata.h>
#include <openvdb/io/DelayedLoadMetadata.h>
#include <openvdb/openvdb.h>

#include <algorithm>
#include <cstdint>
#include <limits>

#include "vamir/error.h"

namespace vamir::levelset::detail {
namespace {

// Format versions at which OpenVDB 10's readers (io/Archive.cc, io/GridDescriptor.cc,
// MetaMap.cc) start to read a field.
constexpr std::uint32_t oldest_checked_version = 211;    // library version numbers
constexpr std::uint32_t grid_offsets_version = 212;      // the has-grid-offsets flag
constexpr std::uint32_t instancing_version = 216;        // instance parent names
constexpr std::uint32_t text_uuid_version = 218;         // the UUID as 36 characters
constexpr std::uint32_t file_compression_version = 220;  // a file-wide compression flag...
constexpr std::uint32_t grid_compression_version = 222;  // ...replaced by one per grid
constexpr std::size_t binary_uuid_bytes = 16, text_uuid_bytes = 36;
/// The least a grid descriptor takes: three empty strings and three stream positions.
constexpr std::size_t least_descriptor_bytes = 3 * 4 + 3 * 8;
/// The least a metadata entry takes: two empty strings and a size.
constexpr std::size_t least_metadata_bytes = 3 * 4;

/// Reads the file's little-endian fields in order, refusing any length that reaches past its end.
class Cursor {
 public:
  Cursor(std::string_view bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  std::size_t position() const { return at_; }
  std::size_t remaining() const { return bytes_.size() - at_; }

  std::uint64_t unsigned_field(int count, const std::string& part) {
    require(std::size_t(count), part);
    std::uint64_t v = 0;
    for (int i = count - 1; i >= 0; --i)
      v = (v << 8) | static_cast<unsigned char>(bytes_[at_ + std::size_t(i)]);
    at_ += std::size_t(count);
    return v;
  }
  std::uint32_t u32(const std::string& part) { return std::uint32_t(unsigned_field(4, part)); }
  std::int64_t i64(const std::string& part) { return std::int64_t(unsigned_field(8, part)); }

  /// An OpenVDB string (io.h, readString): a 32-bit length, then that many bytes.
  std::string_view string(const std::string& part) {
    const std::uint32_t length = u32(part);
    require(length, part);
    const std::string_view s = bytes_.substr(at_, length);
    at_ += length;
    return s;
  }

  void skip(std::uint64_t count, const std::string& part) {
    require(count, part);
    at_ += std::size_t(count);
  }

  void move_to(std::int64_t position, const std::string& part) {
    if (position < std::int64_t(at_) || std::uint64_t(position) > bytes_.size())
      corrupt(part + " points to byte " + std::to_string(position) + ", outside bytes " +
              std::to_string(at_) + "-" + std::to_string(bytes_.size()) + " of the file");
    at_ = std::size_t(position);
  }

  [[noreturn]] void corrupt(const std::string& what) const {
    throw InputError(path_ + ": the VDB file is corrupt: " + what);
  }

 private:
  void require(std::uint64_t count, const std::string& part) const {
    if (count > remaining())
      corrupt(part + " declares " + std::to_string(count) + " bytes at byte " +
              std::to_string(at_) + ", past the end of the file (" + std::to_string(bytes_.size()) +
              " bytes)");
  }

  std::string_view bytes_;
  const std::string& path_;
  std::size_t at_ = 0;
};

/// io::DelayedLoadMetadata::readValue sizes its tables by the entry count it reads before the
/// tables' bytes, whether they are stored compressed or not.
void check_delayed_load_table(Cursor& in, std::uint32_t value_bytes, std::size_t file_bytes,
                              const std::string& part) {
  const std::size_t end = in.position() + value_bytes;
  if (value_bytes == 0) return;
  const std::uint32_t count = in.u32(part + " (entry count)");
  if (count > file_bytes)
    in.corrupt(part + " declares " + std::to_string(count) +
               " entries, more than the file has "
               "bytes (" +
               std::to_string(file_bytes) + ")");
  const std::uint32_t mask_bytes = in.u32(part + " (mask size)");
  in.skip(mask_bytes > 0 ? mask_bytes : count, part + " (mask)");
  const std::uint32_t size_bytes = in.u32(part + " (size table size)");
  if (size_bytes != std::numeric_limits<std::uint32_t>::max())
    in.skip(
        size_bytes > 0 ? std::uint64_t(size_bytes) : std::uint64_t(count) * sizeof(std::int64_t),
        part + " (size table)");
  if (in.position() > end)
    in.corrupt(part + " holds more than the " + std::to_string(value_bytes) + " bytes it declares");
  in.move_to(std::int64_t(end), part);
}

/// One metadata value (Metadata::read): its size, then the value. Typed values are read by their
/// type's size whatever the declared size says, strings and unknown types by the declared size.
void check_metadata_value(Cursor& in, const std::string& type, std::size_t file_bytes,
                          const std::string& part) {
  const std::uint32_t value_bytes = in.u32(part + " (size)");
  if (type == openvdb::io::DelayedLoadMetadata::staticTypeName()) {
    check_delayed_load_table(in, value_bytes, file_bytes, part);
    return;
  }
  if (type != openvdb::StringMetadata::staticTypeName() &&
      openvdb::Metadata::isRegisteredType(type)) {
    const std::uint32_t own_bytes = openvdb::Metadata::createMetadata(type)->size();
    if (value_bytes != own_bytes)
      in.corrupt(part + " of type " + type + " declares " + std::to_string(value_bytes) +
                 " bytes, not its type's " + std::to_string(own_bytes));
  }
  in.skip(value_bytes, part);
}

/// A metadata map (MetaMap::readMeta): an entry count, then name, type and value of each.
void check_metadata(Cursor& in, std::size_t file_bytes, const std::string& owner) {
  const std::uint32_t count = in.u32(owner + " metadata count");
  if (std::uint64_t(count) * least_metadata_bytes > in.remaining())
    in.corrupt(owner + " declares " + std::to_string(count) +
               " metadata entries, more than the rest of the file can hold");
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::string entry = owner + " metadata entry " + std::to_string(i);
    const std::string name(in.string(entry + " (name)"));
    const std::string type(in.string(entry + " (type name)"));
    check_metadata_value(in, type, file_bytes, owner + " metadata '" + name + "'");
  }
}

void check_header(Cursor& in, std::uint32_t version, bool& has_grid_offsets) {
  in.skip(8 + 4, "the header");  // magic number and format version, checked by the caller
  if (version < oldest_checked_version)
    in.corrupt("format version " + std::to_string(version) + " is older than this reader checks (" +
               std::to_string(oldest_checked_version) + ")");
  in.skip(8, "the header's library version");
  has_grid_offsets = version >= grid_offsets_version && in.unsigned_field(1, "the header") != 0;
  if (version >= file_compression_version && version < grid_compression_version)
    in.skip(1, "the header's compression flag");
  in.skip(version >= text_uuid_version ? text_uuid_bytes : binary_uuid_bytes, "the header's UUID");
}

/// A grid's descriptor (GridDescriptor::read), then the start of its own data (Archive::readGrid):
/// compression flags, metadata and the transform's type name.
void check_grid(Cursor& in, std::uint32_t version, std::size_t file_bytes, bool has_grid_offsets,
                int index) {
  const std::string grid = "grid " + std::to_string(index);
  in.string(grid + " descriptor (name)");
  in.string(grid + " descriptor (type name)");
  if (version >= instancing_version) in.string(grid + " descriptor (instance parent)");
  const std::int64_t grid_position = in.i64(grid + " descriptor (grid position)");
  in.i64(grid + " descriptor (block position)");
  const std::int64_t end_position = in.i64(grid + " descriptor (end position)");
  if (has_grid_offsets && grid_position != std::int64_t(in.position()))
    in.corrupt(grid + "'s data starts at byte " + std::to_string(in.position()) +
               ", not at its descriptor's grid position " + std::to_string(grid_position));
  if (version >= grid_compression_version) in.u32(grid + " compression flags");
  check_metadata(in, file_bytes, grid);
  in.string(grid + " transform (type name)");
  if (has_grid_offsets) in.move_to(end_position, grid + "'s end position");
}

}  // namespace

void check_vdb_structure(std::string_view bytes, const std::string& path) {
  Cursor in(bytes, path);
  const std::uint32_t version =
      std::uint32_t(Cursor(bytes.substr(8), path).unsigned_field(4, "the header"));
  bool has_grid_offsets = false;
  check_header(in, version, has_grid_offsets);
  check_metadata(in, bytes.size(), "the file's");
  const std::int64_t count = std::int32_t(in.u32("the grid count"));
  if (count < 0 || std::uint64_t(count) * least_descriptor_bytes > in.remaining())
    in.corrupt("the grid count " + std::to_string(count) +
               " is negative or more than the rest of the file can hold");
  const std::int64_t checked = has_grid_offsets ? count : std::min<std::int64_t>(count, 1);
  for (std::int64_t g = 0; g < checked; ++g)
    check_grid(in, version, bytes.size(), has_grid_offsets, int(g));
}

}  // namespace vamir::levelset::detail
