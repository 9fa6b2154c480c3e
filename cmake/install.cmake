# `cmake --install BUILD --prefix P`: the program, the libraries with their public headers (under
# P/include/granflux), the plotting scripts (P/share/granflux) and the CMake package granflux, so that
# another project writes find_package(granflux) and links granflux::continuum, ::particles, ::coupling.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

foreach(part core continuum particles coupling)
  set_target_properties(granflux_${part} PROPERTIES EXPORT_NAME ${part})
  add_library(granflux::${part} ALIAS granflux_${part})
endforeach()
install(TARGETS granflux_core granflux_continuum granflux_particles granflux_coupling EXPORT granfluxTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS granflux RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(part core continuum particles coupling)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${part} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/granflux
          FILES_MATCHING PATTERN "*.hpp" PATTERN "*.def")
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/granflux/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/granflux/granflux)
install(FILES ${GRANFLUX_PLOT_SCRIPTS} DESTINATION ${CMAKE_INSTALL_DATADIR}/granflux)

set(GRANFLUX_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/granflux)
install(EXPORT granfluxTargets NAMESPACE granflux:: DESTINATION ${GRANFLUX_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/granfluxConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/granfluxConfig.cmake INSTALL_DESTINATION ${GRANFLUX_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/granfluxConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/granfluxConfig.cmake ${CMAKE_BINARY_DIR}/granfluxConfigVersion.cmake
        DESTINATION ${GRANFLUX_CMAKE_DIR})
