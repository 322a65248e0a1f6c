#pragma once
// A static spatial hash of faces by bounding box, rebuilt once per sweep of the active interface
// and read concurrently during it.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "vamir/grid.h"
#include "vamir/reconstruction.h"

namespace vamir::mesh {

class FaceHash {
 public:
  /// Uniform bins of size `bin` (world units, per axis) anchored at `origin`.
  FaceHash(Vec3 origin, Vec3 bin, int dimension);

  /// Replaces the contents by `faces` (those with `include(face)`), each in every bin its bounding
  /// box, grown by `margin` per axis, overlaps. The margin lets the hash stay valid while vertices
  /// move by at most `margin` after the build.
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
  void build_from(const Reconstruction& mesh, Vec3 margin, std::span<const std::uint32_t> faces);
  std::uint64_t key(int i, int j, int k) const;
  int bin_of(int axis, double x) const;
  const std::uint32_t* find(std::uint64_t key, std::uint32_t& count) const;

  Vec3 origin_, inverse_bin_;
  int dimension_;
  struct Slot {
    std::uint64_t key = ~std::uint64_t(0);
    std::uint32_t begin = 0, end = 0;
  };
  std::vector<Slot> table_;  // open addressing, power-of-two size
  std::vector<std::uint32_t> faces_;
  std::vector<std::array<int, 3>> first_bin_;  // per face: the lowest bin it occupies
  std::vector<Box> boxes_;                     // per face: its grown box
};

}  // namespace vamir::mesh
