# Fraction files: VTK legacy and XML, NumPy.
add_library(vamir_io STATIC
  base64.cpp
  collection.cpp
  fraction_io.cpp
  npy_io.cpp
  vtk_dataset.cpp
  vtk_legacy.cpp
  vtk_legacy_writer.cpp
  vtk_parallel.cpp
  vtk_unstructured.cpp
  vtk_xml.cpp
  xml.cpp
  xml_arrays.cpp
)
target_link_libraries(vamir_io PUBLIC vamir_model PRIVATE ZLIB::ZLIB)
vamir_library(vamir_io)
