#pragma once
// OpenFOAM's list syntax, in ascii and binary (OpenFOAM User Guide, "Input/output file format":
// lists). A list is written as
//   ascii:  N ( item item ... )   or   N { item }  (N copies of one item)   or   ( item ... )
//   binary: N ( <raw bytes> )     with N items of label_bytes or scalar_bytes each, no blanks
//                                 between the parentheses and the data (contiguous types only)
// where a vector item is (x y z) in ascii and three scalars in binary. A list of lists (faceList)
// is not contiguous, so even a binary file writes it as N ( 4(<raw>) 4(<raw>) ... ).
//
// Sizes are checked before anything is allocated: the count against the caller's limit, and the
// bytes the count implies against what is left of the file, so a truncated or lying file throws
// instead of allocating a huge buffer.
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/openfoam/foam_scanner.h"
#include "vamir/vec.h"

namespace vamir::inline openfoam {

/// The sizes a list may have. A uniform list `N{item}` takes a few bytes for any N, so its bound
/// must come from data already read (the mesh's cell count for a field), or be 1 where a list of
/// N equal items is invalid anyway (points, face labels).
struct ListLimits {
  std::int64_t max_count = 0;    ///< the most items accepted
  std::int64_t max_uniform = 0;  ///< the most items accepted in the uniform form N{item}
};

/// A list of lists of labels (faces) in CSR form: list f is labels[offsets[f] .. offsets[f+1]).
struct CompactLists {
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int64_t> labels;
  std::int64_t size() const { return std::int64_t(offsets.size()) - 1; }
};

/// The labels of the list at the cursor, in the file's format and label width.
/// \throw InputError naming the file, `what` and the line when the list is malformed or
/// truncated, or has more items than `limits` accept.
std::vector<std::int64_t> read_labels(Scanner& s, const ListLimits& limits,
                                      const std::string& what);

/// The scalars of the list at the cursor; every value must be finite. \throw as read_labels.
std::vector<double> read_scalars(Scanner& s, const ListLimits& limits, const std::string& what);

/// The vectors of the list at the cursor; every component must be finite. \throw as read_labels.
std::vector<Vec3> read_vectors(Scanner& s, const ListLimits& limits, const std::string& what);

/// A list of label lists at the cursor (OpenFOAM's faceList), at most `max_lists` lists of at most
/// `max_labels` labels in all; no uniform forms. \throw as read_labels.
CompactLists read_label_lists(Scanner& s, std::int64_t max_lists, std::int64_t max_labels,
                              const std::string& what);

}  // namespace vamir::openfoam
