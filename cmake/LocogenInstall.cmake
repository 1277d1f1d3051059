# Installation: the runtime (MIT), the built-in model kernels, the generator tool and the CMake
# package (find_package(locogen) -> locogen::runtime, locogen::gen, locogen_add_model()).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(DIRECTORY runtime/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_locogen_export_targets locogen_runtime)
if(TARGET locogen_gen)
  list(APPEND _locogen_export_targets locogen_gen)
  set_target_properties(locogen_gen PROPERTIES EXPORT_NAME gen)
endif()
install(TARGETS ${_locogen_export_targets} EXPORT locogenTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET locogen)
  install(TARGETS locogen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT locogenTargets NAMESPACE locogen:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/locogen)
configure_package_config_file(cmake/locogenConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/locogenConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/locogen)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/locogenConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/locogenConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/locogenConfigVersion.cmake
              cmake/LocogenGenerate.cmake cmake/LocogenSnapshot.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/locogen)
