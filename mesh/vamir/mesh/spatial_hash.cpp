#include "vamir/mesh/spatial_hash.h"

#include <algorithm>
#include <cmath>

#include "vamir/mesh/interface_mesh.h"

namespace vamir::mesh {

FaceHash::FaceHash(const Box& domain, Vec3 bin, int dimension, std::int64_t max_bins)
    : origin_(domain.lo) {
  const auto count = [&](const Vec3& size) {
    std::int64_t n = 1;
    for (int a = 0; a < dimension; ++a)
      n *= std::max<std::int64_t>(1, std::int64_t(std::ceil((domain.hi[a] - domain.lo[a]) / size[a])));
    return n;
  };
  while (count(bin) > std::max<std::int64_t>(max_bins, 1)) bin *= 1.25;
  for (int a = 0; a < 3; ++a) {
    bins_[a] = a < dimension ? std::max(1, int(std::ceil((domain.hi[a] - domain.lo[a]) / bin[a]))) : 1;
    inverse_bin_[a] = a < dimension ? 1 / bin[a] : 0;
  }
}

int FaceHash::bin_of(int axis, double x) const {
  const int b = int(std::floor((x - origin_[axis]) * inverse_bin_[axis]));
  return std::clamp(b, 0, bins_[axis] - 1);
}

void FaceHash::build_from(const Reconstruction& mesh, Vec3 margin,
                          std::span<const std::uint32_t> faces) {
  const int n = face_vertex_count(mesh.dimension);
  first_bin_.assign(mesh.faces.size(), {});
  boxes_.assign(mesh.faces.size(), {});
  offsets_.assign(std::size_t(index(0, 0, bins_[2])) + 1, 0);
  // Two passes of a counting sort: count the faces of every bin, then place them.
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t b = 1; b < offsets_.size(); ++b) offsets_[b] += offsets_[b - 1];
      faces_.resize(offsets_.back());
    }
    for (const std::uint32_t f : faces) {
      if (pass == 0) {
        Vec3 lo = mesh.points[mesh.faces[f].vertex[0]], hi = lo;
        for (int k = 1; k < n; ++k) {
          const Vec3& p = mesh.points[mesh.faces[f].vertex[k]];
          for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
        }
        lo -= margin;
        hi += margin;
        boxes_[f] = {lo, hi};
        first_bin_[f] = {bin_of(0, lo.x), bin_of(1, lo.y), bin_of(2, lo.z)};
      }
      const Box& b = boxes_[f];
      const int i1 = bin_of(0, b.hi.x), j1 = bin_of(1, b.hi.y), k1 = bin_of(2, b.hi.z);
      for (int k = first_bin_[f][2]; k <= k1; ++k)
        for (int j = first_bin_[f][1]; j <= j1; ++j)
          for (int i = first_bin_[f][0]; i <= i1; ++i) {
            const std::int64_t bin = index(i, j, k);
            if (pass == 0)
              ++offsets_[bin + 1];
            else
              faces_[offsets_[bin]++] = f;
          }
    }
  }
  // The placing pass advanced every offset to the start of the next bin: shift them back.
  for (std::size_t b = offsets_.size() - 1; b > 0; --b) offsets_[b] = offsets_[b - 1];
  offsets_[0] = 0;
}

void FaceHash::query(const Box& box, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (offsets_.empty()) return;
  const int i0 = bin_of(0, box.lo.x), i1 = bin_of(0, box.hi.x);
  const int j0 = bin_of(1, box.lo.y), j1 = bin_of(1, box.hi.y);
  const int k0 = bin_of(2, box.lo.z), k1 = bin_of(2, box.hi.z);
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const std::int64_t bin = index(i, j, k);
        // A face is reported from the first bin of the query that it occupies, so only once.
        for (std::uint32_t n = offsets_[bin]; n < offsets_[bin + 1]; ++n) {
          const std::uint32_t f = faces_[n];
          const auto& first = first_bin_[f];
          const Box& b = boxes_[f];
          if (std::max(first[0], i0) == i && std::max(first[1], j0) == j &&
              std::max(first[2], k0) == k && b.lo.x <= box.hi.x && box.lo.x <= b.hi.x &&
              b.lo.y <= box.hi.y && box.lo.y <= b.hi.y && b.lo.z <= box.hi.z && box.lo.z <= b.hi.z)
            out.push_back(f);
        }
      }
}

}  // namespace vamir::mesh
