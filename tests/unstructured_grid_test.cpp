// VTK unstructured grids on a lattice (io/detail/vtk_unstructured.h, vamir/box_lattice.h): legacy
// files of graded hexahedra written here in shuffled cell order map onto the rectilinear grid with
// the right nodes and every cell in place; quads make 2D problems; cells off the lattice fail
// naming the cell.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include "vamir/error.h"
#include "vamir/io/fraction_io.h"

using namespace vamir;

namespace {

struct Mesh {
  std::array<std::vector<double>, 3> nodes;  ///< z empty: quads in the plane z = 0
  std::vector<int> order;                    ///< the lattice cell each file cell is
};

int cells_along(const Mesh& m, int a) {
  return m.nodes[a].empty() ? 1 : int(m.nodes[a].size()) - 1;
}

/// A legacy ASCII UNSTRUCTURED_GRID of the lattice's cells in m.order, with one material `a`
/// whose fraction is the cell's lattice index / cells (and `b` the rest).
std::string legacy_file(const Mesh& m) {
  const int nx = cells_along(m, 0), ny = cells_along(m, 1), nz = cells_along(m, 2);
  const bool flat = m.nodes[2].empty();
  const int px = nx + 1, py = ny + 1, pz = flat ? 1 : nz + 1;
  std::ostringstream out;
  out.precision(17);
  out << "# vtk DataFile Version 4.2\ntest\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS "
      << px * py * pz << " double\n";
  for (int k = 0; k < pz; ++k)
    for (int j = 0; j < py; ++j)
      for (int i = 0; i < px; ++i)
        out << m.nodes[0][i] << ' ' << m.nodes[1][j] << ' ' << (flat ? 0.0 : m.nodes[2][k]) << '\n';
  const int corners = flat ? 4 : 8;
  out << "CELLS " << m.order.size() << ' ' << m.order.size() * (corners + 1) << '\n';
  const auto point = [&](int i, int j, int k) { return i + px * (j + py * k); };
  for (const int g : m.order) {
    const int i = g % nx, j = (g / nx) % ny, k = g / (nx * ny);
    out << corners << ' ' << point(i, j, k) << ' ' << point(i + 1, j, k) << ' '
        << point(i + 1, j + 1, k) << ' ' << point(i, j + 1, k);
    if (!flat)
      out << ' ' << point(i, j, k + 1) << ' ' << point(i + 1, j, k + 1) << ' '
          << point(i + 1, j + 1, k + 1) << ' ' << point(i, j + 1, k + 1);
    out << '\n';
  }
  out << "CELL_TYPES " << m.order.size() << '\n';
  for (std::size_t c = 0; c < m.order.size(); ++c) out << (flat ? 9 : 12) << '\n';
  out << "CELL_DATA " << m.order.size() << "\nFIELD f 2\nvf_a 1 " << m.order.size() << " double\n";
  for (const int g : m.order) out << double(g) / double(m.order.size()) << '\n';
  out << "vf_b 1 " << m.order.size() << " double\n";
  for (const int g : m.order) out << 1 - double(g) / double(m.order.size()) << '\n';
  return out.str();
}

std::string write_temp(const std::string& text, const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("vamir_ug_" + std::to_string(getpid()) + "_" + name))
                               .string();
  std::ofstream(path) << text;
  return path;
}

std::vector<int> shuffled(int n) {
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  return order;
}

}  // namespace

TEST(UnstructuredGrid, GradedHexahedraInAnyOrderMapCellByCell) {
  Mesh m;
  m.nodes = {{{0, 0.1, 0.3, 0.7, 1.5}, {-1, -0.5, 0.25, 1}, {2, 2.01, 2.03}}};
  m.order = shuffled(4 * 3 * 2);
  const std::string path = write_temp(legacy_file(m), "graded.vtk");
  const Problem p = read_fractions(path);
  std::filesystem::remove(path);
  ASSERT_EQ(p.grid.dimension, 3);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(p.grid.nodes[a], m.nodes[a]) << a;
  ASSERT_EQ(p.materials, (std::vector<std::string>{"a", "b"}));
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c)
    EXPECT_DOUBLE_EQ(p.fractions.of(c, 0), double(c) / 24.0) << c;
}

TEST(UnstructuredGrid, QuadsMakeA2DProblem) {
  Mesh m;
  m.nodes = {{{0, 1, 2, 4}, {0, 0.5, 1}, {}}};
  m.order = shuffled(6);
  const std::string path = write_temp(legacy_file(m), "quads.vtk");
  const Problem p = read_fractions(path);
  std::filesystem::remove(path);
  ASSERT_EQ(p.grid.dimension, 2);
  EXPECT_EQ(p.grid.nodes[0], m.nodes[0]);
  for (CellIndex c = 0; c < 6; ++c) EXPECT_DOUBLE_EQ(p.fractions.of(c, 0), double(c) / 6.0);
}

TEST(UnstructuredGrid, CellsOffTheLatticeAreNamed) {
  Mesh m;
  m.nodes = {{{0, 1, 2}, {0, 1, 2}, {0, 1}}};
  m.order = {0, 1, 2, 3};
  std::string text = legacy_file(m);
  // One cell written twice, where the last should be.
  m.order = {0, 1, 2, 2};
  const std::string twice = write_temp(legacy_file(m), "twice.vtk");
  try {
    read_fractions(twice);
    ADD_FAILURE() << "a cell filled twice was read";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(twice + ": cell 3 fills lattice cell (0, 1, 0)", 0), 0u) << message;
    EXPECT_NE(message.find("rectilinear lattice"), std::string::npos) << message;
  }
  std::filesystem::remove(twice);
  // A tetrahedron (type 10) where a hexahedron was.
  const std::size_t types = text.find("CELL_TYPES 4\n12\n");
  ASSERT_NE(types, std::string::npos);
  text.replace(types, 16, "CELL_TYPES 4\n10\n");
  const std::string tetra = write_temp(text, "tetra.vtk");
  try {
    read_fractions(tetra);
    ADD_FAILURE() << "a tetrahedron was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(tetra + ": cell 0 has VTK cell type 10", 0), 0u)
        << e.what();
  }
  std::filesystem::remove(tetra);
}
