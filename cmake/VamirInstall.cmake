# `cmake --install`: the libraries, their headers, the vamir command and the package files that
# make find_package(vamir) give vamir::vamir.
include(CMakePackageConfigHelpers)

get_property(vamir_libraries GLOBAL PROPERTY VAMIR_LIBRARIES)
install(TARGETS ${vamir_libraries} EXPORT vamirTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS vamir RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(root lib mesh levelset)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${root}/vamir DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.h")
endforeach()

set(vamir_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/vamir)
install(EXPORT vamirTargets NAMESPACE vamir:: DESTINATION ${vamir_package_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/vamirConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vamirConfig.cmake INSTALL_DESTINATION ${vamir_package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vamirConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vamirConfig.cmake ${PROJECT_BINARY_DIR}/vamirConfigVersion.cmake
  DESTINATION ${vamir_package_dir})
