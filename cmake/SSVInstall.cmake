# Install rules: the public headers, the static libraries, the `ssv` command, the CMake package
# SSVToolkit (SSVToolkitConfig.cmake, version file, targets ssv::geometry, ssv::io, ssv::approx,
# ssv::sim, ssv::scenes, FindSSVBullet.cmake) and one pkg-config file per library; then the
# Debian package (cmake/SSVPackage.cmake). Everything installed is relative to the prefix.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SSV_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/SSVToolkit)
set(_ssv_gen ${PROJECT_BINARY_DIR}/generated)

# The .ssv.json format version, from the header that defines it (ssv/io/ssv_json.h).
file(STRINGS ${PROJECT_SOURCE_DIR}/approx/io/include/ssv/io/ssv_json.h _ssv_fmt
     REGEX "kSsvJsonFormatVersion = [0-9]+")
string(REGEX REPLACE ".*kSsvJsonFormatVersion = ([0-9]+).*" "\\1" SSV_FORMAT_VERSION "${_ssv_fmt}")
if(NOT SSV_FORMAT_VERSION MATCHES "^[0-9]+$")
  message(FATAL_ERROR "kSsvJsonFormatVersion not found in ssv/io/ssv_json.h")
endif()

# The installed libraries: exported as ssv::<module>; their include directories are the module
# include/ folders in the build and <prefix>/include once installed.
set(SSV_INSTALLED_LIBRARIES "")
foreach(_m geometry io approx sim scenes)
  if(NOT TARGET ssv_${_m})
    continue()
  endif()
  list(APPEND SSV_INSTALLED_LIBRARIES ssv_${_m})
  set_target_properties(ssv_${_m} PROPERTIES EXPORT_NAME ${_m})
  get_target_property(_dirs ssv_${_m} INTERFACE_INCLUDE_DIRECTORIES)
  set(_iface "")
  foreach(_d IN LISTS _dirs)
    if(_d MATCHES "^\\$<")
      list(APPEND _iface "${_d}")
    else()
      list(APPEND _iface "$<BUILD_INTERFACE:${_d}>")
      install(DIRECTORY ${_d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
              FILES_MATCHING PATTERN "*.h")
    endif()
  endforeach()
  list(APPEND _iface "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  set_target_properties(ssv_${_m} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_iface}")
endforeach()

# What ships names sources relative to the tree (SSV_ASSERT's __FILE__), not by build paths.
foreach(_t ${SSV_INSTALLED_LIBRARIES} ssv ssv_viewer)
  if(TARGET ${_t})
    target_compile_options(${_t} PRIVATE "-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=")
  endif()
endforeach()

# ssv/geometry/version.h: the toolkit's version and the Bullet build (FindSSVBullet.cmake).
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${_ssv_gen}/include/ssv/geometry/version.h @ONLY)
target_include_directories(ssv_geometry PUBLIC $<BUILD_INTERFACE:${_ssv_gen}/include>)
install(FILES ${_ssv_gen}/include/ssv/geometry/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ssv/geometry)

install(TARGETS ${SSV_INSTALLED_LIBRARIES} EXPORT SSVToolkitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ssv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT SSVToolkitTargets NAMESPACE ssv:: DESTINATION ${SSV_INSTALL_CMAKEDIR}
        FILE SSVToolkitTargets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/SSVToolkitConfig.cmake.in
                              ${_ssv_gen}/SSVToolkitConfig.cmake INSTALL_DESTINATION ${SSV_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API, so only the same MAJOR.MINOR satisfies a request.
write_basic_package_version_file(${_ssv_gen}/SSVToolkitConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${_ssv_gen}/SSVToolkitConfig.cmake ${_ssv_gen}/SSVToolkitConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindSSVBullet.cmake
        DESTINATION ${SSV_INSTALL_CMAKEDIR})

# pkg-config: ssv-<module>.pc, prefix found from the file's own place (${pcfiledir}).
string(REGEX MATCHALL "[^/]+" _ssv_libdir_parts "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
set(_ssv_pc_up "")
foreach(_p IN LISTS _ssv_libdir_parts)
  string(APPEND _ssv_pc_up "/..")
endforeach()
set(_ssv_pc_requires_geometry "eigen3 >= 3.4")
set(_ssv_pc_libs_geometry "")
set(_ssv_pc_requires_io "ssv-geometry = ${PROJECT_VERSION}, nlohmann_json >= 3.11, tinygltf")
set(_ssv_pc_libs_io "")
set(_ssv_pc_requires_approx "ssv-geometry = ${PROJECT_VERSION}, ssv-io = ${PROJECT_VERSION}, nanoflann")
set(_ssv_pc_libs_approx "-pthread")
set(_ssv_pc_requires_sim "ssv-geometry = ${PROJECT_VERSION}, bullet-float64 >= ${SSV_BULLET_VERSION}, tbb")
set(_ssv_pc_libs_sim "-lHACD-float64")
set(_ssv_pc_requires_scenes "ssv-approx = ${PROJECT_VERSION}, ssv-sim = ${PROJECT_VERSION}, ssv-io = ${PROJECT_VERSION}")
set(_ssv_pc_libs_scenes "")
foreach(_t ${SSV_INSTALLED_LIBRARIES})
  string(REPLACE "ssv_" "" _ssv_pc_module ${_t})
  set(_ssv_pc_requires "${_ssv_pc_requires_${_ssv_pc_module}}")
  set(_ssv_pc_libs "${_ssv_pc_libs_${_ssv_pc_module}}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/ssv-module.pc.in ${_ssv_gen}/ssv-${_ssv_pc_module}.pc @ONLY)
  install(FILES ${_ssv_gen}/ssv-${_ssv_pc_module}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
         )
endforeach()

install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/THIRD-PARTY.md
        DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/ssv-toolkit)

include(${PROJECT_SOURCE_DIR}/cmake/SSVPackage.cmake)
