// A small driver for vtk_polydata_readback_test.py: writes a sample reconstruction and prints
// what vamir reads from reconstruction and region files, as JSON.
//   reconstruction_io_tool sample OUT DIMENSION [ascii|binary] [zlib]
//   reconstruction_io_tool dump FILE
//   reconstruction_io_tool region FILE MATERIAL DIMENSION
// Exit codes: 0 success, 1 InputError, 2 UsageError or bad arguments.
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reconstruction_samples.h"
#include "vamir/error.h"
#include "vamir/meshio/reconstruction_io.h"

using namespace vamir;
using namespace vamir::samples;

namespace {

nlohmann::json arrays_json(const std::vector<DataArray>& arrays) {
  nlohmann::json out = nlohmann::json::object();
  for (const DataArray& a : arrays) out[a.name] = a.values;
  return out;
}

nlohmann::json reconstruction_json(const Reconstruction& r) {
  nlohmann::json out;
  out["dimension"] = r.dimension;
  out["materials"] = r.materials;
  nlohmann::json points = nlohmann::json::array();
  for (const Vec3& p : r.points) points.push_back({p.x, p.y, p.z});
  out["points"] = points;
  nlohmann::json faces = nlohmann::json::array();
  for (const Face& f : r.faces)
    faces.push_back({f.vertex[0], f.vertex[1], f.vertex[2], f.front, f.back});
  out["faces"] = faces;
  nlohmann::json v = nlohmann::json::object();
  for (const auto& [m, volume] : divergence_volumes(r)) v[std::to_string(m)] = volume;
  out["volumes"] = v;
  return out;
}

int run(const std::vector<std::string>& args) {
  if (args.size() >= 3 && args[0] == "sample") {
    const Reconstruction r = sample_reconstruction(std::stoi(args[2]));
    MeshWriteOptions options;
    if (args.size() > 3 && args[3] == "ascii") options.encoding = Encoding::ascii;
    if (args.size() > 4 && args[4] == "zlib") options.compression = Compression::zlib;
    const std::string& path = args[1];
    if (mesh_format_from_path(path) != MeshFormat::obj) {
      std::vector<double> error, height;
      for (std::size_t f = 0; f < r.faces.size(); ++f) error.push_back(double(f) / 7);
      for (const Vec3& p : r.points) height.push_back(p.y - 0.1);
      options.face_arrays = {{"cell_error", error}};
      options.point_arrays = {{"height", height}};
    }
    write_reconstruction(r, path, options);
    return 0;
  }
  if (args.size() == 2 && args[0] == "dump") {
    const ReconstructionFile file = read_reconstruction_file(args[1]);
    nlohmann::json out = reconstruction_json(file.reconstruction);
    out["face_arrays"] = arrays_json(file.face_arrays);
    out["point_arrays"] = arrays_json(file.point_arrays);
    std::cout << out.dump() << "\n";
    return 0;
  }
  if (args.size() == 4 && args[0] == "region") {
    const Reconstruction r = read_region(args[1], std::stoi(args[2]), std::stoi(args[3]));
    std::cout << reconstruction_json(r).dump() << "\n";
    return 0;
  }
  std::cerr
      << "usage: reconstruction_io_tool sample OUT DIMENSION [ascii|binary] [zlib] | dump FILE | "
         "region FILE MATERIAL DIMENSION\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
