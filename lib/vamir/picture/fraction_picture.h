#pragma once
// Pictures of fraction files alone, before any reconstruction: every cell filled with the blend
// of its materials' colours weighted by their fractions, so pure cells show their material's
// colour and mixed cells a mixture; a faint grid marks the cells.
#include "vamir/picture/picture.h"
#include "vamir/problem.h"

namespace vamir::inline picture {

struct FractionPictureOptions {
  int pixels_per_cell = 24;  ///< pixels along the shorter mean cell side; in [1, 1024]
  int max_side = 2048;       ///< the longest image side is capped to this; in [16, 16384]
  GridLines grid = GridLines::shown;
  int slice = -1;  ///< 3D: the layer of cells along z drawn; -1 = the middle one
};

/// The picture of `problem`'s fractions over its domain (3D: one layer of cells, seen from +z).
/// Row 0 is the top of the domain (largest y), column 0 its left, as render_2d draws.
/// \throw UsageError when an option is out of range (the slice beyond the grid's layers).
Image render_fractions(const Problem& problem, const FractionPictureOptions& options = {});

}  // namespace vamir::picture
