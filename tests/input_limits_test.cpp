// The model's shared input checks: UTF-8 names, the memory budget and its sizes, the geometry
// range of grids, regular files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>

#include "vamir/api/memory_estimate.h"
#include "vamir/budget.h"
#include "vamir/cases/cases.h"
#include "vamir/error.h"
#include "vamir/grid.h"
#include "vamir/limits.h"
#include "vamir/regular_file.h"
#include "vamir/utf8.h"
#include "vamir/validate.h"

using namespace vamir;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path temporary(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("vamir_input_limits_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST(Utf8, AcceptsWellFormedText) {
  EXPECT_TRUE(is_valid_utf8(""));
  EXPECT_TRUE(is_valid_utf8("water"));
  EXPECT_TRUE(is_valid_utf8("\xc3\xa9tain"));               // é
  EXPECT_TRUE(is_valid_utf8("\xe2\x82\xac"));               // €
  EXPECT_TRUE(is_valid_utf8("\xf0\x9f\x92\xa7"));           // U+1F4A7
  EXPECT_TRUE(is_valid_utf8("\xf4\x8f\xbf\xbf"));           // U+10FFFF, the last code point
  EXPECT_TRUE(is_valid_utf8(std::string_view("a\0b", 3)));  // NUL is a code point
}

TEST(Utf8, RefusesMalformedText) {
  EXPECT_FALSE(is_valid_utf8("\xff"));
  EXPECT_FALSE(is_valid_utf8("\x80"));              // a lone continuation byte
  EXPECT_FALSE(is_valid_utf8("\xc3"));              // cut sequence
  EXPECT_FALSE(is_valid_utf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xe0\x80\xaf"));      // overlong, 3 bytes
  EXPECT_FALSE(is_valid_utf8("\xed\xa0\x80"));      // UTF-16 surrogate U+D800
  EXPECT_FALSE(is_valid_utf8("\xf4\x90\x80\x80"));  // U+110000, beyond Unicode
  EXPECT_FALSE(is_valid_utf8("\xe2\x82"));          // cut 3-byte sequence
  EXPECT_FALSE(is_valid_utf8("ok\xe2\x28\xa1"));    // bad continuation
}

TEST(Utf8, MaterialNamesNameTheFileAndThePlace) {
  EXPECT_NO_THROW(check_material_name("water", "f.vti", "material name of array 0"));
  EXPECT_EQ(message_of([] { check_material_name("a\xff", "f.vti", "material name of array 3"); }),
            "f.vti: material name of array 3 is not valid UTF-8");
  EXPECT_EQ(message_of([] { check_material_name("", "f.vti", "material name of array 1"); }),
            "f.vti: material name of array 1 is empty");
}

TEST(Utf8, ValidationRefusesBadNamesOfProblemsBuiltInMemory) {
  Problem p;
  p.grid = make_uniform_grid(2, {1, 1, 1}, {0, 0, 0}, {1, 1, 1});
  p.materials = {"a", "b\xfe"};
  p.fractions = Fractions::from_dense(1, 2, [](CellIndex, int m) { return m == 0 ? 1.0 : 0.0; });
  EXPECT_EQ(message_of([&] { validate(p, "arrays"); }),
            "arrays: the name of material 1 is not valid UTF-8");
  p.materials = {"a", ""};
  EXPECT_THROW(validate(p, "arrays"), InputError);
  p.materials = {"a", "b"};
  EXPECT_NO_THROW(validate(p, "arrays"));
}

TEST(Budget, ParsesSizes) {
  EXPECT_EQ(parse_memory_size("1000000"), 1000000);
  EXPECT_EQ(parse_memory_size("512M"), std::int64_t(512) << 20);
  EXPECT_EQ(parse_memory_size("4G"), std::int64_t(4) << 30);
  EXPECT_EQ(parse_memory_size("4g"), std::int64_t(4) << 30);
  EXPECT_EQ(parse_memory_size("4GiB"), std::int64_t(4) << 30);
  EXPECT_EQ(parse_memory_size("1.5G"), std::int64_t(3) << 29);
  EXPECT_EQ(parse_memory_size("800K"), 800 * 1024);
  EXPECT_EQ(parse_memory_size("2T"), std::int64_t(2) << 40);
  for (const char* bad : {"", "0", "-1G", "G", "4X", "4 G", "nan", "inf", "1e30", "5000000T"})
    EXPECT_THROW(parse_memory_size(bad), UsageError) << bad;
}

TEST(Budget, TextOfSizes) {
  EXPECT_EQ(memory_text(512), "512 bytes");
  EXPECT_EQ(memory_text(std::int64_t(512) << 20), "512 MiB");
  EXPECT_EQ(memory_text(std::int64_t(3) << 29), "1.5 GiB");
}

TEST(Budget, DefaultIsAShareOfTheAvailableMemory) {
  const std::int64_t limit = default_memory_limit();
  EXPECT_GT(limit, 0);
  EXPECT_EQ(limit_bytes({}), limit);
  EXPECT_EQ(limit_bytes({.bytes = 1234}), 1234);
}

TEST(Budget, ChargesAccumulateAndRefuseAboveTheLimit) {
  MemoryBudget budget({.bytes = 1000, .bytes_per_cell_after = 10});
  budget.charge(600, "f.vti", "array 'a'");
  EXPECT_EQ(budget.estimate(), 600);
  const std::string message = message_of([&] { budget.charge(500, "f.vti", "array 'b'"); });
  EXPECT_EQ(message,
            "f.vti: array 'b' brings the estimated peak memory to 1.1 KiB, above the limit of "
            "1000 bytes (--max-memory)");
  MemoryBudget cells({.bytes = 1000, .bytes_per_cell_after = 10});
  EXPECT_NO_THROW(cells.charge_cells(50, 10, "g.vtk"));  // 50 x (10 + 10)
  EXPECT_EQ(cells.estimate(), 1000);
  EXPECT_THROW(cells.charge_cells(1, 0, "g.vtk"), InputError);
}

TEST(Budget, EstimatesSaturateInsteadOfWrapping) {
  const std::int64_t max = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(saturating_product(std::int64_t(1) << 40, std::int64_t(1) << 40), max);
  EXPECT_EQ(saturating_product(3, 4), 12);
  MemoryBudget budget({.bytes = 1 << 20});
  EXPECT_THROW(budget.charge(max, "f", "x"), InputError);
  EXPECT_THROW(budget.charge(max, "f", "x"), InputError);
  EXPECT_EQ(budget.estimate(), max);
}

TEST(Budget, ReconstructionEstimateGrowsWithDAndTau) {
  CaseOptions small;
  small.resolution = 6;
  const Problem p = generate_case("spheres", small);
  ReconstructOptions options;
  options.strategy = "plic";
  const std::int64_t at5 = reconstruct_memory_estimate(p, options);
  options.seed.subdivisions = 10;
  const std::int64_t at10 = reconstruct_memory_estimate(p, options);
  EXPECT_GT(at10, 4 * at5);  // the mixed cells' D^3 subcells dominate
  options.seed.subdivisions = 5;
  options.strategy = "explicit";
  const std::int64_t coarse = reconstruct_memory_estimate(p, options);
  options.evolution.tau = min_tau;
  EXPECT_GT(reconstruct_memory_estimate(p, options), coarse);
  options.memory.bytes = 1 << 20;
  EXPECT_THROW(check_reconstruct_memory(p, options), InputError);
  options.evolution.tau = min_tau / 2;
  EXPECT_THROW(reconstruct_memory_estimate(p, options), UsageError);
}

TEST(Budget, GeneratorsAreChargedBeforeGenerating) {
  CaseOptions options;
  options.memory.bytes = std::int64_t(1) << 30;
  EXPECT_NO_THROW(generate_case("junction", options));
  options.resolution = 512;  // 2^27 cells x 160 bytes: 20 GiB
  EXPECT_THROW(generate_case("spheres", options), InputError);
  options.resolution = 2;
  options.materials = max_voronoi_sites + 1;
  EXPECT_THROW(generate_case("voronoi", options), UsageError);
}

TEST(GeometryRange, RefusesSpacingsAndCoordinatesOutsideTheRange) {
  EXPECT_NO_THROW(make_uniform_grid(3, {2, 2, 2}, {0, 0, 0}, {0.25, 0.25, 0.25}));
  EXPECT_NO_THROW(make_uniform_grid(3, {2, 2, 2}, {-1e149, 0, 0}, {1e148, 1, 1}));
  EXPECT_THROW(make_uniform_grid(3, {2, 2, 2}, {0, 0, 0}, {1e-300, 1, 1}), InputError);
  EXPECT_THROW(make_uniform_grid(3, {2, 2, 2}, {0, 0, 0}, {1, 1e200, 1}), InputError);
  EXPECT_THROW(make_uniform_grid(3, {2, 2, 2}, {0, 0, 1e300}, {1, 1, 1}), InputError);
  // A step of 1e-6 at 1e9 keeps 6 digits of the coordinates: below the relative resolution.
  EXPECT_THROW(make_uniform_grid(2, {2, 2, 1}, {1e9, 0, 0}, {1e-6, 1, 1}), InputError);
  EXPECT_NO_THROW(make_uniform_grid(2, {2, 2, 1}, {1e3, 0, 0}, {1e-6, 1, 1}));
  // 2D: z is not checked (its nodes are {0, 1} whatever is given).
  EXPECT_NO_THROW(make_uniform_grid(2, {2, 2, 1}, {0, 0, 1e300}, {1, 1, 1e-300}));
}

TEST(GeometryRange, RectilinearMessagesNameTheAxisAndTheCell) {
  const std::string message = message_of([] {
    make_grid(3, {std::vector<double>{0, 1, 2}, {0, 1}, {0, 1e-250, 1}}, "r.vtr");
  });
  EXPECT_NE(message.find("r.vtr: cell 0 along z is 1e-250 wide"), std::string::npos) << message;
  EXPECT_THROW(make_grid(3, {std::vector<double>{-1e308, 0, 1e308}, {0, 1}, {0, 1}}, "r.vtr"),
               InputError);
}

TEST(RegularFile, RefusesDirectoriesAndFifosWithoutOpeningThem) {
  const auto dir = temporary("d.obj");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(message_of([&] { read_regular_file(dir.string()); }),
            dir.string() + ": is not a regular file (a directory)");
  const auto fifo = temporary("f.obj");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A FIFO opened for reading would block here until a writer came.
  EXPECT_EQ(message_of([&] { read_regular_file(fifo.string()); }),
            fifo.string() + ": is not a regular file (a FIFO)");
  EXPECT_EQ(message_of([&] { check_regular_file(temporary("missing").string()); }),
            temporary("missing").string() + ": no such file");
  const auto file = temporary("t.obj");
  std::ofstream(file) << "v 0 0 0";
  EXPECT_EQ(read_regular_file(file.string()), "v 0 0 0");
  std::filesystem::remove_all(dir.parent_path());
}
