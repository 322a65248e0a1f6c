#pragma once
// A 2D reconstruction drawn on its own, without the fractions it reconstructs: a one-cell grid
// over the mesh's extent frames it.
#include "vamir/picture/picture.h"
#include "vamir/reconstruction.h"

namespace vamir::inline picture {

/// render_2d of `reconstruction` over its bounding box, the grid hidden, the longer side
/// `side` pixels. Materials are named as the reconstruction names them (`material_<id>` where it
/// does not). \throw InputError when the mesh has no extent; as render_2d otherwise.
Image render_mesh_2d(const Reconstruction& reconstruction, int side = 800);

}  // namespace vamir::picture
