# Target-based warnings for vamir's own code (never global CMAKE_CXX_FLAGS).
function(vamir_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()
