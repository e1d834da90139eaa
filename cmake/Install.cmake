# `cmake --install build --prefix P`: the command line, the libraries, the public header and a
# CMake package, so that another project writes
#   find_package(cdprbound)  and  target_link_libraries(app cdprbound::cdprbound).
# The public header is api/Case.hpp (installed as cdprbound/Case.hpp); the other libraries are
# the static archives it is made of, exported so that the linker finds them, their headers not
# installed: what a user includes stays apart from what is internal.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(cdpr_api PROPERTIES EXPORT_NAME cdprbound)
install(TARGETS cdprbound RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS cdpr_model cdpr_kinematics cdpr_problem cdpr_interval cdpr_certify cdpr_solvers
                cdpr_formulations ${backends} cdpr_registry cdpr_io cdpr_arena cdpr_api
        EXPORT cdprboundTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES api/Case.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cdprbound)

set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cdprbound)
install(EXPORT cdprboundTargets NAMESPACE cdprbound:: DESTINATION ${package_dir})
configure_package_config_file(cmake/cdprboundConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cdprboundConfig.cmake INSTALL_DESTINATION ${package_dir})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cdprboundConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cdprboundConfig.cmake
              ${CMAKE_BINARY_DIR}/cdprboundConfigVersion.cmake
        DESTINATION ${package_dir})
