# Install layout (ROS 2 overlay-safe): headers in include/hamilton/hamilton/..., with
# include/hamilton on the consumers' include path, so a stale copy in an underlay's plain
# include/ cannot shadow this one.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(HAMILTON_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/hamilton/cmake")

install(TARGETS hamilton EXPORT hamiltonTargets)
install(DIRECTORY include/hamilton DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/hamilton")
install(EXPORT hamiltonTargets NAMESPACE hamilton:: DESTINATION "${HAMILTON_CMAKE_DIR}")

configure_package_config_file(cmake/hamiltonConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfig.cmake"
  INSTALL_DESTINATION "${HAMILTON_CMAKE_DIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfigVersion.cmake"
  DESTINATION "${HAMILTON_CMAKE_DIR}")

configure_file(cmake/hamilton.pc.in "${CMAKE_CURRENT_BINARY_DIR}/hamilton.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/hamilton.pc" DESTINATION "${CMAKE_INSTALL_DATADIR}/pkgconfig")

install(FILES package.xml LICENSE DESTINATION "${CMAKE_INSTALL_DATADIR}/hamilton")
# The ament index marker: makes `ros2 pkg prefix hamilton` and rosdep find the package.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/ament_index_marker" "")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ament_index_marker"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/ament_index/resource_index/packages"
  RENAME hamilton)
