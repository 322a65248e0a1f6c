cmake_minimum_required(VERSION 3.25)
project(vamir VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries also link into the Python module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VAMIR_BUILD_TESTS "Build the test suite and benchmarks" ON)
option(VAMIR_PYTHON "Build the Python module (python/) when pybind11 is found" ON)

# Debian's FindOpenVDB.cmake lives in lib/<multiarch>/cmake/OpenVDB; TBB's config must be found
# before it, or OpenVDB's bundled FindTBB clashes.
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
if(CMAKE_LIBRARY_ARCHITECTURE)
  list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
endif()
find_package(TBB CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

include(cmake/VamirWarnings.cmake)
include(cmake/VamirSanitize.cmake)

include(GNUInstallDirs)

# Dependencies point one way (docs/ARCHITECTURE.md): lib <- mesh <- levelset <- the facade <- cli.
add_subdirectory(lib)
add_subdirectory(mesh)
add_subdirectory(levelset)
add_subdirectory(lib/vamir/api)
add_subdirectory(cli)
include(cmake/VamirInstall.cmake)
if(VAMIR_PYTHON)
  add_subdirectory(python)
endif()

if(VAMIR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets (VAMIR_FUZZ) and, with the tests, the replay of their corpora and regressions.
if(VAMIR_BUILD_TESTS OR VAMIR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
