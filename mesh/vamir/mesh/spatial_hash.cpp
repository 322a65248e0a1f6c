#include "vamir/mesh/spatial_hash.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

#include <tbb/parallel_sort.h>

#include "vamir/mesh/interface_mesh.h"

namespace vamir::mesh {
namespace {

// Bin coordinates are offset so that they are non-negative for any point near the domain.
constexpr int bin_offset = 1 << 20;

std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ULL;
  return x ^ (x >> 33);
}

}  // namespace

FaceHash::FaceHash(Vec3 origin, Vec3 bin, int dimension)
    : origin_(origin), inverse_bin_{1 / bin.x, 1 / bin.y, 1 / bin.z}, dimension_(dimension) {}

std::uint64_t FaceHash::key(int i, int j, int k) const {
  return std::uint64_t(i + bin_offset) | (std::uint64_t(j + bin_offset) << 21) |
         (std::uint64_t(k + bin_offset) << 42);
}

int FaceHash::bin_of(int axis, double x) const {
  if (axis >= dimension_) return 0;
  return int(std::floor((x - origin_[axis]) * inverse_bin_[axis]));
}

void FaceHash::build_from(const Reconstruction& mesh, Vec3 margin,
                          std::span<const std::uint32_t> faces) {
  const int n = face_vertex_count(mesh.dimension);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
  entries.reserve(faces.size() * 4);
  first_bin_.assign(mesh.faces.size(), {});
  boxes_.assign(mesh.faces.size(), {});
  for (const std::uint32_t f : faces) {
    Vec3 lo = mesh.points[mesh.faces[f].vertex[0]], hi = lo;
    for (int k = 1; k < n; ++k) {
      const Vec3& p = mesh.points[mesh.faces[f].vertex[k]];
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    }
    lo -= margin;
    hi += margin;
    boxes_[f] = {lo, hi};
    const int i0 = bin_of(0, lo.x), i1 = bin_of(0, hi.x);
    const int j0 = bin_of(1, lo.y), j1 = bin_of(1, hi.y);
    const int k0 = bin_of(2, lo.z), k1 = bin_of(2, hi.z);
    first_bin_[f] = {i0, j0, k0};
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) entries.emplace_back(key(i, j, k), f);
  }
  tbb::parallel_sort(entries.begin(), entries.end());

  faces_.resize(entries.size());
  std::size_t distinct = 0;
  for (std::size_t e = 0; e < entries.size(); ++e) {
    faces_[e] = entries[e].second;
    distinct += e == 0 || entries[e].first != entries[e - 1].first;
  }
  table_.assign(std::bit_ceil(std::max<std::size_t>(2 * distinct, 16)), Slot{});
  const std::size_t mask = table_.size() - 1;
  for (std::size_t e = 0; e < entries.size();) {
    std::size_t end = e;
    while (end < entries.size() && entries[end].first == entries[e].first) ++end;
    std::size_t s = mix(entries[e].first) & mask;
    while (table_[s].key != ~std::uint64_t(0)) s = (s + 1) & mask;
    table_[s] = {entries[e].first, std::uint32_t(e), std::uint32_t(end)};
    e = end;
  }
}

const std::uint32_t* FaceHash::find(std::uint64_t k, std::uint32_t& count) const {
  const std::size_t mask = table_.size() - 1;
  for (std::size_t s = mix(k) & mask;; s = (s + 1) & mask) {
    if (table_[s].key == k) {
      count = table_[s].end - table_[s].begin;
      return faces_.data() + table_[s].begin;
    }
    if (table_[s].key == ~std::uint64_t(0)) {
      count = 0;
      return nullptr;
    }
  }
}

void FaceHash::query(const Box& box, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (table_.empty()) return;
  const int i0 = bin_of(0, box.lo.x), i1 = bin_of(0, box.hi.x);
  const int j0 = bin_of(1, box.lo.y), j1 = bin_of(1, box.hi.y);
  const int k0 = bin_of(2, box.lo.z), k1 = bin_of(2, box.hi.z);
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        std::uint32_t count = 0;
        const std::uint32_t* faces = find(key(i, j, k), count);
        // A face is reported from the first bin of the query that it occupies, so only once.
        for (std::uint32_t n = 0; n < count; ++n) {
          const auto& first = first_bin_[faces[n]];
          const Box& b = boxes_[faces[n]];
          if (std::max(first[0], i0) == i && std::max(first[1], j0) == j &&
              std::max(first[2], k0) == k && b.lo.x <= box.hi.x && box.lo.x <= b.hi.x &&
              b.lo.y <= box.hi.y && box.lo.y <= b.hi.y && b.lo.z <= box.hi.z && box.lo.z <= b.hi.z)
            out.push_back(faces[n]);
        }
      }
}

}  // namespace vamir::mesh
