# Install rules: the public headers, the static libraries, the `ssv` command, the CMake package
# SSVToolkit (SSVToolkitConfig.cmake, version file, targets ssv::geometry, ssv::io, ssv::approx,
# ssv::sim, ssv::sim_bullet, ssv::scenes, FindSSVBullet.cmake), one pkg-config file per library,
# with the source build its Bullet (static libraries, headers, ssv-bullet.pc); then the Debian
# package (cli/package/SSVPackage.cmake). Everything installed is relative to the prefix.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SSV_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/SSVToolkit)
# Where the source build's Bullet goes (relative to the prefix).
set(SSV_INSTALL_BULLET_LIBDIR ${CMAKE_INSTALL_LIBDIR}/ssv/bullet)
set(SSV_INSTALL_BULLET_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/ssv/bullet)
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
if(SSV_BULLET_THREADSAFE)
  set(SSV_BULLET_THREADSAFE_01 true)
else()
  set(SSV_BULLET_THREADSAFE_01 false)
endif()
configure_file(${PROJECT_SOURCE_DIR}/cli/package/version.h.in ${_ssv_gen}/include/ssv/geometry/version.h @ONLY)
target_include_directories(ssv_geometry PUBLIC $<BUILD_INTERFACE:${_ssv_gen}/include>)
install(FILES ${_ssv_gen}/include/ssv/geometry/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ssv/geometry)

# ssv::sim_bullet: an interface target (ssv::sim plus Bullet's include paths and definitions) for
# code that includes the adapter headers ssv/sim/bullet/*.h; no library or .pc file of its own.
set(SSV_INSTALLED_INTERFACES "")
if(TARGET ssv_sim_bullet)
  set_target_properties(ssv_sim_bullet PROPERTIES EXPORT_NAME sim_bullet)
  list(APPEND SSV_INSTALLED_INTERFACES ssv_sim_bullet)
endif()

install(TARGETS ${SSV_INSTALLED_LIBRARIES} ${SSV_INSTALLED_INTERFACES} EXPORT SSVToolkitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ssv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT SSVToolkitTargets NAMESPACE ssv:: DESTINATION ${SSV_INSTALL_CMAKEDIR}
        FILE SSVToolkitTargets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cli/package/SSVToolkitConfig.cmake.in
                              ${_ssv_gen}/SSVToolkitConfig.cmake INSTALL_DESTINATION ${SSV_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API, so only the same MAJOR.MINOR satisfies a request.
write_basic_package_version_file(${_ssv_gen}/SSVToolkitConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${_ssv_gen}/SSVToolkitConfig.cmake ${_ssv_gen}/SSVToolkitConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cli/package/FindSSVBullet.cmake
        DESTINATION ${SSV_INSTALL_CMAKEDIR})

# The source build's Bullet (SSV_BULLET=source) ships with the package: its static libraries in
# <libdir>/ssv/bullet, its headers in <includedir>/ssv/bullet, its licence next to the toolkit's
# and ssv-bullet.pc; SSVToolkitConfig.cmake and the .pc files find them relative to the prefix.
# A system-Bullet build names Debian's libbullet-dev instead.
if(SSV_BULLET STREQUAL "source")
  install(FILES ${SSV_BULLET_LIBRARIES} DESTINATION ${SSV_INSTALL_BULLET_LIBDIR})
  install(DIRECTORY ${SSV_BULLET_INCLUDEDIR}/ DESTINATION ${SSV_INSTALL_BULLET_INCLUDEDIR}
          PATTERN BulletFileLoader EXCLUDE PATTERN BulletWorldImporter EXCLUDE)
  foreach(_f LICENSE.txt copyright)
    if(EXISTS ${SSV_BULLET_INCLUDEDIR}/../../share/doc/bullet/${_f})
      install(FILES ${SSV_BULLET_INCLUDEDIR}/../../share/doc/bullet/${_f}
              DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/ssv-toolkit RENAME bullet-${_f})
    endif()
  endforeach()
endif()

# pkg-config: ssv-<module>.pc, prefix found from the file's own place (${pcfiledir}).
string(REGEX MATCHALL "[^/]+" _ssv_libdir_parts "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
set(_ssv_pc_up "")
foreach(_p IN LISTS _ssv_libdir_parts)
  string(APPEND _ssv_pc_up "/..")
endforeach()
# Requires and Libs from what each library links (public and private: the libraries are static).
set(_ssv_pc_of_Eigen3::Eigen "eigen3 >= 3.4")
set(_ssv_pc_of_nlohmann_json::nlohmann_json "nlohmann_json >= 3.11")
set(_ssv_pc_of_TinyGLTF::TinyGLTF "tinygltf, assimp >= 5")  # assimp after tinygltf (top CMakeLists.txt)
set(_ssv_pc_of_nanoflann::nanoflann "nanoflann >= 1.4")
if(SSV_BULLET STREQUAL "source")
  set(_ssv_pc_of_SSV::Bullet "ssv-bullet = ${PROJECT_VERSION}")
else()
  set(_ssv_pc_of_SSV::Bullet "bullet-float64 >= ${SSV_BULLET_VERSION}")
endif()
set(_ssv_pc_of_TBB::tbb "tbb")
set(_ssv_lib_of_SSV::BulletHACD "-lHACD-float64")
set(_ssv_lib_of_Threads::Threads "-pthread")
foreach(_t ${SSV_INSTALLED_LIBRARIES})
  get_target_property(_links ${_t} LINK_LIBRARIES)
  set(_req "")
  set(_libs "")
  foreach(_l IN LISTS _links)
    string(REGEX REPLACE "^ssv::" "" _m "${_l}")
    if(NOT _m STREQUAL _l AND TARGET ssv_${_m})
      list(APPEND _req "ssv-${_m} = ${PROJECT_VERSION}")
    elseif(DEFINED _ssv_pc_of_${_l})
      list(APPEND _req "${_ssv_pc_of_${_l}}")
    elseif(DEFINED _ssv_lib_of_${_l})
      list(APPEND _libs "${_ssv_lib_of_${_l}}")
    else()
      message(FATAL_ERROR "SSVInstall.cmake: ${_t} links ${_l}: add its pkg-config name or flag")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES _req)
  list(REMOVE_DUPLICATES _libs)
  list(JOIN _req ", " _ssv_pc_requires)
  list(JOIN _libs " " _ssv_pc_libs)
  string(REPLACE "ssv_" "" _ssv_pc_module ${_t})
  configure_file(${PROJECT_SOURCE_DIR}/cli/package/ssv-module.pc.in ${_ssv_gen}/ssv-${_ssv_pc_module}.pc @ONLY)
  install(FILES ${_ssv_gen}/ssv-${_ssv_pc_module}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()

# ssv-bullet.pc: the source build's Bullet inside the prefix (ssv-sim.pc requires it).
if(SSV_BULLET STREQUAL "source")
  set(_ssv_pc_bullet_libs "")
  foreach(_f IN LISTS SSV_BULLET_LIBRARIES)
    get_filename_component(_n "${_f}" NAME_WE)
    string(REGEX REPLACE "^lib" "-l" _n "${_n}")
    string(APPEND _ssv_pc_bullet_libs " ${_n}")
  endforeach()
  file(WRITE ${_ssv_gen}/ssv-bullet.pc
"prefix=\${pcfiledir}${_ssv_pc_up}
libdir=\${prefix}/${SSV_INSTALL_BULLET_LIBDIR}
includedir=\${prefix}/${SSV_INSTALL_BULLET_INCLUDEDIR}

Name: ssv-bullet
Description: ${SSV_BULLET_DESCRIPTION} (static; the Bullet SSV Toolkit ${PROJECT_VERSION} is built with)
Version: ${PROJECT_VERSION}
Libs: -L\${libdir}${_ssv_pc_bullet_libs} -pthread
Cflags: -I\${includedir} -DBT_USE_DOUBLE_PRECISION -DBT_THREADSAFE=1
")
  install(FILES ${_ssv_gen}/ssv-bullet.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()

install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/THIRD-PARTY.md
        DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/ssv-toolkit)

include(${PROJECT_SOURCE_DIR}/cli/package/SSVPackage.cmake)
