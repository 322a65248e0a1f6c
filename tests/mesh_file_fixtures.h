#pragma once
// Files shared by the mesh and region file tests: a temporary directory, written bytes, the
// one-line InputError check and a unit cube written by hand in every region format.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "vamir/error.h"
#include "vamir/vec.h"

namespace vamir::samples {

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("vamir_reconstruction_io_" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// Removes any old file first: rewriting a truncated file makes some file systems flush it.
inline std::string write_text(const std::string& path, const std::string& bytes) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

inline void expect_input_error_naming(const std::string& path, const std::function<void()>& read,
                                      const std::string& fragment = "") {
  try {
    read();
    ADD_FAILURE() << path << ": no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path, 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    if (!fragment.empty()) {
      EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
  }
}

// The region readers' cube: [0, 1]^3 bounded by outward quads.
inline constexpr const char* cube_points =
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
inline constexpr int cube_quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                         {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};

inline std::string cube_obj() {
  std::string text = "# a unit cube\no cube\n";
  std::istringstream points(cube_points);
  for (std::string line; std::getline(points, line);) text += "v " + line + "\n";
  text += "vn 0 0 1\n";
  for (const auto& q : cube_quads)
    text += "f " + std::to_string(q[0] + 1) + "//1 " + std::to_string(q[1] + 1) + "//1 " +
            std::to_string(q[2] + 1) + "//1 " + std::to_string(q[3] - 8) + "\n";
  return text;
}

inline std::string cube_off() {
  std::string text = "OFF\n# a unit cube\n8 6 12\n";
  text += cube_points;
  for (const auto& q : cube_quads)
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
            " " + std::to_string(q[3]) + " 255 0 0\n";
  return text;
}

inline std::vector<Vec3> cube_corners() {
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
}

inline std::vector<std::array<int, 3>> cube_triangles() {
  std::vector<std::array<int, 3>> t;
  for (const auto& q : cube_quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

inline std::string cube_ascii_stl() {
  const auto corners = cube_corners();
  std::string text = "solid cube\n";
  for (const auto& t : cube_triangles()) {
    text += "  facet normal 0 0 0\n    outer loop\n";
    for (const int v : t)
      text += "      vertex " + std::to_string(corners[v].x) + " " + std::to_string(corners[v].y) +
              " " + std::to_string(corners[v].z) + "\n";
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid cube\n";
}

inline std::string cube_binary_stl() {
  const auto corners = cube_corners();
  std::string bytes = "solid binary header that looks like text";
  bytes.resize(80, ' ');
  const auto put = [&](auto value) {
    bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  put(std::uint32_t(12));
  for (const auto& t : cube_triangles()) {
    for (int k = 0; k < 3; ++k) put(0.0f);
    for (const int v : t)
      for (int axis = 0; axis < 3; ++axis) put(float(corners[v][axis]));
    put(std::uint16_t(0));
  }
  return bytes;
}

inline std::string cube_vtk() {
  std::string text = "# vtk DataFile Version 4.2\ncube\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n";
  text += cube_points;
  text += "POLYGONS 6 30\n";
  for (const auto& q : cube_quads)
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
            " " + std::to_string(q[3]) + "\n";
  return text;
}

inline std::string cube_vtp() {
  std::string connectivity, offsets;
  for (int q = 0; q < 6; ++q) {
    for (const int v : cube_quads[q]) connectivity += std::to_string(v) + " ";
    offsets += std::to_string(4 * (q + 1)) + " ";
  }
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n"
         "<Piece NumberOfPoints=\"8\" NumberOfPolys=\"6\">\n<Points>\n"
         "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n" +
         std::string(cube_points) + "</DataArray>\n</Points>\n<Polys>\n" +
         "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">" + connectivity +
         "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" + offsets +
         "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

}  // namespace vamir::samples
