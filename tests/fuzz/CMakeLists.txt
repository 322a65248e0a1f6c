# One fuzz target per reader (README, "Fuzzing"). With VAMIR_FUZZ each becomes a libFuzzer
# executable fuzz_<target>; with the tests each is also linked to replay_main.cpp as
# fuzz_replay_<target>, and a test replays its seed corpus and its regressions (inputs that once
# crashed) through the normal build's reader.
set(VAMIR_FUZZ_TARGETS
  fractions_vtk fractions_vti fractions_vtr fractions_npy fractions_vdb
  openfoam_field openfoam_case
  mesh_vtp mesh_vtk mesh_ply mesh_obj mesh_off mesh_stl
)

find_package(OpenVDB REQUIRED)

function(vamir_fuzz_libraries target name)
  if(name STREQUAL "fractions_vdb")
    # The .vdb reader and its structure check are the sources of the level-set library that need
    # nothing else of it: compiled alone here, so fuzzing it does not wait for the level-set strategy to build.
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/levelset/vamir/levelset/vdb_fractions.cpp
      ${PROJECT_SOURCE_DIR}/levelset/vamir/levelset/vdb_structure.cpp)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/levelset)
    target_link_libraries(${target} PRIVATE vamir_model OpenVDB::openvdb)
  elseif(name MATCHES "^fractions_")
    target_link_libraries(${target} PRIVATE vamir_io)
  elseif(name MATCHES "^openfoam_")
    target_link_libraries(${target} PRIVATE vamir_openfoam)
  else()
    target_link_libraries(${target} PRIVATE vamir_meshio)
  endif()
  vamir_warnings(${target})
endfunction()

if(VAMIR_FUZZ)
  add_custom_target(fuzz_targets)
  foreach(name IN LISTS VAMIR_FUZZ_TARGETS)
    add_executable(fuzz_${name} ${name}.cpp)
    vamir_fuzz_libraries(fuzz_${name} ${name})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    if(name STREQUAL "fractions_vdb")
      # The one target that includes OpenVDB, hence oneTBB: its headers' known reports are left
      # unchecked (cmake/sanitize-ignorelist.txt says which and why).
      target_compile_options(fuzz_${name} PRIVATE
        -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/cmake/sanitize-ignorelist.txt)
    endif()
    add_dependencies(fuzz_targets fuzz_${name})
  endforeach()
endif()

if(VAMIR_BUILD_TESTS)
  add_library(vamir_fuzz_replay OBJECT replay_main.cpp)
  vamir_warnings(vamir_fuzz_replay)
  foreach(name IN LISTS VAMIR_FUZZ_TARGETS)
    add_executable(fuzz_replay_${name} ${name}.cpp $<TARGET_OBJECTS:vamir_fuzz_replay>)
    vamir_fuzz_libraries(fuzz_replay_${name} ${name})
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_replay_${name} ${inputs})
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS unit TIMEOUT 300)
  endforeach()
endif()
