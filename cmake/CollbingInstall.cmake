# cmake --install: the robot-side libraries (base, demircf and, when built, configio and
# organization), their headers, the CMake package collbingConfig.cmake (targets collbing::*)
# and collbing.pc. The simulator (physics, capabilities, plans, render, apps) is not installed.
include(CMakePackageConfigHelpers)

set(collbing_install_targets collbing_base demircf)
set(collbing_header_dirs ${PROJECT_SOURCE_DIR}/core/base/include/collbing/base
                         ${PROJECT_SOURCE_DIR}/core/include/collbing/core)
set(COLLBING_PC_REQUIRES "spdlog")
set(COLLBING_PC_LIBS "-ldemircf")
if(COLLBING_BUILD_ORGANIZATION)
  list(APPEND collbing_install_targets collbing_configio collbing_organization)
  list(APPEND collbing_header_dirs ${PROJECT_SOURCE_DIR}/core/configio/include/collbing/configio
                                   ${PROJECT_SOURCE_DIR}/organization/include/collbing/organization)
  set(COLLBING_PC_REQUIRES "spdlog pugixml")
  set(COLLBING_PC_LIBS "-lcollbing_organization -lcollbing_configio -ldemircf")
endif()

install(TARGETS ${collbing_install_targets} EXPORT collbingTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${collbing_header_dirs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/collbing)

set(collbing_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/collbing)
install(EXPORT collbingTargets NAMESPACE collbing:: DESTINATION ${collbing_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/collbingConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/collbingConfig.cmake
                              INSTALL_DESTINATION ${collbing_cmake_dir})
# 0.x: minor versions may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/collbingConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/collbingConfig.cmake
              ${PROJECT_BINARY_DIR}/collbingConfigVersion.cmake
        DESTINATION ${collbing_cmake_dir})

file(RELATIVE_PATH COLLBING_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" COLLBING_PC_TO_PREFIX "${COLLBING_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/collbing.pc.in ${PROJECT_BINARY_DIR}/collbing.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/collbing.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
