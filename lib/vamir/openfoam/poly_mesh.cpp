#include "vamir/openfoam/poly_mesh.h"

#include <algorithm>

#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/openfoam/foam_file.h"

namespace vamir::inline openfoam {
namespace {

std::vector<Vec3> read_points(const std::string& dir) {
  const FoamFile file = read_foam_file(dir + "/points");
  Scanner s(file);
  // A uniform list of points would put them all at one place: no mesh.
  return read_vectors(s, {max_mesh_points, 1}, "the points list");
}

void check_offsets(const CompactLists& faces, const std::string& path) {
  if (faces.offsets.empty() || faces.offsets.front() != 0)
    throw InputError(path + ": the face offsets do not start at 0");
  for (std::size_t f = 1; f < faces.offsets.size(); ++f)
    if (faces.offsets[f] < faces.offsets[f - 1])
      throw InputError(path + ": the face offsets decrease at face " + std::to_string(f - 1));
  if (faces.offsets.back() != std::int64_t(faces.labels.size()))
    throw InputError(path + ": the face offsets end at " + std::to_string(faces.offsets.back()) +
                     " but there are " + std::to_string(faces.labels.size()) + " point labels");
}

/// faceCompactList: the offsets (one more than the faces) then every face's labels in a row.
CompactLists read_faces(const std::string& dir, std::string& path) {
  const FoamFile file = read_foam_file(dir + "/faces");
  path = file.path;
  Scanner s(file);
  CompactLists faces;
  if (file.header.class_name == "faceCompactList") {
    faces.offsets = read_labels(s, {max_mesh_faces + 1, 1}, "the face offsets list");
    faces.labels = read_labels(s, {max_mesh_indices, 1}, "the face point labels list");
    check_offsets(faces, path);
  } else if (file.header.class_name == "faceList") {
    faces = read_label_lists(s, max_mesh_faces, max_mesh_indices, "the faces list");
  } else {
    throw InputError(path + ": the faces file has class '" + file.header.class_name +
                     "'; vamir reads faceList and faceCompactList");
  }
  for (std::int64_t f = 0; f < faces.size(); ++f)
    if (faces.offsets[f + 1] - faces.offsets[f] < 3)
      throw InputError(path + ": face " + std::to_string(f) + " has " +
                       std::to_string(faces.offsets[f + 1] - faces.offsets[f]) +
                       " points; a face has at least 3");
  return faces;
}

/// owner or neighbour: at most one label per face (a one-cell mesh writes owner as `6{0}`).
std::vector<std::int64_t> read_cell_labels(const std::string& dir, const std::string& name,
                                           std::int64_t faces, std::string& path) {
  const FoamFile file = read_foam_file(dir + "/" + name);
  path = file.path;
  Scanner s(file);
  return read_labels(s, {faces, faces}, "the " + name + " list");
}

std::vector<Patch> read_patches(const std::string& dir, std::int64_t faces,
                                std::int64_t internal_faces) {
  const FoamFile file = read_foam_file(dir + "/boundary");
  Scanner s(file);
  const std::int64_t n = s.count("the number of patches", max_mesh_faces);
  s.expect('(', "the patch list");
  std::vector<Patch> patches;
  for (std::int64_t p = 0; p < n; ++p) {
    Patch patch;
    patch.name = s.word_or_string("a patch name");
    const auto entries = s.flat_dictionary("patch " + patch.name);
    const auto number = [&](const char* key) {
      const auto it = entries.find(key);
      if (it == entries.end()) s.fail("patch " + patch.name + " has no " + key);
      try {
        std::size_t used = 0;
        const long long v = std::stoll(it->second, &used);
        if (used == it->second.size()) return std::int64_t(v);
      } catch (const std::exception&) {
      }
      s.fail("patch " + patch.name + " has " + key + " '" + it->second + "', not an integer");
    };
    const auto type = entries.find("type");
    patch.type = type == entries.end() ? "" : type->second;
    patch.size = number("nFaces");
    patch.start = number("startFace");
    if (patch.size < 0 || patch.start < internal_faces || patch.start + patch.size > faces)
      s.fail("patch " + patch.name + " spans faces " + std::to_string(patch.start) + " to " +
             std::to_string(patch.start + patch.size) + ", outside the boundary faces " +
             std::to_string(internal_faces) + " to " + std::to_string(faces));
    patches.push_back(std::move(patch));
  }
  s.expect(')', "the patch list");
  return patches;
}

void check_point_labels(const PolyMesh& mesh, const std::string& path) {
  const auto points = std::int64_t(mesh.points.size());
  for (std::int64_t f = 0; f < mesh.face_count(); ++f)
    for (std::int64_t i = mesh.faces.offsets[f]; i < mesh.faces.offsets[f + 1]; ++i)
      if (mesh.faces.labels[i] < 0 || mesh.faces.labels[i] >= points)
        throw InputError(path + ": face " + std::to_string(f) + " refers to point " +
                         std::to_string(mesh.faces.labels[i]) + "; the mesh has " +
                         std::to_string(points) + " points");
}

/// Checks owner and neighbour against the faces and each other, and sets the cell count.
void check_cells(PolyMesh& mesh, const std::string& owner_path, const std::string& neighbour_path) {
  if (std::int64_t(mesh.owner.size()) != mesh.face_count())
    throw InputError(owner_path + ": " + std::to_string(mesh.owner.size()) +
                     " owner cells for the " + std::to_string(mesh.face_count()) + " faces");
  if (std::int64_t(mesh.neighbour.size()) > mesh.face_count())
    throw InputError(neighbour_path + ": " + std::to_string(mesh.neighbour.size()) +
                     " neighbour cells for the " + std::to_string(mesh.face_count()) + " faces");
  // Every cell has at least 4 faces and a face at most 2 cells, so fewer cells than faces: a
  // larger label is corrupt, and would size the per-cell arrays.
  const std::int64_t limit = std::min(mesh.face_count(), max_cells);
  std::int64_t largest = -1;
  for (const auto& [labels, path] :
       {std::pair{&mesh.owner, &owner_path}, std::pair{&mesh.neighbour, &neighbour_path}})
    for (std::size_t f = 0; f < labels->size(); ++f) {
      const std::int64_t c = (*labels)[f];
      if (c < 0 || c >= limit)
        throw InputError(*path + ": face " + std::to_string(f) + " has cell label " +
                         std::to_string(c) + "; the rule is 0 to " + std::to_string(limit - 1) +
                         " (fewer cells than the mesh's faces)");
      largest = std::max(largest, c);
    }
  mesh.cell_count = largest + 1;
}

}  // namespace

PolyMesh read_poly_mesh(const std::string& directory) {
  PolyMesh mesh;
  mesh.directory = directory;
  mesh.points = read_points(directory);
  std::string faces_path, owner_path, neighbour_path;
  mesh.faces = read_faces(directory, faces_path);
  check_point_labels(mesh, faces_path);
  mesh.owner = read_cell_labels(directory, "owner", mesh.face_count(), owner_path);
  mesh.neighbour = read_cell_labels(directory, "neighbour", mesh.face_count(), neighbour_path);
  check_cells(mesh, owner_path, neighbour_path);
  mesh.patches = read_patches(directory, mesh.face_count(), std::int64_t(mesh.neighbour.size()));
  return mesh;
}

}  // namespace vamir::openfoam
