#include "vamir/mesh/spatial_hash.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "vamir/mesh/interface_mesh.h"

namespace vamir::mesh {

FaceHash::FaceHash(const Box& domain, Vec3 bin, int dimension, std::int64_t max_bins)
    : origin_(domain.lo) {
  const auto count = [&](const Vec3& size) {
    std::int64_t n = 1;
    for (int a = 0; a < dimension; ++a)
      n *= std::max<std::int64_t>(1,
                                  std::int64_t(std::ceil((domain.hi[a] - domain.lo[a]) / size[a])));
    return n;
  };
  while (count(bin) > std::max<std::int64_t>(max_bins, 1)) bin *= 1.25;
  for (int a = 0; a < 3; ++a) {
    bins_[a] =
        a < dimension ? std::max(1, int(std::ceil((domain.hi[a] - domain.lo[a]) / bin[a]))) : 1;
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
  std::vector<Entry> unsorted(faces.size());
  std::vector<std::uint32_t> bin(faces.size());
  tbb::parallel_for(std::size_t(0), faces.size(), [&](std::size_t i) {
    const Face& face = mesh.faces[faces[i]];
    Vec3 lo = mesh.points[face.vertex[0]], hi = lo;
    for (int k = 1; k < n; ++k) {
      const Vec3& p = mesh.points[face.vertex[k]];
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    }
    lo -= margin;
    hi += margin;
    const Vec3 centre = 0.5 * (lo + hi);
    unsorted[i] = {{lo, hi}, faces[i]};
    bin[i] = std::uint32_t(index(bin_of(0, centre.x), bin_of(1, centre.y), bin_of(2, centre.z)));
  });
  reach_ = Vec3{};
  offsets_.assign(std::size_t(index(0, 0, bins_[2])) + 1, 0);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Box& b = unsorted[i].box;
    for (int a = 0; a < 3; ++a) reach_[a] = std::max(reach_[a], 0.5 * (b.hi[a] - b.lo[a]));
    ++offsets_[bin[i] + 1];
  }
  // A counting sort by bin that keeps the order of the faces within a bin.
  for (std::size_t b = 1; b < offsets_.size(); ++b) offsets_[b] += offsets_[b - 1];
  entries_.resize(faces.size());
  std::vector<std::uint32_t> cursor(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t i = 0; i < faces.size(); ++i) entries_[cursor[bin[i]]++] = unsorted[i];
}

void FaceHash::query(const Box& box, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (entries_.empty()) return;
  const int i0 = bin_of(0, box.lo.x - reach_.x), i1 = bin_of(0, box.hi.x + reach_.x);
  const int j0 = bin_of(1, box.lo.y - reach_.y), j1 = bin_of(1, box.hi.y + reach_.y);
  const int k0 = bin_of(2, box.lo.z - reach_.z), k1 = bin_of(2, box.hi.z + reach_.z);
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j) {
      // The bins i0..i1 of one row are adjacent in entries_.
      const auto first = entries_.begin() + offsets_[std::size_t(index(i0, j, k))];
      const auto last = entries_.begin() + offsets_[std::size_t(index(i1, j, k)) + 1];
      for (auto e = first; e != last; ++e) {
        const Box& b = e->box;
        if (b.lo.x <= box.hi.x && box.lo.x <= b.hi.x && b.lo.y <= box.hi.y && box.lo.y <= b.hi.y &&
            b.lo.z <= box.hi.z && box.lo.z <= b.hi.z)
          out.push_back(e->face);
      }
    }
}

}  // namespace vamir::mesh
