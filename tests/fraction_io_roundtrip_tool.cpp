// Drives vamir's fraction readers and writers for vtk_readback_test.py, which checks them against
// VTK itself. `write DIR` writes the sample problems (the same formulas as the script) in every
// format and layout; `read FILE` prints the problem read from FILE as JSON.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "vamir/error.h"
#include "vamir/io/fraction_io.h"

using namespace vamir;

namespace {

// Cell c: pure "steel 304" when c % 7 == 0, else water (c % 5) / 8, "oil & gas" the rest of
// one half and "steel 304" one half; temperature 300 + c / 2.
Problem sample(const std::string& name) {
  Problem p;
  const std::vector<double> x{0, 0.1, 0.35, 0.7, 1.2}, y{-1, -0.5, 0.75, 2}, z{0, 1, 3};
  if (name == "uniform3d") p.grid = make_uniform_grid(3, {4, 3, 2}, {0.5, -1, 2}, {0.25, 0.5, 1.5});
  if (name == "uniform2d") p.grid = make_uniform_grid(2, {5, 3, 1}, {-1, 0, 0}, {0.5, 0.25, 1});
  if (name == "rect3d") p.grid = make_grid(3, {x, y, z}, name);
  if (name == "rect2d") p.grid = make_grid(2, {x, y, {}}, name);
  p.materials = {"water", "oil & gas", "steel 304"};
  const CellIndex n = p.grid.cell_count();
  p.fractions = Fractions::from_dense(n, 3, [](CellIndex c, int m) {
    if (c % 7 == 0) return m == 2 ? 1.0 : 0.0;
    const double water = double(c % 5) / 8;
    return m == 0 ? water : (m == 1 ? 0.5 - water : 0.5);
  });
  CellField temperature{"temperature", {}};
  for (CellIndex c = 0; c < n; ++c) temperature.values.push_back(300 + double(c) / 2);
  p.fields.push_back(std::move(temperature));
  return p;
}

int write_all(const std::string& dir) {
  for (const std::string name : {"uniform3d", "uniform2d", "rect3d", "rect2d"}) {
    const Problem p = sample(name);
    for (const auto format_text : format_names()) {
      const FractionFormat format = format_from_name(format_text);
      if (format == FractionFormat::automatic) continue;
      if (!p.grid.is_uniform() && format_text.substr(0, 3) == "vti") continue;
      for (const auto layout :
           {WriteOptions::Layout::array_per_material, WriteOptions::Layout::multi_component}) {
        const std::string file = dir + "/" + name + "__" + std::string(format_text) + "__" +
                                 std::string(layout_name(layout)) + "." +
                                 std::string(format_text.substr(0, 3));
        write_fractions(p, file, {format, layout});
        std::cout << file << "\n";
      }
    }
  }
  return 0;
}

int print(const std::string& file) {
  const Problem p = read_fractions(file);
  nlohmann::json j;
  j["dimension"] = p.grid.dimension;
  j["nodes"] = p.grid.nodes;
  j["materials"] = p.materials;
  auto& fractions = j["fractions"] = nlohmann::json::array();
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) {
    std::vector<double> row(p.materials.size(), 0.0);
    for (const auto& e : p.fractions.cell(c)) row[std::size_t(e.material)] = e.fraction;
    fractions.push_back(row);
  }
  j["fields"] = nlohmann::json::object();
  for (const auto& f : p.fields) j["fields"][f.name] = f.values;
  std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string command = argc == 3 ? argv[1] : "";
  try {
    if (command == "write") return write_all(argv[2]);
    if (command == "read") return print(argv[2]);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: fraction_io_roundtrip_tool write DIR | read FILE\n";
  return 2;
}
