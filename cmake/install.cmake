# `cmake --install`: the programs (kouxing, and kouxing-speak, the GPL helper, when built), the
# public library and its headers, the data under share/kouxing, a CMake package
# (find_package(kouxing) → kouxing::kouxing) and a pkg-config file.
include(CMakePackageConfigHelpers)
install(TARGETS kouxing RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET kouxing-speak)
  install(TARGETS kouxing-speak RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(TARGETS kouxing_shared EXPORT kouxingTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/kouxing/kouxing.h include/kouxing/error.h ${PROJECT_BINARY_DIR}/include/kouxing/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kouxing)
# The data the library and the program read: the tables, the lexicon, the default head and its
# calibrated rig (not the uncalibrated one the build starts from), and serve's page with three.js.
install(DIRECTORY ${KOUXING_DATA_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kouxing
  FILES_MATCHING PATTERN "*.yaml" PATTERN "*.bin" PATTERN "*.glb" PATTERN "*.html" PATTERN "*.css" PATTERN "*.mjs" PATTERN "*.js"
  PATTERN "LICENSE" PATTERN "head.uncalibrated.rig.yaml" EXCLUDE)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/kouxing)
install(EXPORT kouxingTargets NAMESPACE kouxing:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/kouxingConfig.cmake.in
  ${PROJECT_BINARY_DIR}/kouxingConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/kouxingConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/kouxingConfig.cmake ${PROJECT_BINARY_DIR}/kouxingConfigVersion.cmake
  DESTINATION ${config_dir})

# The prefix from where the .pc file lies, so that `cmake --install --prefix P` anywhere gives a
# file that is right there.
file(RELATIVE_PATH KOUXING_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/kouxing.pc.in ${PROJECT_BINARY_DIR}/kouxing.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/kouxing.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
