#pragma once
// Headless pictures of 3D reconstructions: a small software rasterizer (z-buffer, Lambert
// shading, a fixed three-quarter view) so that a PNG can be made anywhere, without a window or a
// GPU. The domain-boundary faces (outside material on one side) are hidden, so the interfaces
// inside the domain are what one sees.
#include <vector>

#include "vamir/picture/picture.h"
#include "vamir/reconstruction.h"

namespace vamir::inline picture {

enum class SurfaceColoring {
  materials,    ///< each face in the colour (material_color) of the material behind it, as seen
                ///< from the camera: the region the viewer looks at
  face_values,  ///< each face's value (e.g. its cell's error) in the blue-to-red error_color
};

/// Whether faces on the domain boundary (outside_material on one side) are drawn.
enum class BoundaryFaces { hidden, shown };

/// Whether the faces in the octant of the bounding box nearest the camera are left out, so that
/// nested regions (shells, inclusions) show in section.
enum class Cutaway { none, octant };

struct Render3dOptions {
  int width = 1024;       ///< pixels; in [16, 8192]
  int height = 1024;      ///< pixels; in [16, 8192]
  int supersampling = 2;  ///< samples per pixel along each axis (anti-aliasing); in [1, 4]
  /// The camera direction, degrees: azimuth around +z from the -y axis towards +x, elevation
  /// above the xy plane. The default is a three-quarter view from the front right and above.
  double azimuth_degrees = 35;
  double elevation_degrees = 28;
  SurfaceColoring coloring = SurfaceColoring::materials;
  BoundaryFaces boundary = BoundaryFaces::hidden;
  Cutaway cutaway = Cutaway::none;  ///< octant: faces whose centroid lies there are not drawn
  double error_max = 0;             ///< face_values at the red end; 0 = the largest finite value
  Rgb background{255, 255, 255};
};

/// Renders `reconstruction` orthographically, the whole mesh's bounding box fitted into the
/// image (every face counts for the framing, hidden or not, so pictures of one case line up).
/// Shading is two-sided Lambert under a light near the camera plus an ambient share; a sample
/// shows the nearest face, ties going to the face listed first, so the picture does not depend
/// on the thread count. Faces with the same material on both sides are not drawn; degenerate
/// faces cover no sample. `face_values` (one per face, e.g. face_cell_values of Score::cell_error)
/// is read only for SurfaceColoring::face_values; non-finite values are drawn grey.
/// \throw UsageError when the reconstruction is not 3D, an option is out of range, or face_values
/// colouring is asked without one value per face.
/// \throw InputError when a face names a point that does not exist.
Image render_3d(const Reconstruction& reconstruction, const Render3dOptions& options = {},
                const std::vector<double>* face_values = nullptr);

}  // namespace vamir::picture
