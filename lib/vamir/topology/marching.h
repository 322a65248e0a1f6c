#pragma once
// Rule-based marching per cell (paper section 3.2): a mixed cell whose vertices are all labeled,
// whose labels are exactly its materials and whose case-table entry is unambiguous takes that
// entry's subcell labels; any other mixed cell is left for the discretized boundary method.
#include <cstdint>

#include "vamir/topology/case_table.h"
#include "vamir/problem.h"
#include "vamir/topology/vertex_labels.h"

namespace vamir::inline topology {

enum class MarchingVerdict : std::uint8_t {
  set,                ///< the case table sets the cell
  unlabeled_vertex,   ///< a vertex of the cell is undefined
  residual_material,  ///< M != M': the materials above mixed_threshold differ from the vertex
                      ///< labels
  ambiguous,          ///< the entry is ambiguous (CaseAmbiguity)
};

struct MarchingCell {
  MarchingVerdict verdict = MarchingVerdict::unlabeled_vertex;
  const CaseTableEntry* entry = nullptr;  ///< the table's entry when verdict == set
  CanonicalLabeling labeling;  ///< maps the entry's ranks to materials when verdict == set
};

/// The verdict for mixed cell `cell`. \pre `table` has the problem's dimension; `labels` is
/// vertex_labels(problem).
MarchingCell march_cell(const Problem& problem, const VertexLabels& labels, const CaseTable& table,
                        CellIndex cell);

}  // namespace vamir::topology
