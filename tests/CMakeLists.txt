find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per module: vamir_test(NAME LIBRARIES...) builds NAME.cpp.
function(vamir_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  vamir_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

vamir_test(model_test vamir_model)
vamir_test(picture_test vamir_picture PNG::PNG)

# End-to-end tests of the command line, in Debian's Python.
add_test(NAME cli_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:vamir>)
set_tests_properties(cli_test PROPERTIES LABELS e2e TIMEOUT 600)
