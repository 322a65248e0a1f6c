#include "vamir/picture/mesh_picture.h"

#include <algorithm>
#include <limits>
#include <string>

#include "vamir/error.h"

namespace vamir::inline picture {
namespace {

/// A one-cell grid over the mesh's extent, with every material the faces name.
Problem frame_problem(const Reconstruction& r) {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0};
  Vec3 hi{-lo.x, -lo.y, 0};
  for (const Vec3& p : r.points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), 0};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), 0};
  }
  if (!(hi.x > lo.x) || !(hi.y > lo.y)) throw InputError("the mesh has no extent to draw");
  Problem p;
  p.grid = make_uniform_grid(2, {1, 1, 1}, lo, {hi.x - lo.x, hi.y - lo.y, 1});
  MaterialId count = MaterialId(r.materials.size());
  for (const Face& f : r.faces) count = std::max({count, f.front + 1, f.back + 1});
  for (MaterialId m = 0; m < count; ++m)
    p.materials.push_back(std::size_t(m) < r.materials.size() ? r.materials[m]
                                                              : "material_" + std::to_string(m));
  p.fractions = Fractions::from_cells({{{0, 1.0}}});
  return p;
}

}  // namespace

Image render_mesh_2d(const Reconstruction& reconstruction, int side) {
  PictureOptions options;
  options.grid = GridLines::hidden;
  options.pixels_per_cell = side;
  options.max_side = side;
  return render_2d(frame_problem(reconstruction), reconstruction, options);
}

}  // namespace vamir::picture
