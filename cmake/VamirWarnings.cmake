# Target-based warnings for vamir's own code (never global CMAKE_CXX_FLAGS).
function(vamir_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

# A library of vamir's: warnings, the alias vamir::<name> (vamir_io -> vamir::io), and a place in
# the installed package (VAMIR_LIBRARIES, which the top level installs and exports).
function(vamir_library target)
  vamir_warnings(${target})
  string(REGEX REPLACE "^vamir_" "" short ${target})
  add_library(vamir::${short} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${short})
  set_property(GLOBAL APPEND PROPERTY VAMIR_LIBRARIES ${target})
endfunction()
