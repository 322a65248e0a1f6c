#include "vamir/levelset/vdb_fractions.h"

#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/levelset/detail/vdb_structure.h"
#include "vamir/limits.h"
#include "vamir/regular_file.h"
#include "vamir/utf8.h"
#include "vamir/validate.h"

namespace vamir::levelset {
namespace {

constexpr std::string_view material_prefix = "vf_";
/// File-level metadata naming the problem's dimension (VDB volumes are always 3D).
constexpr const char* dimension_key = "vamir_dimension";
/// Off-diagonal transform entries below this share of the largest scale count as zero: tools
/// that compose transforms in floating point leave rounding noise there.
constexpr double axis_alignment_tolerance = 1e-12;

void initialize_openvdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

bool is_scalar(const openvdb::GridBase& grid) {
  return grid.isType<openvdb::FloatGrid>() || grid.isType<openvdb::DoubleGrid>();
}

/// A float or double grid's values at index coordinates, through a cached accessor.
class Sampler {
 public:
  explicit Sampler(const openvdb::GridBase::ConstPtr& grid) : grid_(grid) {
    if (const auto f = openvdb::GridBase::constGrid<openvdb::FloatGrid>(grid))
      float_.emplace(f->getConstAccessor());
    else
      double_.emplace(openvdb::GridBase::constGrid<openvdb::DoubleGrid>(grid)->getConstAccessor());
  }
  double at(const openvdb::Coord& ijk) {
    return float_ ? double(float_->getValue(ijk)) : double_->getValue(ijk);
  }

 private:
  openvdb::GridBase::ConstPtr grid_;  ///< keeps the tree the accessor reads alive
  std::optional<openvdb::FloatGrid::ConstAccessor> float_;
  std::optional<openvdb::DoubleGrid::ConstAccessor> double_;
};

struct VdbContents {
  std::vector<openvdb::GridBase::ConstPtr> materials;
  std::vector<std::string> material_names;
  std::vector<openvdb::GridBase::ConstPtr> fields;
  openvdb::MetaMap::ConstPtr metadata;
};

std::uint64_t little_endian(const std::string& bytes, std::size_t at, int count) {
  std::uint64_t v = 0;
  for (int i = count - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// OpenVDB only warns about a newer format version and reads on; refuse it instead.
void check_header(const std::string& bytes, const std::string& path) {
  constexpr std::size_t magic_and_version = 12;
  if (bytes.size() < magic_and_version)
    throw InputError(path + ": not a VDB file (too short for the VDB header)");
  if (little_endian(bytes, 0, 8) != std::uint64_t(openvdb::OPENVDB_MAGIC))
    throw InputError(path + ": not a VDB file (no VDB magic number)");
  const std::uint64_t version = little_endian(bytes, 8, 4);
  if (version < 1 || version > openvdb::OPENVDB_FILE_VERSION)
    throw InputError(path + ": VDB file format version " + std::to_string(version) +
                     " is not supported (this OpenVDB reads versions up to " +
                     std::to_string(openvdb::OPENVDB_FILE_VERSION) + ")");
}

/// The most memory OpenVDB's tree may take per byte of the file it is read from: an internal
/// node of the default tree (Tree_float_5_4_3) takes 8 bytes of node table per child slot and is
/// stored as its two masks (2 bits per slot) and its compressed tile values, about 32 bytes held
/// per byte read; a leaf holds 512 values and is stored as its masks, a flag and its compressed
/// values (a constant leaf of floats in about 170 bytes: 13 per byte). Half again for the margin.
constexpr std::int64_t tree_bytes_per_file_byte = 48;

VdbContents read_contents(const std::string& path, MemoryBudget& budget) {
  std::string bytes = read_regular_file(path, budget);
  check_header(bytes, path);
  detail::check_vdb_structure(bytes, path);
  budget.charge(saturating_product(std::int64_t(bytes.size()), tree_bytes_per_file_byte), path,
                "reading its " + std::to_string(bytes.size()) + " bytes into OpenVDB trees");
  // OpenVDB reads past the end of a cut file into values it never checks (string lengths, block
  // sizes); a stream that throws at its end stops it at the first such read.
  std::istringstream in(std::move(bytes));
  in.exceptions(std::ios::failbit | std::ios::badbit | std::ios::eofbit);
  openvdb::GridPtrVecPtr grids;
  VdbContents contents;
  try {
    openvdb::io::Stream stream(in, false);  // grids with or without offsets, no delayed loading
    grids = stream.getGrids();
    contents.metadata = stream.getMetadata();
  } catch (const std::ios_base::failure&) {
    throw InputError(path + ": the VDB file is truncated or corrupt (its data ends too early)");
  } catch (const std::exception& e) {
    throw InputError(path + ": OpenVDB cannot read the file (" + one_line(e.what()) + ")");
  }
  std::vector<openvdb::GridBase::ConstPtr> scalar;
  for (const auto& grid : *grids)
    if (is_scalar(*grid)) scalar.push_back(grid);
  if (scalar.empty())
    throw InputError(path + ": the file holds no float or double grid (one per material)");
  const bool prefixed = std::any_of(scalar.begin(), scalar.end(), [](const auto& g) {
    return g->getName().size() > material_prefix.size() &&
           starts_with(g->getName(), material_prefix);
  });
  for (const auto& grid : scalar) {
    const std::string& name = grid->getName();
    const bool material =
        !prefixed || (name.size() > material_prefix.size() && starts_with(name, material_prefix));
    if (!material) {
      contents.fields.push_back(grid);
      continue;
    }
    const std::size_t m = contents.materials.size();
    contents.materials.push_back(grid);
    contents.material_names.push_back(prefixed       ? name.substr(material_prefix.size())
                                      : name.empty() ? "material_" + std::to_string(m)
                                                     : name);
    check_material_name(contents.material_names.back(), path,
                        "material name of grid " +
                            std::to_string(contents.materials.size() + contents.fields.size() - 1));
  }
  std::set<std::string> seen;
  for (const auto& name : contents.material_names)
    if (!seen.insert(name).second)
      throw InputError(path + ": two grids give the material '" + name + "'");
  return contents;
}

/// World position of index coordinate u along each axis: scale * u + translation.
struct AxisMap {
  Vec3 scale, translation;
};

AxisMap axis_map(const openvdb::math::Transform& t, const std::string& name,
                 const std::string& path) {
  if (!t.isLinear())
    throw InputError(path + ": grid '" + name +
                     "' has a non-linear (frustum) transform; vamir reads "
                     "axis-aligned grids (a scale and a translation)");
  openvdb::Mat4d m;
  try {
    m = t.baseMap()->getAffineMap()->getMat4();
  } catch (const openvdb::ArithmeticError&) {
    // OpenVDB refuses to invert a map with a zero or nearly zero scale (found by fuzzing).
    throw InputError(path + ": grid '" + name +
                     "' has a singular transform (a voxel size of 0 or nearly 0); the rule is "
                     "a finite and positive voxel size along every axis");
  }
  AxisMap map;
  double largest = 0;
  for (int a = 0; a < 3; ++a) {
    map.scale[a] = m(a, a);
    map.translation[a] = m(3, a);
    largest = std::max(largest, std::abs(m(a, a)));
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (r != c && std::abs(m(r, c)) > axis_alignment_tolerance * largest)
        throw InputError(path + ": grid '" + name +
                         "' is rotated or sheared; vamir reads "
                         "axis-aligned grids (a scale and a translation)");
  for (int a = 0; a < 3; ++a)
    if (!(map.scale[a] > 0) || !std::isfinite(map.scale[a]) || !std::isfinite(map.translation[a]))
      throw InputError(path + ": grid '" + name + "' has the voxel size " +
                       std::to_string(map.scale[a]) + " along " + "xyz"[a] +
                       "; the rule is finite and positive (no mirroring)");
  return map;
}

void check_same_transforms(const VdbContents& c, const std::string& path) {
  const openvdb::math::Transform& first = c.materials.front()->transform();
  for (const auto* list : {&c.materials, &c.fields})
    for (const auto& grid : *list)
      if (grid->transform() != first)
        throw InputError(path + ": grid '" + grid->getName() +
                         "' has another transform than grid '" + c.materials.front()->getName() +
                         "'; vamir needs one voxel lattice");
}

openvdb::CoordBBox domain_of(const VdbContents& c, const std::string& path) {
  openvdb::CoordBBox box;  // empty
  for (const auto& grid : c.materials) box.expand(grid->evalActiveVoxelBoundingBox());
  if (box.empty())
    throw InputError(path + ": no material grid has active voxels, so the domain is empty");
  return box;
}

int dimension_of(const VdbContents& c, const openvdb::CoordBBox& box, const std::string& path) {
  if (!c.metadata || !(*c.metadata)[dimension_key]) return 3;
  const auto value = c.metadata->getMetadata<openvdb::Int32Metadata>(dimension_key);
  if (!value || (value->value() != 2 && value->value() != 3))
    throw InputError(path + ": the metadata " + dimension_key + " must be the integer 2 or 3");
  if (value->value() == 2 && box.dim().z() != 1)
    throw InputError(path + ": the file is marked 2D but its domain has " +
                     std::to_string(box.dim().z()) + " voxels along z");
  return value->value();
}

/// The grid of the domain's voxels, checked against limits.h before anything is allocated.
Grid voxel_grid(const openvdb::CoordBBox& box, const AxisMap& map, int dimension,
                std::int64_t materials, std::int64_t fields, MemoryBudget& budget,
                const std::string& path) {
  std::array<std::vector<double>, 3> nodes;
  std::int64_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t n = std::int64_t(box.max()[a]) - box.min()[a] + 1;
    if (n > max_cells_per_axis)
      throw InputError(path + ": the domain has " + std::to_string(n) + " voxels along " +
                       "xyz"[a] + "; the limit is " + std::to_string(max_cells_per_axis));
    cells *= n;
  }
  if (cells > max_cells)
    throw InputError(path + ": the domain has " + std::to_string(cells) + " voxels; the limit is " +
                     std::to_string(max_cells));
  if (materials > max_materials || cells * materials > max_dense_values)
    throw InputError(path + ": " + std::to_string(materials) + " materials x " +
                     std::to_string(cells) + " voxels exceed the limits of " +
                     std::to_string(max_materials) + " materials and " +
                     std::to_string(max_dense_values) + " values");
  // A sparse tree can declare a dense domain in a few bytes (one active tile covers 4096^3
  // voxels): the dense problem it becomes is charged, on top of the trees, before it is allocated.
  budget.charge_cells(cells, 8, path);
  budget.charge(saturating_product(cells, 16 * materials + 8 * fields), path,
                std::to_string(materials) + " material and " + std::to_string(fields) +
                    " field grids over " + std::to_string(cells) + " voxels");
  for (int a = 0; a < 3; ++a) {
    const int n = box.max()[a] - box.min()[a] + 1;
    for (int i = 0; i <= n; ++i)
      nodes[a].push_back(map.scale[a] * (double(box.min()[a]) + i - 0.5) + map.translation[a]);
  }
  return make_grid(dimension, std::move(nodes), path);
}

// ---- Writing --------------------------------------------------------------------------------

void check_writable(const Problem& problem, bool prefixed, const std::string& path) {
  const CellIndex cells = problem.grid.cell_count();
  if (problem.fractions.cell_count() != cells)
    throw InputError(path + ": " + std::to_string(problem.fractions.cell_count()) +
                     " cells of fractions for a grid of " + std::to_string(cells) + " cells");
  if (problem.materials.empty()) throw InputError(path + ": the problem has no materials");
  std::set<std::string> names;
  for (const auto& m : problem.materials) {
    if (m.empty()) throw InputError(path + ": a material has an empty name");
    if (!names.insert(prefixed ? std::string(material_prefix) + m : m).second)
      throw InputError(path + ": two materials are named '" + m + "'");
  }
  for (const auto& f : problem.fields) {
    if (f.name.empty() || starts_with(f.name, material_prefix) || !names.insert(f.name).second)
      throw InputError(path + ": the field name '" + f.name +
                       "' would not read back as a field (empty, 'vf_...' or repeated)");
    if (CellIndex(f.values.size()) != cells)
      throw InputError(path + ": field '" + f.name + "' has " + std::to_string(f.values.size()) +
                       " values for " + std::to_string(cells) + " cells");
  }
}

/// Voxel (i, j, k) is centred on cell (i, j, k): index 0 maps to the first cell's centre.
openvdb::math::Transform::Ptr cell_transform(const Grid& grid) {
  const CellCoord n = grid.cells();
  openvdb::Vec3d scale, translation;
  for (int a = 0; a < 3; ++a) {
    scale[a] = (grid.nodes[a].back() - grid.nodes[a].front()) / n[a];
    translation[a] = grid.nodes[a].front() + scale[a] / 2;
  }
  // Composed step by step: building the map whole (or copying the transform) goes through an
  // affine simplification that can move the scale by an ulp.
  auto transform = std::make_shared<openvdb::math::Transform>();
  transform->preScale(scale);
  transform->postTranslate(translation);
  return transform;
}

/// The grids share `t`: Transform::copy would simplify the map again (see cell_transform).
openvdb::FloatGrid::Ptr new_grid(const std::string& name, const openvdb::math::Transform::Ptr& t,
                                 openvdb::GridClass grid_class) {
  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(0.0f);
  grid->setName(name);
  grid->setTransform(t);
  grid->setGridClass(grid_class);
  return grid;
}

}  // namespace

Problem read_vdb_fractions(const std::string& path, const MemoryLimit& memory) {
  initialize_openvdb();
  MemoryBudget budget(memory);
  const VdbContents contents = read_contents(path, budget);
  check_same_transforms(contents, path);
  const AxisMap map = axis_map(contents.materials.front()->transform(),
                               contents.materials.front()->getName(), path);
  const openvdb::CoordBBox box = domain_of(contents, path);
  const int dimension = dimension_of(contents, box, path);

  Problem p;
  p.grid = voxel_grid(box, map, dimension, std::int64_t(contents.materials.size()),
                      std::int64_t(contents.fields.size()), budget, path);
  p.materials = contents.material_names;
  const CellIndex cells = p.grid.cell_count();
  const auto voxel = [&](CellIndex c) {
    const CellCoord ijk = p.grid.coord(c);
    return box.min() + openvdb::Coord(ijk[0], ijk[1], ijk[2]);
  };
  std::deque<Sampler> materials(contents.materials.begin(), contents.materials.end());
  p.fractions = Fractions::from_dense(cells, p.material_count(), [&](CellIndex c, int m) {
    return materials[std::size_t(m)].at(voxel(c));
  });
  for (const auto& grid : contents.fields) {
    Sampler field(grid);
    CellField f{grid->getName(), std::vector<double>(std::size_t(cells))};
    for (CellIndex c = 0; c < cells; ++c) f.values[std::size_t(c)] = field.at(voxel(c));
    p.fields.push_back(std::move(f));
  }
  validate(p, path);
  return p;
}

void write_vdb_fractions(const Problem& problem, const std::string& path) {
  initialize_openvdb();
  if (!problem.grid.is_uniform())
    throw UsageError(path +
                     ": a VDB transform holds one voxel size per axis, so only uniform "
                     "grids are written (write .vtr for a rectilinear grid)");
  const bool prefixed =
      !problem.fields.empty() ||
      std::any_of(problem.materials.begin(), problem.materials.end(),
                  [](const std::string& m) { return starts_with(m, material_prefix); });
  check_writable(problem, prefixed, path);

  const Grid& grid = problem.grid;
  const openvdb::math::Transform::Ptr transform = cell_transform(grid);
  openvdb::GridPtrVec grids;
  std::vector<openvdb::FloatGrid::Accessor> materials;
  materials.reserve(problem.materials.size());
  for (const auto& name : problem.materials) {
    auto g = new_grid(prefixed ? std::string(material_prefix) + name : name, transform,
                      openvdb::GRID_FOG_VOLUME);
    materials.push_back(g->getAccessor());
    grids.push_back(g);
  }
  const CellIndex cells = grid.cell_count();
  for (CellIndex c = 0; c < cells; ++c) {
    const CellCoord ijk = grid.coord(c);
    const openvdb::Coord voxel(ijk[0], ijk[1], ijk[2]);
    for (const MaterialFraction& e : problem.fractions.cell(c))
      if (const float v = float(e.fraction); v != 0)
        materials[std::size_t(e.material)].setValue(voxel, v);
  }
  for (const CellField& f : problem.fields) {
    auto g = new_grid(f.name, transform, openvdb::GRID_UNKNOWN);
    auto access = g->getAccessor();
    for (CellIndex c = 0; c < cells; ++c) {
      const CellCoord ijk = grid.coord(c);
      access.setValue(openvdb::Coord(ijk[0], ijk[1], ijk[2]), float(f.values[std::size_t(c)]));
    }
    grids.push_back(g);
  }
  openvdb::MetaMap metadata;
  metadata.insertMeta(dimension_key, openvdb::Int32Metadata(grid.dimension));
  write_atomically(path, [&](std::ostream& out) {
    try {
      openvdb::io::Stream(out).write(grids, metadata);
    } catch (const openvdb::Exception& e) {
      throw InputError(path + ": OpenVDB cannot write the file (" + one_line(e.what()) + ")");
    }
  });
}

}  // namespace vamir::levelset
