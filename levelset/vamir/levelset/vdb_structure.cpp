#include "vamir/levelset/detail/vdb_structure.h"

#include <openvdb/Metadata.h>
#include <openvdb/io/DelayedLoadMetadata.h>
#include <openvdb/openvdb.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>

#include "vamir/error.h"

namespace vamir::levelset::detail {
namespace {

// OpenVDB 2 and later (format version 222, node mask compression) write the layout checked here:
// per-grid compression flags and instance parent names, the UUID as 36 characters.
constexpr std::uint32_t oldest_checked_version = 222;
constexpr std::size_t text_uuid_bytes = 36;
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

  std::string_view bytes(std::uint64_t count, const std::string& part) {
    require(count, part);
    const std::string_view s = bytes_.substr(at_, std::size_t(count));
    at_ += std::size_t(count);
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

/// One table of a delayed-load entry: its byte count (0: stored raw, count entries; UINT32_MAX for
/// the size table: absent), then a blosc block whose header (bytes 4-7: the uncompressed size)
/// sizes the table OpenVDB reserves, or the raw entries.
enum class Absence { impossible, allowed };
void check_delayed_load_column(Cursor& in, std::uint32_t count, std::size_t entry_bytes,
                               Absence absence, const std::string& part) {
  constexpr std::size_t blosc_header_bytes = 16;
  const std::uint32_t block_bytes = in.u32(part + " size");
  if (absence == Absence::allowed && block_bytes == std::numeric_limits<std::uint32_t>::max())
    return;
  if (block_bytes == 0) {
    in.skip(std::uint64_t(count) * entry_bytes, part);
    return;
  }
  const std::string_view block = in.bytes(block_bytes, part);
  if (block.size() < blosc_header_bytes)
    in.corrupt(part + " is a compressed block of " + std::to_string(block.size()) +
               " bytes, shorter than its header");
  // The writer compresses the table padded (97 masks as 128 bytes): bounded, not equal.
  const std::uint64_t uncompressed = Cursor(block.substr(4), part).unsigned_field(4, part);
  const std::uint64_t table_bytes = std::uint64_t(count) * entry_bytes;
  if (uncompressed > 2 * table_bytes + 4096)
    in.corrupt(part + " declares " + std::to_string(uncompressed) + " uncompressed bytes for " +
               std::to_string(count) + " entries of " + std::to_string(entry_bytes));
}

/// io::DelayedLoadMetadata::readValue sizes its tables by the entry count it reads before the
/// tables' bytes, whether they are stored compressed or not.
void check_delayed_load_table(Cursor& in, std::uint32_t value_bytes, std::size_t file_bytes,
                              const std::string& part) {
  const std::size_t end = in.position() + value_bytes;
  if (value_bytes == 0) return;
  const std::uint32_t count = in.u32(part + " (entry count)");
  if (count > file_bytes)
    in.corrupt(part + " declares " + std::to_string(count) +
               " entries, more than the file has bytes (" + std::to_string(file_bytes) + ")");
  check_delayed_load_column(in, count, sizeof(std::int8_t), Absence::impossible, part + " (mask)");
  check_delayed_load_column(in, count, sizeof(std::int64_t), Absence::allowed,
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

void check_header(Cursor& in, std::uint32_t version) {
  in.skip(8 + 4, "the header");  // magic number and format version, checked by the caller
  if (version < oldest_checked_version)
    in.corrupt("format version " + std::to_string(version) + " is older than this reader reads (" +
               std::to_string(oldest_checked_version) + ", OpenVDB 2)");
  in.skip(8, "the header's library version");
  in.skip(1, "the header's grid-offsets flag");  // Stream reads the grids in order either way
  in.skip(text_uuid_bytes, "the header's UUID");
}

/// The value type of a grid type name (GridDescriptor: "Tree_<value>_5_4_3", "_HalfFloat" when
/// its floating-point values are stored as halves), for the trees of plain values.
struct TreeType {
  std::size_t value_bytes = 0;   ///< in memory, and for the background and tiles
  std::size_t stored_bytes = 0;  ///< of each value in a node's compressed values
  bool halves = false;           ///< stored as halves (io::HalfReader: nothing for no values)
};

std::optional<TreeType> tree_type(std::string_view name) {
  constexpr std::string_view half_suffix = "_HalfFloat";
  const bool half = name.size() > half_suffix.size() && name.ends_with(half_suffix);
  if (half) name.remove_suffix(half_suffix.size());
  struct Known {
    std::string_view name;
    std::size_t bytes, half_bytes;
  };
  static constexpr Known known[] = {{"Tree_float_5_4_3", 4, 2},  {"Tree_double_5_4_3", 8, 2},
                                    {"Tree_int32_5_4_3", 4, 4},  {"Tree_int64_5_4_3", 8, 8},
                                    {"Tree_vec3s_5_4_3", 12, 6}, {"Tree_vec3d_5_4_3", 24, 6},
                                    {"Tree_vec3i_5_4_3", 12, 12}};
  for (const Known& k : known)
    if (name == k.name) {
      const bool halves = half && k.half_bytes != k.bytes;
      return TreeType{k.bytes, halves ? k.half_bytes : k.bytes, halves};
    }
  return std::nullopt;
}

/// Bytes of each registered transform map (math/Maps.h, read()), but the frustum, whose second
/// map is typed by a name of its own and which no axis-aligned grid has.
std::optional<std::size_t> map_bytes(std::string_view type) {
  constexpr std::size_t vec3d = 24, mat4d = 128;
  if (type == "AffineMap" || type == "UnitaryMap") return mat4d;
  if (type == "ScaleMap" || type == "UniformScaleMap") return 5 * vec3d;
  if (type == "ScaleTranslateMap" || type == "UniformScaleTranslateMap") return 6 * vec3d;
  if (type == "TranslationMap") return vec3d;
  return std::nullopt;
}

/// Bits set in a node mask as stored (NodeMask::load: 64-bit words).
std::size_t count_on(std::string_view mask) {
  std::size_t n = 0;
  for (const char c : mask) n += std::size_t(std::popcount(static_cast<unsigned char>(c)));
  return n;
}

// io::readCompressedValues (io/Compression.h): a flag saying what follows, up to two inactive
// values, a selection mask, then the values, only the active ones when the grid's compression
// has COMPRESS_ACTIVE_MASK, each block zip- or blosc-compressed behind its 64-bit length
// (a length <= 0: that many bytes stored raw).
constexpr std::uint32_t compress_zip = 0x1, compress_active_mask = 0x2, compress_blosc = 0x4;
enum NodeValueFlag : std::uint64_t {
  mask_and_no_inactive_values = 3,
  mask_and_one_inactive_value = 4,
  mask_and_two_inactive_values = 5,
  no_mask_and_all_values = 6,
  no_mask_and_one_inactive_value = 2,
};

void check_compressed_values(Cursor& in, const TreeType& type, std::uint32_t compression,
                             std::size_t values, std::string_view value_mask,
                             const std::string& part) {
  const std::uint64_t flag = in.unsigned_field(1, part + " (value flag)");
  if (flag > no_mask_and_all_values)
    in.corrupt(part + " has the unknown value flag " + std::to_string(flag));
  if (flag == no_mask_and_one_inactive_value || flag == mask_and_one_inactive_value)
    in.skip(type.value_bytes, part + " (inactive value)");
  if (flag == mask_and_two_inactive_values)
    in.skip(2 * type.value_bytes, part + " (inactive values)");
  if (flag >= mask_and_no_inactive_values && flag <= mask_and_two_inactive_values)
    in.skip(value_mask.size(), part + " (selection mask)");
  const std::size_t count = (compression & compress_active_mask) && flag != no_mask_and_all_values
                                ? count_on(value_mask)
                                : values;
  if (count == 0 && type.halves) return;
  const std::uint64_t raw_bytes = std::uint64_t(count) * type.stored_bytes;
  if (!(compression & (compress_zip | compress_blosc))) {
    in.skip(raw_bytes, part + " (values)");
    return;
  }
  const std::int64_t length = in.i64(part + " (compressed length)");
  if (length > 0) {
    in.skip(std::uint64_t(length), part + " (compressed values)");
    return;
  }
  // OpenVDB reads a raw block into the node's buffer before it compares the sizes.
  const std::uint64_t stored = length == std::numeric_limits<std::int64_t>::min()
                                   ? std::numeric_limits<std::uint64_t>::max()
                                   : std::uint64_t(-length);
  if (stored != raw_bytes)
    in.corrupt(part + " stores " + std::to_string(stored) + " raw bytes for " +
               std::to_string(count) + " values of " + std::to_string(type.stored_bytes) +
               " bytes");
  in.skip(stored, part + " (values)");
}

/// One node's topology (InternalNode/LeafNode::readTopology): its masks and tile values, then
/// its children's, depth first. Returns the leaves under it.
std::size_t check_node_topology(Cursor& in, const TreeType& type, std::uint32_t compression,
                                int level, const std::string& part) {
  constexpr int log2_dims[] = {3, 4, 5};  // leaf, lower and upper internal node (5_4_3)
  const std::size_t mask_bytes = (std::size_t(1) << (3 * log2_dims[level])) / 8;
  if (level == 0) {
    in.skip(mask_bytes, part + " (leaf value mask)");
    return 1;
  }
  const std::string_view child_mask = in.bytes(mask_bytes, part + " (child mask)");
  const std::string_view value_mask = in.bytes(mask_bytes, part + " (value mask)");
  check_compressed_values(in, type, compression, mask_bytes * 8, value_mask, part + " tiles");
  std::size_t leaves = 0;
  for (std::size_t c = count_on(child_mask); c > 0; --c)
    leaves += check_node_topology(in, type, compression, level - 1, part);
  return leaves;
}

/// The tree (Tree::readTopology, RootNode::readTopology, then Tree::readBuffers): its buffer
/// count, the root's background, tiles and children, then every leaf's voxel values. A root
/// child read at an origin already read replaces the earlier one, as in RootNode's table.
void check_tree(Cursor& in, const TreeType& type, std::uint32_t compression,
                const std::string& grid) {
  if (in.u32(grid + " tree (buffer count)") != 1)
    in.corrupt(grid +
               " tree has a buffer count "
               "other than 1");
  in.skip(type.value_bytes, grid + " tree (background)");
  const std::uint32_t tiles = in.u32(grid + " tree (tile count)");
  const std::uint32_t children = in.u32(grid + " tree (child count)");
  const std::size_t tile_bytes = 12 + type.value_bytes + 1;
  if (std::uint64_t(tiles) * tile_bytes > in.remaining())
    in.corrupt(grid + " tree declares " + std::to_string(tiles) +
               " tiles, more than the rest of the file can hold");
  in.skip(std::uint64_t(tiles) * tile_bytes, grid + " tree (tiles)");
  std::map<std::string, std::size_t> leaves_by_origin;
  for (std::uint32_t c = 0; c < children; ++c) {
    const std::string origin(in.bytes(12, grid + " tree (child origin)"));
    leaves_by_origin[origin] = check_node_topology(in, type, compression, 2, grid + " tree node");
  }
  std::size_t leaves = 0;
  for (const auto& [origin, n] : leaves_by_origin) leaves += n;
  constexpr std::size_t leaf_values = 512, leaf_mask_bytes = 64;
  for (std::size_t l = 0; l < leaves; ++l) {
    const std::string_view mask = in.bytes(leaf_mask_bytes, grid + " leaf (value mask)");
    check_compressed_values(in, type, compression, leaf_values, mask, grid + " leaf");
  }
}

/// A grid's descriptor (GridDescriptor::read), then its data (Archive::readGrid): compression
/// flags, metadata, transform and, unless it is an instance of another grid, its tree.
void check_grid(Cursor& in, std::size_t file_bytes, int index) {
  const std::string grid = "grid " + std::to_string(index);
  in.string(grid + " descriptor (name)");
  const std::string type_name(in.string(grid + " descriptor (type name)"));
  const bool instance = !in.string(grid + " descriptor (instance parent)").empty();
  in.skip(3 * 8, grid + " descriptor (stream positions)");
  const std::optional<TreeType> type = tree_type(type_name);
  if (!type)
    in.corrupt(grid + " is of type '" + type_name + "': this reader reads files whose grids " +
               "hold plain values (float, double, int32, int64, vec3s, vec3d, vec3i)");
  const std::uint32_t compression = in.u32(grid + " compression flags");
  check_metadata(in, file_bytes, grid);
  const std::string map(in.string(grid + " transform (type name)"));
  const std::optional<std::size_t> bytes = map_bytes(map);
  if (!bytes) in.corrupt(grid + " has the transform '" + map + "' (an axis-aligned one expected)");
  in.skip(*bytes, grid + " transform");
  if (!instance) check_tree(in, *type, compression, grid);
}

}  // namespace

void check_vdb_structure(std::string_view bytes, const std::string& path) {
  Cursor in(bytes, path);
  const std::uint32_t version =
      std::uint32_t(Cursor(bytes.substr(8), path).unsigned_field(4, "the header"));
  check_header(in, version);
  check_metadata(in, bytes.size(), "the file's");
  const std::int64_t count = std::int32_t(in.u32("the grid count"));
  if (count < 0 || std::uint64_t(count) * least_descriptor_bytes > in.remaining())
    in.corrupt("the grid count " + std::to_string(count) +
               " is negative or more than the rest of the file can hold");
  for (std::int64_t g = 0; g < count; ++g) check_grid(in, bytes.size(), int(g));
}

}  // namespace vamir::levelset::detail
