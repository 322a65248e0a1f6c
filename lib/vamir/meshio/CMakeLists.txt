# Reconstruction files (VTK polydata, PLY, OBJ, OFF, STL) and cell fields carried onto meshes.
add_library(vamir_meshio STATIC
  field_interpolation.cpp
  mesh_scanner.cpp
  polydata_ply.cpp
  polydata_surface.cpp
  polydata_vtk.cpp
  polydata_vtp.cpp
  reconstruction_io.cpp
)
target_link_libraries(vamir_meshio PUBLIC vamir_model PRIVATE vamir_io ZLIB::ZLIB)
vamir_library(vamir_meshio)
