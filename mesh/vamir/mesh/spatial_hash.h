#pragma once
// A static spatial index of faces by bounding box over uniform bins, rebuilt once per sweep of
// the active interface and read concurrently during it.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "vamir/grid.h"
#include "vamir/reconstruction.h"

namespace vamir::mesh {

class FaceHash {
 public:
  /// Uniform bins of at least `bin` (world units, per axis) covering `domain`; bins are enlarged
  /// so that there are at most about `max_bins` of them.
  FaceHash(const Box& domain, Vec3 bin, int dimension, std::int64_t max_bins);

  /// Replaces the contents by `faces` (those with `include(face)`), each with its bounding box
  /// grown by `margin` per axis. The margin lets the index stay valid while vertices move by at
  /// most `margin` after the build.
  template <class Include>
  void build(const Reconstruction& mesh, Vec3 margin, const Include& include) {
    std::vector<std::uint32_t> selected;
    for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
      if (include(mesh.faces[f])) selected.push_back(f);
    build_from(mesh, margin, selected);
  }

  /// Puts into `out` (cleared first) every stored face whose grown box overlaps `query`, each
  /// once, in a deterministic order.
  void query(const Box& query, std::vector<std::uint32_t>& out) const;

 private:
  // A stored face: its grown box, kept beside the id so that a query reads one array.
  struct Entry {
    Box box;
    std::uint32_t face;
  };

  void build_from(const Reconstruction& mesh, Vec3 margin, std::span<const std::uint32_t> faces);
  int bin_of(int axis, double x) const;
  std::int64_t index(int i, int j, int k) const {
    return i + std::int64_t(bins_[0]) * (j + std::int64_t(bins_[1]) * k);
  }

  Vec3 origin_, inverse_bin_;
  std::array<int, 3> bins_{1, 1, 1};
  // Every face is stored once, in the bin of its box's centre, so a query reaches the bins of
  // its box grown by the largest half extent of a stored box.
  Vec3 reach_;
  std::vector<std::uint32_t> offsets_;  // per bin, into entries_ (CSR)
  std::vector<Entry> entries_;
};

}  // namespace vamir::mesh
