#include "vamir/meshio/field_interpolation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "vamir/error.h"

namespace vamir::inline meshio {
namespace {

/// The two cell centres around a coordinate along one axis and the weight of the upper one.
struct AxisStencil {
  int lower = 0, upper = 0;
  double t = 0;
};

class CentreAxis {
 public:
  explicit CentreAxis(const std::vector<double>& nodes) {
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
      centres_.push_back(0.5 * (nodes[i] + nodes[i + 1]));
  }

  /// Clamped at the outermost centres, so the field is never extrapolated.
  AxisStencil at(double x) const {
    const int last = int(centres_.size()) - 1;
    if (!(x > centres_.front())) return {0, 0, 0};
    if (!(x < centres_.back())) return {last, last, 0};
    const int upper = int(std::upper_bound(centres_.begin(), centres_.end(), x) - centres_.begin());
    const int lower = upper - 1;
    return {lower, upper, (x - centres_[lower]) / (centres_[upper] - centres_[lower])};
  }

 private:
  std::vector<double> centres_;
};

const CellField& find_field(const Problem& problem, const std::string& name) {
  for (const CellField& f : problem.fields)
    if (f.name == name) return f;
  std::string known;
  for (const CellField& f : problem.fields) known += (known.empty() ? "" : ", ") + f.name;
  throw UsageError(
      "no cell field '" + name + "' in the input" +
      (known.empty() ? std::string(" (it has no fields)") : " (known: " + known + ")"));
}

void check_dimension(const Grid& grid, const Reconstruction& r) {
  if (grid.dimension != r.dimension)
    throw UsageError("the reconstruction is " + std::to_string(r.dimension) + "D but the grid is " +
                     std::to_string(grid.dimension) + "D");
}

}  // namespace

std::vector<DataArray> interpolate_fields(const Problem& problem,
                                          const Reconstruction& reconstruction,
                                          const std::vector<std::string>& names) {
  const Grid& grid = problem.grid;
  check_dimension(grid, reconstruction);
  std::vector<const CellField*> fields;
  for (const std::string& name : names) {
    fields.push_back(&find_field(problem, name));
    if (CellIndex(fields.back()->values.size()) != grid.cell_count())
      throw UsageError("cell field '" + name + "' has " +
                       std::to_string(fields.back()->values.size()) + " values for " +
                       std::to_string(grid.cell_count()) + " cells");
  }
  const std::array<CentreAxis, 3> axes{CentreAxis(grid.nodes[0]), CentreAxis(grid.nodes[1]),
                                       CentreAxis(grid.nodes[2])};
  const int corners = grid.dimension == 3 ? 8 : 4;
  std::vector<DataArray> out;
  for (const CellField* f : fields)
    out.push_back({f->name, std::vector<double>(reconstruction.points.size())});

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, reconstruction.points.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t p = range.begin(); p < range.end(); ++p) {
                        const Vec3& x = reconstruction.points[p];
                        if (!std::isfinite(x.x) || !std::isfinite(x.y) ||
                            (grid.dimension == 3 && !std::isfinite(x.z))) {
                          for (DataArray& a : out)
                            a.values[p] = std::numeric_limits<double>::quiet_NaN();
                          continue;
                        }
                        const std::array<AxisStencil, 3> s{
                            axes[0].at(x.x), axes[1].at(x.y),
                            grid.dimension == 3 ? axes[2].at(x.z) : AxisStencil{}};
                        std::array<CellIndex, 8> cell{};
                        std::array<double, 8> weight{};
                        for (int corner = 0; corner < corners; ++corner) {
                          CellCoord ijk{};
                          double w = 1;
                          for (int a = 0; a < 3; ++a) {
                            const bool up = (corner >> a) & 1;
                            ijk[a] = up ? s[a].upper : s[a].lower;
                            w *= up ? s[a].t : 1 - s[a].t;
                          }
                          cell[corner] = grid.index(ijk);
                          weight[corner] = w;
                        }
                        for (std::size_t k = 0; k < fields.size(); ++k) {
                          double v = 0;
                          for (int corner = 0; corner < corners; ++corner)
                            if (weight[corner] != 0)
                              v += weight[corner] * fields[k]->values[std::size_t(cell[corner])];
                          out[k].values[p] = v;
                        }
                      }
                    });
  return out;
}

std::vector<double> face_cell_values(const Grid& grid, const Reconstruction& reconstruction,
                                     const std::vector<double>& cell_values) {
  check_dimension(grid, reconstruction);
  if (CellIndex(cell_values.size()) != grid.cell_count())
    throw UsageError("per-face values need one value per cell (" +
                     std::to_string(grid.cell_count()) + "); got " +
                     std::to_string(cell_values.size()));
  const int n = reconstruction.dimension == 3 ? 3 : 2;
  std::vector<double> values(reconstruction.faces.size());
  for (std::size_t f = 0; f < reconstruction.faces.size(); ++f) {
    Vec3 c;
    for (int k = 0; k < n; ++k) {
      const std::uint32_t v = reconstruction.faces[f].vertex[k];
      if (v >= reconstruction.points.size())
        throw UsageError("face " + std::to_string(f) + " names point " + std::to_string(v) +
                         " of " + std::to_string(reconstruction.points.size()));
      c += reconstruction.points[v];
    }
    c *= 1.0 / n;
    const CellCoord cell{grid.locate(0, c.x), grid.locate(1, c.y),
                         grid.dimension == 3 ? grid.locate(2, c.z) : 0};
    values[f] = cell_values[std::size_t(grid.index(cell))];
  }
  return values;
}

}  // namespace vamir::meshio
