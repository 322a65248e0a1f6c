# Sanitizer builds: VAMIR_SANITIZE lists the sanitizers to build everything with (e.g.
# "address,undefined"); empty (the default) leaves the build as it is. Every target of the tree
# needs them, tests and the CLI included, so they are directory options set before the first
# add_subdirectory rather than per-target flags. UBSan does not recover, so a report fails the
# test that produced it; frame pointers and line tables (-g1) make the reports' stacks name source
# lines in an optimised build.
set(VAMIR_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
if(VAMIR_SANITIZE)
  add_compile_options(-fsanitize=${VAMIR_SANITIZE} -fno-omit-frame-pointer -g1
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${VAMIR_SANITIZE})
endif()

# The fuzz targets of tests/fuzz (libFuzzer, clang only; tests/fuzz/run.sh). All of vamir's code
# is built with libFuzzer's coverage instrumentation and ASan + UBSan, so what a target reaches
# is both explored and checked; the targets alone link libFuzzer's main.
option(VAMIR_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(VAMIR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VAMIR_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(VAMIR_SANITIZE)
    message(FATAL_ERROR "VAMIR_FUZZ sets its own sanitizers; leave VAMIR_SANITIZE empty")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g1
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
