// The .vdb structure check (levelset/detail/vdb_structure.h): files OpenVDB writes, through
// io::Stream (no grid offsets) and io::File (offsets, delayed-load tables), pass to their last
// byte; each length field that lies is refused, naming the part, before OpenVDB would allocate
// what it declares.
#include "vamir/levelset/detail/vdb_structure.h"

#include <gtest/gtest.h>
#include <openvdb/io/File.h>
#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vamir/error.h"

namespace fs = std::filesystem;
using vamir::levelset::detail::check_vdb_structure;

namespace {

constexpr const char* file_note = "file metadata text";

openvdb::GridPtrVec two_grids() {
  openvdb::initialize();
  openvdb::GridPtrVec grids;
  for (const char* name : {"water", "air"}) {
    auto grid = openvdb::FloatGrid::create(0.0f);
    grid->setName(name);
    grid->setTransform(openvdb::math::Transform::createLinearTransform(0.25));
    for (int i = 0; i < 20; ++i) grid->tree().setValue(openvdb::Coord(i, 2 * i, 3), 0.5f);
    grids.push_back(grid);
  }
  return grids;
}

openvdb::MetaMap file_metadata() {
  openvdb::MetaMap meta;
  meta.insertMeta("note", openvdb::StringMetadata(file_note));
  meta.insertMeta("vamir_dimension", openvdb::Int32Metadata(3));
  return meta;
}

std::string stream_written() {
  std::ostringstream out;
  openvdb::io::Stream(out).write(two_grids(), file_metadata());
  return out.str();
}

/// Grids of other value types, stored as halves and under each compression OpenVDB offers.
std::string stream_written(std::uint32_t compression, bool half) {
  openvdb::GridPtrVec grids = two_grids();
  auto velocity = openvdb::Vec3SGrid::create(openvdb::Vec3s(0, 0, 1));
  auto pressure = openvdb::DoubleGrid::create(1.0);
  auto label = openvdb::Int32Grid::create(-1);
  for (int i = 0; i < 700; i += 7) {
    velocity->tree().setValue(openvdb::Coord(i, i % 50, 1), openvdb::Vec3s(float(i), 1, 2));
    pressure->tree().setValue(openvdb::Coord(i % 90, i, -i), 0.25 * i);
    label->tree().setValue(openvdb::Coord(-i, 3, i % 30), i);
  }
  velocity->setName("velocity");
  pressure->setName("pressure");
  label->setName("label");
  grids.insert(grids.end(), {velocity, pressure, label});
  for (const auto& grid : grids) grid->setSaveFloatAsHalf(half);
  std::ostringstream out;
  openvdb::io::Stream stream(out);
  stream.setCompression(compression);
  stream.write(grids, file_metadata());
  return out.str();
}

std::string file_written() {
  const fs::path path =
      fs::temp_directory_path() / ("vamir_vdb_structure_" + std::to_string(::getpid()) + ".vdb");
  {
    openvdb::io::File file(path.string());
    file.write(two_grids(), file_metadata());
    file.close();
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), {}};
  fs::remove(path);
  return bytes;
}

/// Overwrites the 32-bit little-endian field that ends just before the first `text`.
std::string with_length_before(std::string bytes, const std::string& text, std::uint32_t value,
                               std::size_t from = 0) {
  const std::size_t at = bytes.find(text, from);
  EXPECT_NE(at, std::string::npos) << text;
  for (int i = 0; i < 4; ++i) bytes[at - 4 + std::size_t(i)] = char((value >> (8 * i)) & 0xff);
  return bytes;
}

std::string refusal(const std::string& bytes) {
  try {
    check_vdb_structure(bytes, "f.vdb");
  } catch (const vamir::InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

std::size_t descriptor_name(const std::string& bytes) { return bytes.find("water"); }

TEST(VdbStructure, FilesOpenVdbWritesPass) {
  const std::string stream = stream_written();
  const std::string file = file_written();
  EXPECT_NO_THROW(check_vdb_structure(stream, "stream.vdb"));
  EXPECT_NO_THROW(check_vdb_structure(file, "file.vdb"));
  // io::File stores grid offsets (the check reaches the second grid) and delayed-load tables.
  EXPECT_NE(file.find(openvdb::io::DelayedLoadMetadata::staticTypeName()), std::string::npos);
  EXPECT_NE(file.find("air"), std::string::npos);
}

TEST(VdbStructure, EveryCompressionAndHalfFloatsPassToTheLastByte) {
  using namespace openvdb::io;
  for (const std::uint32_t compression : std::initializer_list<std::uint32_t>{
           COMPRESS_NONE, COMPRESS_ZIP, COMPRESS_ACTIVE_MASK, COMPRESS_ZIP | COMPRESS_ACTIVE_MASK,
           COMPRESS_BLOSC | COMPRESS_ACTIVE_MASK})
    for (const bool half : {false, true}) {
      const std::string bytes = stream_written(compression, half);
      EXPECT_NO_THROW(check_vdb_structure(bytes, "f.vdb")) << compression << " " << half;
      EXPECT_THROW(check_vdb_structure(bytes.substr(0, bytes.size() - 1), "f.vdb"),
                   vamir::InputError)
          << compression << " " << half;
    }
}

TEST(VdbStructure, ALyingDescriptorStringIsRefused) {
  for (const std::string& bytes : {stream_written(), file_written()}) {
    const std::string line = refusal(with_length_before(bytes, "water", 0x7fff0000u));
    EXPECT_EQ(line.rfind("f.vdb: the VDB file is corrupt: grid 0 descriptor (name) declares "
                         "2147418112 bytes",
                         0),
              0u)
        << line;
    EXPECT_NE(line.find("past the end of the file"), std::string::npos) << line;
  }
  // The second grid's descriptor is reached through the first grid's end position.
  const std::string file = file_written();
  const std::string line = refusal(with_length_before(file, "air", 0xfffffff0u));
  EXPECT_NE(line.find("grid 1 descriptor (name)"), std::string::npos) << line;
}

TEST(VdbStructure, ALyingMetadataLengthIsRefused) {
  const std::string bytes = stream_written();
  std::string line = refusal(with_length_before(bytes, file_note, 0xfffffff0u));
  EXPECT_NE(line.find("the file's metadata 'note'"), std::string::npos) << line;
  // A typed value must declare its type's own size: OpenVDB would read 4 bytes whatever it says.
  std::string typed = bytes;
  std::memcpy(&typed[bytes.find("int32") + 5], "\x40\x00\x00\x00", 4);
  line = refusal(typed);
  EXPECT_NE(line.find("of type int32 declares 64 bytes, not its type's 4"), std::string::npos)
      << line;
  // A grid's own metadata (after its descriptor): the grid's name as string metadata.
  line = refusal(with_length_before(bytes, "water", 0xfffffff0u, descriptor_name(bytes) + 1));
  EXPECT_NE(line.find("grid 0 metadata 'name'"), std::string::npos) << line;
}

TEST(VdbStructure, ALyingCountIsRefused) {
  const std::string bytes = stream_written();
  // The grid count is the field before the first descriptor's name length.
  std::string grid_count = bytes;
  const std::size_t count_at = descriptor_name(bytes) - 8;
  std::memcpy(&grid_count[count_at], "\xff\xff\xff\x7f", 4);
  EXPECT_NE(refusal(grid_count).find("the grid count 2147483647"), std::string::npos);
  // The delayed-load table's entry count sizes two tables before their bytes are read.
  const std::string file = file_written();
  const std::string type = openvdb::io::DelayedLoadMetadata::staticTypeName();
  const std::size_t table = file.find(type) + type.size() + 4;  // past its value's size
  std::string delayed = file;
  std::memcpy(&delayed[table], "\x00\x00\x00\xf0", 4);
  EXPECT_NE(refusal(delayed).find("entries, more than the file has bytes"), std::string::npos);
}

TEST(VdbStructure, ACutFileIsRefused) {
  // The walk reaches the last byte: the trees' leaf buffers are checked too.
  for (const std::string& whole : {stream_written(), file_written()})
    EXPECT_NE(refusal(whole.substr(0, whole.size() - 1)).find("past the end of the file"),
              std::string::npos);
  const std::string bytes = stream_written();
  for (std::size_t size : {std::size_t(20), std::size_t(60), descriptor_name(bytes) + 2})
    EXPECT_NE(refusal(bytes.substr(0, size)).find("f.vdb: the VDB file is corrupt: "),
              std::string::npos)
        << size;
}

}  // namespace
