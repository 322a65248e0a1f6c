find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per module: vamir_test(NAME LIBRARIES...) builds NAME.cpp.
function(vamir_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  vamir_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

vamir_test(model_test vamir::vamir)
vamir_test(input_limits_test vamir::vamir)
vamir_test(output_transaction_test vamir::vamir)
vamir_test(cases_test vamir::vamir)
vamir_test(surface_fractions_test vamir::vamir)
vamir_test(truth_test vamir::vamir)
vamir_test(case_truth_test vamir::vamir)
vamir_test(case_table_test vamir::vamir)
vamir_test(vertex_labels_test vamir::vamir)
vamir_test(discrete_boundary_test vamir::vamir)
vamir_test(island_bridges_test vamir::vamir)
vamir_test(seed_test vamir::vamir)
vamir_test(fraction_io_test vamir::vamir)
vamir_test(unstructured_grid_test vamir::vamir)
vamir_test(reconstruction_io_test vamir::vamir)
vamir_test(region_file_test vamir::vamir)
vamir_test(picture_test vamir::vamir PNG::PNG)
vamir_test(seed_mesh_test vamir::vamir)
vamir_test(active_interface_test vamir::vamir)
vamir_test(flat_patch_coarsening_test vamir::vamir)
vamir_test(strategy_test vamir::vamir)

# The explicit strategy on the paper's 3D cases at full size: minutes per case, so only on request.
option(VAMIR_SLOW_TESTS "Build the slow regression tests (label slow)" OFF)
if(VAMIR_SLOW_TESTS)
  add_executable(explicit_cases_test explicit_cases_test.cpp)
  target_link_libraries(explicit_cases_test PRIVATE vamir::vamir GTest::gtest_main)
  vamir_warnings(explicit_cases_test)
  gtest_discover_tests(explicit_cases_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 3600)
endif()
vamir_test(levelset_test vamir::vamir)
vamir_test(strategy_comparison_test vamir::vamir)
# formats_test writes VDB files the way other tools do, with OpenVDB itself.
find_package(OpenVDB REQUIRED)
vamir_test(formats_test vamir::vamir OpenVDB::openvdb)
vamir_test(vdb_structure_test vamir::vamir OpenVDB::openvdb)
vamir_test(interface_stats_test vamir::vamir)
vamir_test(render_test vamir::vamir PNG::PNG)
vamir_test(clip_test vamir::vamir)
vamir_test(score_test vamir::vamir)
vamir_test(baselines_test vamir::vamir)
vamir_test(pipeline_test vamir::vamir)
vamir_test(explicit_volumes_test vamir::vamir)

# End-to-end tests of the command line, in Debian's Python.
add_test(NAME cli_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_test PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME cli_formats_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_formats_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_formats_test PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME cli_reconstruct_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_reconstruct_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_reconstruct_test PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME cli_generate_mesh_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_generate_mesh_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_generate_mesh_test PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME cli_truth_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_truth_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_truth_test PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME cli_openfoam_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_openfoam_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_openfoam_test PROPERTIES LABELS e2e TIMEOUT 600)

add_test(NAME cli_interrupt_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_interrupt_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_interrupt_test PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME cli_hygiene_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_hygiene_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_hygiene_test PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME cli_mesh_budget_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_mesh_budget_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_mesh_budget_test PROPERTIES LABELS e2e TIMEOUT 600)
add_test(NAME cli_outputs_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_outputs_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_outputs_test PROPERTIES LABELS e2e TIMEOUT 900)

# The layout rules of docs/ARCHITECTURE.md on the source tree.
add_test(NAME layout_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout_test.py)
set_tests_properties(layout_test PROPERTIES LABELS unit)

# Every generated case through every strategy reproduces its recorded mesh byte for byte.
add_test(NAME reproduction_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reproduction_test.py $<TARGET_FILE:vamir>)
set_tests_properties(reproduction_test PROPERTIES LABELS e2e TIMEOUT 600)

# The installed package: examples/cpp built against it with find_package(vamir).
add_test(NAME install_example_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install_example_test.py ${PROJECT_BINARY_DIR} $<TARGET_FILE:vamir>)
set_tests_properties(install_example_test PROPERTIES LABELS e2e TIMEOUT 600)

# Fraction files read back by VTK itself, and VTK's files read by vamir, in Debian's Python.
add_executable(fraction_io_roundtrip_tool fraction_io_roundtrip_tool.cpp)
target_link_libraries(fraction_io_roundtrip_tool PRIVATE vamir_io nlohmann_json::nlohmann_json)
vamir_warnings(fraction_io_roundtrip_tool)
add_test(NAME vtk_readback_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk_readback_test.py $<TARGET_FILE:fraction_io_roundtrip_tool>)
set_tests_properties(vtk_readback_test PROPERTIES LABELS vtk SKIP_RETURN_CODE 77 TIMEOUT 300)

# VTK's parallel indexes (.pvti, .pvtr, .pvtu) written by VTK's parallel writers, read by vamir.
add_test(NAME vtk_parallel_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk_parallel_test.py $<TARGET_FILE:vamir>)
set_tests_properties(vtk_parallel_test PROPERTIES LABELS vtk SKIP_RETURN_CODE 77 TIMEOUT 300)

# Reconstruction files read back by VTK itself, and VTK's polydata read by vamir, in Debian's Python.
add_executable(reconstruction_io_tool reconstruction_io_tool.cpp)
target_link_libraries(reconstruction_io_tool PRIVATE vamir_meshio nlohmann_json::nlohmann_json)
vamir_warnings(reconstruction_io_tool)
add_test(NAME vtk_polydata_readback_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk_polydata_readback_test.py $<TARGET_FILE:reconstruction_io_tool>)
set_tests_properties(vtk_polydata_readback_test PROPERTIES LABELS vtk SKIP_RETURN_CODE 77 TIMEOUT 300)

# VTK's vtkYoungsMaterialInterface given Youngs normals on a corpus file and on straight
# interfaces: pieces in every mixed cell, on the right side, scored by vamir's metric.
add_test(NAME vtk_youngs_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/vtk_youngs_bench.py $<TARGET_FILE:vamir>
          ${PROJECT_SOURCE_DIR}/data/corpus --quick dambreak-N96-t0.8.vti)
set_tests_properties(vtk_youngs_test PROPERTIES LABELS vtk SKIP_RETURN_CODE 77 TIMEOUT 300)

add_subdirectory(openfoam)
# Benchmarks are run by hand, never by ctest (README, "Benchmarks"); sanitizer builds leave them out.
option(VAMIR_BENCHMARKS "Build the benchmarks of tests/bench" ON)
if(VAMIR_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The Python module's tests (python/tests), in Debian's Python, when the module is built.
if(TARGET vamir_python)
  add_test(NAME python_test
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_test PROPERTIES LABELS e2e TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:vamir_python>;VAMIR_CLI=$<TARGET_FILE:vamir>")
  # Every script of examples/python run as a user runs it, and its outputs checked.
  add_test(NAME python_examples_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_examples_test.py
      ${PROJECT_SOURCE_DIR}/examples/python)
  set_tests_properties(python_examples_test PROPERTIES LABELS e2e TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:vamir_python>")
endif()

# Solver output: the tolerance of validation, the noise floor, and the corpus of solver runs.
vamir_test(validate_test vamir::vamir)
vamir_test(noise_floor_test vamir::vamir)
vamir_test(corpus_test vamir::vamir)
target_compile_definitions(corpus_test PRIVATE VAMIR_CORPUS_DIR="${PROJECT_SOURCE_DIR}/data/corpus")
