#pragma once
// Discretized case tables for rule-based marching (paper sections 3.2 and 4, after Hege et al.
// 1997): for a labeling of a cell's 2^dim vertices, a label for each of the cell's D^dim subcells,
// at the resolution the discretized boundary method uses, so both stages' outputs join directly.
#include <array>
#include <cstdint>
#include <shared_mutex>
#include <span>
#include <unordered_map>
#include <vector>

#include "vamir/fractions.h"

namespace vamir::inline topology {

/// Whether rule-based marching may use an entry (3.2: "the case table might indicate ambiguity").
enum class CaseAmbiguity : std::uint8_t {
  none,             ///< the entry is the one sound segmentation of its labeling
  face_saddle,      ///< a face (the cell itself in 2D) on which every two cyclically adjacent
                    ///< vertices differ: its regions can be joined across it in several ways (the
                    ///< face ambiguity of Nielson and Hamann, and its multi-label analogues)
  region_topology,  ///< some label's subcell regions do not connect as its vertices do: a vertex's
                    ///< corner subcell has another label, two vertex groups not joined by cell
                    ///< edges share a region (an interior tunnel), or a region touches no vertex
};

/// A cell's vertex labels with each material replaced by its rank among the cell's distinct
/// labels. Ranks keep the materials' order, so the binary bias toward the lower index (section 4)
/// favours the same material in every cell, whatever the vertex order.
struct CanonicalLabeling {
  std::uint32_t key = 0;                  ///< 3 bits per vertex, vertex v at bits 3v..3v+2
  std::array<MaterialId, 8> materials{};  ///< rank -> material, ascending
  int material_count = 0;                 ///< number of distinct labels
};

/// Vertex v of a cell sits at (v & 1, (v >> 1) & 1, (v >> 2) & 1) in cell units.
/// \pre vertex_labels.size() is 4 (2D) or 8 (3D) and every label is >= 0.
CanonicalLabeling canonical_labeling(std::span<const MaterialId> vertex_labels);

/// One entry of the table. Volumes are subcell counts / D^dim (cell units); the cell's fractions
/// are not matched (the evolution fixes volumes later).
struct CaseTableEntry {
  std::vector<std::uint8_t> labels;  ///< per subcell sx + D * (sy + D * sz): a rank
  std::vector<int> counts;           ///< per rank: its number of subcells
  CaseAmbiguity ambiguity = CaseAmbiguity::none;
};

/// Builds one entry: each label's indicator is interpolated (bilinear in 2D, trilinear in 3D) to
/// the subcell centres and each subcell takes the most probable label, exact ties going to the
/// lower rank; then the entry is classified (CaseAmbiguity). Probabilities are computed in exact
/// integer arithmetic, so ties are decided exactly.
/// \pre dimension is 2 or 3, 1 <= subdivisions <= 64, ranks.size() == 2^dimension, and the ranks
/// used are exactly 0..k-1.
CaseTableEntry case_entry(int dimension, int subdivisions, std::span<const std::uint8_t> ranks);

/// The table for one dimension and resolution: entries are built on demand and cached by
/// canonical labeling. entry() is safe to call from several threads; returned references stay
/// valid for the table's lifetime.
class CaseTable {
 public:
  /// \throw UsageError when dimension is not 2 or 3 or subdivisions is outside [1, 64].
  CaseTable(int dimension, int subdivisions);

  int dimension() const { return dimension_; }
  int subdivisions() const { return subdivisions_; }
  const CaseTableEntry& entry(const CanonicalLabeling& labeling) const;
  /// Number of entries built so far.
  std::size_t size() const;

 private:
  int dimension_;
  int subdivisions_;
  mutable std::shared_mutex mutex_;
  mutable std::unordered_map<std::uint32_t, CaseTableEntry> entries_;
};

}  // namespace vamir::topology
