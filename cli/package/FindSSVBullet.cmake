# FindSSVBullet — the one place that finds the Bullet build SSV Toolkit compiles and links
# against: Bullet 3.24 in double precision. Used by the toolkit's own build and installed next to
# SSVToolkitConfig.cmake, so a consumer of the CMake package links the same Bullet build.
#
# SSV_BULLET selects the build:
#  * source (default): Debian's source package built thread-safe (BULLET2_MULTITHREADING=ON,
#    static, PIC) by examples/scripts/build_bullet.sh into SSV_BULLET_PREFIX, by default
#    ${XDG_CACHE_HOME:-$HOME/.cache}/ssv/bullet/<SSV_BULLET_SOURCE_VERSION>/prefix (outside the
#    clone, once per version: the script returns at once when that prefix is built). Everything
#    that includes Bullet then compiles with BT_THREADSAFE=1 and sim::World steps on Bullet's
#    parallel world. A prefix given by hand is used as it is (lib/ and include/bullet/).
#  * system: Debian's libbullet-dev (pkg-config bullet-float64) and libbullet-extras-dev (HACD,
#    the .bullet importers); not thread-safe (one thread for Bullet's islands and solver).
# An installed package sets SSV_BULLET, SSV_BULLET_REQUIRED_VERSION and, for the source build,
# SSV_BULLET_LIBDIR / SSV_BULLET_INCLUDEDIR (inside its own prefix) before including this module;
# nothing is built then.
#
# Defines the imported targets
#   SSV::Bullet          BulletDynamics, BulletCollision, LinearMath (+ BT_USE_DOUBLE_PRECISION,
#                        and BT_THREADSAFE=1 with the source build)
#   SSV::BulletHACD      HACD (the `hull` baseline)
#   SSV::BulletImporter  BulletWorldImporter + BulletFileLoader, when present (the .bullet export
#                        test; not installed with the package)
# and the variables
#   SSVBullet_FOUND
#   SSV_BULLET              "source" or "system"
#   SSV_BULLET_VERSION      Bullet's version, e.g. "3.24"
#   SSV_BULLET_PRECISION    "double" (ssv::sim needs btScalar == double)
#   SSV_BULLET_THREADSAFE   ON with the source build
#   SSV_BULLET_LIBDIR       source build: the folder of the static libraries
#   SSV_BULLET_INCLUDEDIR   the folder that holds btBulletDynamicsCommon.h
#   SSV_BULLET_LIBRARIES    the library files, in link order (the package installs them)
#   SSV_BULLET_DESCRIPTION  e.g. "Bullet 3.24 source thread-safe double"
include(FindPackageHandleStandardArgs)

if(NOT DEFINED SSV_BULLET)  # an installed package sets it (a plain variable)
  set(SSV_BULLET "source" CACHE STRING
      "Bullet build: source (thread-safe, built once from Debian's source package) or system (libbullet-dev)")
  set_property(CACHE SSV_BULLET PROPERTY STRINGS source system)
endif()
# The Bullet version a package was built against (set by SSVToolkitConfig.cmake); else 3.24+.
if(NOT DEFINED SSV_BULLET_REQUIRED_VERSION)
  set(SSV_BULLET_REQUIRED_VERSION 3.24)
endif()

# The source build's prefix: built by build_bullet.sh unless given by hand or installed.
function(_ssv_bullet_build_source)
  set(SSV_BULLET_SOURCE_VERSION "3.24+dfsg-2" CACHE STRING
      "Debian version of the bullet source package (SSV_BULLET=source)")
  if(DEFINED ENV{XDG_CACHE_HOME} AND NOT "$ENV{XDG_CACHE_HOME}" STREQUAL "")
    set(_cache "$ENV{XDG_CACHE_HOME}/ssv/bullet")
  else()
    set(_cache "$ENV{HOME}/.cache/ssv/bullet")
  endif()
  set(_default "${_cache}/${SSV_BULLET_SOURCE_VERSION}/prefix")
  set(SSV_BULLET_PREFIX "${_default}" CACHE PATH
      "Prefix of the thread-safe Bullet (SSV_BULLET=source; lib/, include/bullet/)")
  if(SSV_BULLET_PREFIX STREQUAL _default)
    # Cheap when built: the script checks its stamp and returns.
    execute_process(
      COMMAND ${CMAKE_COMMAND} -E env SSV_BULLET_SOURCE_VERSION=${SSV_BULLET_SOURCE_VERSION}
              bash "${PROJECT_SOURCE_DIR}/examples/scripts/build_bullet.sh" "${_cache}"
      RESULT_VARIABLE _rc OUTPUT_QUIET)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "Bullet ${SSV_BULLET_SOURCE_VERSION} did not build into ${SSV_BULLET_PREFIX} "
                          "(examples/scripts/build_bullet.sh); -DSSV_BULLET=system uses libbullet-dev")
    endif()
  endif()
  string(REGEX MATCH "^[0-9]+\\.[0-9]+" _version "${SSV_BULLET_SOURCE_VERSION}")
  set(SSV_BULLET_VERSION "${_version}" PARENT_SCOPE)
  set(SSV_BULLET_LIBDIR "${SSV_BULLET_PREFIX}/lib" PARENT_SCOPE)
  set(SSV_BULLET_INCLUDEDIR "${SSV_BULLET_PREFIX}/include/bullet" PARENT_SCOPE)
endfunction()

# find_library/find_path results are cached: a build folder switched to the other SSV_BULLET (or
# to another source prefix) forgets the paths the previous one found.
set(_ssv_bullet_libs LinearMath BulletCollision BulletDynamics HACD BulletFileLoader BulletWorldImporter)
if(DEFINED _SSV_BULLET_PATHS_FOR AND NOT _SSV_BULLET_PATHS_FOR STREQUAL SSV_BULLET)
  foreach(_l ${_ssv_bullet_libs})
    unset(SSV_BULLET_${_l}_LIBRARY CACHE)
  endforeach()
  unset(SSV_BULLET_INCLUDEDIR CACHE)
endif()
set(_SSV_BULLET_PATHS_FOR "${SSV_BULLET}" CACHE INTERNAL "SSV_BULLET the cached Bullet paths belong to")

set(_ssv_bullet_search "")
if(SSV_BULLET STREQUAL "source")
  if(NOT DEFINED SSV_BULLET_LIBDIR)  # the toolkit's own build (an installed package sets it)
    _ssv_bullet_build_source()
  else()
    set(SSV_BULLET_VERSION "${SSV_BULLET_REQUIRED_VERSION}")
  endif()
  set(_ssv_bullet_search HINTS "${SSV_BULLET_LIBDIR}" NO_DEFAULT_PATH)
  set(SSV_BULLET_THREADSAFE ON)
elseif(SSV_BULLET STREQUAL "system")
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(_SSV_BULLET_PC QUIET bullet-float64>=${SSV_BULLET_REQUIRED_VERSION})
  endif()
  if(_SSV_BULLET_PC_FOUND)
    set(SSV_BULLET_VERSION "${_SSV_BULLET_PC_VERSION}")
    set(_ssv_bullet_search HINTS ${_SSV_BULLET_PC_LIBRARY_DIRS})
    find_path(SSV_BULLET_INCLUDEDIR NAMES btBulletDynamicsCommon.h
              HINTS ${_SSV_BULLET_PC_INCLUDE_DIRS} PATH_SUFFIXES bullet)
  endif()
  set(SSV_BULLET_THREADSAFE OFF)
else()
  message(FATAL_ERROR "SSV_BULLET is '${SSV_BULLET}': source or system")
endif()

# One imported library per Bullet library (static with source, shared with system).
set(SSV_BULLET_LIBRARIES "")
foreach(_l ${_ssv_bullet_libs})
  if(SSV_BULLET STREQUAL "source" AND SSV_BULLET_${_l}_LIBRARY)
    get_filename_component(_dir "${SSV_BULLET_${_l}_LIBRARY}" DIRECTORY)
    if(NOT _dir STREQUAL SSV_BULLET_LIBDIR)
      unset(SSV_BULLET_${_l}_LIBRARY CACHE)
    endif()
  endif()
  find_library(SSV_BULLET_${_l}_LIBRARY NAMES ${_l}-float64 ${_ssv_bullet_search})
  if(SSV_BULLET_${_l}_LIBRARY AND NOT TARGET SSV::Bullet${_l})
    add_library(SSV::Bullet${_l} UNKNOWN IMPORTED)
    set_target_properties(SSV::Bullet${_l} PROPERTIES IMPORTED_LOCATION "${SSV_BULLET_${_l}_LIBRARY}")
  endif()
endforeach()
if(SSV_BULLET_LinearMath_LIBRARY AND SSV_BULLET_BulletCollision_LIBRARY
   AND SSV_BULLET_BulletDynamics_LIBRARY AND SSV_BULLET_HACD_LIBRARY AND SSV_BULLET_INCLUDEDIR)
  set(SSV_BULLET_PRECISION "double")
  set(SSV_BULLET_LIBRARIES ${SSV_BULLET_BulletDynamics_LIBRARY} ${SSV_BULLET_BulletCollision_LIBRARY}
                           ${SSV_BULLET_HACD_LIBRARY} ${SSV_BULLET_LinearMath_LIBRARY})
  if(SSV_BULLET_THREADSAFE)
    set(SSV_BULLET_DESCRIPTION "Bullet ${SSV_BULLET_VERSION} ${SSV_BULLET} thread-safe ${SSV_BULLET_PRECISION}")
  else()
    set(SSV_BULLET_DESCRIPTION "Bullet ${SSV_BULLET_VERSION} ${SSV_BULLET} ${SSV_BULLET_PRECISION}")
  endif()
endif()
find_package_handle_standard_args(SSVBullet
  REQUIRED_VARS SSV_BULLET_DESCRIPTION SSV_BULLET_INCLUDEDIR SSV_BULLET_LinearMath_LIBRARY
                SSV_BULLET_BulletCollision_LIBRARY SSV_BULLET_BulletDynamics_LIBRARY SSV_BULLET_HACD_LIBRARY
  VERSION_VAR SSV_BULLET_VERSION
  REASON_FAILURE_MESSAGE "SSV_BULLET=${SSV_BULLET} needs Bullet >= ${SSV_BULLET_REQUIRED_VERSION} in double precision (source: examples/scripts/build_bullet.sh, system: libbullet-dev and libbullet-extras-dev)")

if(SSVBullet_FOUND AND NOT TARGET SSV::Bullet)
  set_target_properties(SSV::BulletLinearMath PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${SSV_BULLET_INCLUDEDIR}"
    INTERFACE_COMPILE_DEFINITIONS "BT_USE_DOUBLE_PRECISION;$<$<BOOL:${SSV_BULLET_THREADSAFE}>:BT_THREADSAFE=1>"
    INTERFACE_LINK_LIBRARIES Threads::Threads)
  set_target_properties(SSV::BulletBulletCollision PROPERTIES INTERFACE_LINK_LIBRARIES SSV::BulletLinearMath)
  set_target_properties(SSV::BulletBulletDynamics PROPERTIES INTERFACE_LINK_LIBRARIES SSV::BulletBulletCollision)
  set_target_properties(SSV::BulletHACD PROPERTIES INTERFACE_LINK_LIBRARIES SSV::BulletLinearMath)
  add_library(SSV::Bullet INTERFACE IMPORTED)
  set_target_properties(SSV::Bullet PROPERTIES INTERFACE_LINK_LIBRARIES SSV::BulletBulletDynamics)
  if(TARGET SSV::BulletBulletWorldImporter AND TARGET SSV::BulletBulletFileLoader)
    set_target_properties(SSV::BulletBulletFileLoader PROPERTIES INTERFACE_LINK_LIBRARIES SSV::BulletLinearMath)
    set_target_properties(SSV::BulletBulletWorldImporter PROPERTIES
      INTERFACE_LINK_LIBRARIES "SSV::BulletBulletFileLoader;SSV::BulletBulletDynamics")
    add_library(SSV::BulletImporter INTERFACE IMPORTED)
    set_target_properties(SSV::BulletImporter PROPERTIES INTERFACE_LINK_LIBRARIES SSV::BulletBulletWorldImporter)
  endif()
endif()
