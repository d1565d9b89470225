# cmake --install: the public headers, the static and the shared library, the CMake package
# (find_package(specula CONFIG REQUIRED); targets specula::specula and specula::specula_static),
# its version file (same major and minor version required while the major is 0) and a pkg-config
# file.
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/specula
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/specula/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/specula)

set_target_properties(specula_shared PROPERTIES EXPORT_NAME specula)
set_target_properties(specula PROPERTIES EXPORT_NAME specula_static)
install(TARGETS specula specula_shared EXPORT specula-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(SPECULA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/specula)
install(EXPORT specula-targets NAMESPACE specula:: DESTINATION ${SPECULA_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/specula-config.cmake.in
                              ${PROJECT_BINARY_DIR}/specula-config.cmake
                              INSTALL_DESTINATION ${SPECULA_CMAKE_DIR})
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(SPECULA_VERSION_COMPATIBILITY SameMinorVersion)
else()
  set(SPECULA_VERSION_COMPATIBILITY SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/specula-config-version.cmake
                                 COMPATIBILITY ${SPECULA_VERSION_COMPATIBILITY})
install(FILES ${PROJECT_BINARY_DIR}/specula-config.cmake
              ${PROJECT_BINARY_DIR}/specula-config-version.cmake
        DESTINATION ${SPECULA_CMAKE_DIR})

# The .pc file finds its prefix from where it lies (${pcfiledir}), so the install can move.
file(RELATIVE_PATH SPECULA_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/specula.pc.in ${PROJECT_BINARY_DIR}/specula.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/specula.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
