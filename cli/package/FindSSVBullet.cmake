# FindSSVBullet — the one place that finds the Bullet build SSV Toolkit compiles and links
# against. Used by the toolkit's own build and installed next to SSVToolkitConfig.cmake, so a
# consumer of the CMake package finds the same Bullet build the toolkit was built with.
#
# SSV_BULLET selects the build ("system": Debian's libbullet-dev in double precision, found
# through pkg-config bullet-float64, plus HACD-float64 from libbullet-extras-dev). An installed
# package sets SSV_BULLET (and the version it was built against) before including this module.
#
# Defines:
#   PkgConfig::BULLET        imported target: Bullet's include path, BT_USE_DOUBLE_PRECISION
#                            and libraries (BulletDynamics, BulletCollision, LinearMath, ...)
#   SSVBullet::HACD          imported target: HACD convex decomposition (the `hull` baseline)
#   SSVBullet_FOUND
#   SSV_BULLET               the build: "system"
#   SSV_BULLET_VERSION       Bullet's version, e.g. "3.24"
#   SSV_BULLET_PRECISION     "double" (ssv::sim needs btScalar == double)
#   SSV_BULLET_DESCRIPTION   e.g. "Bullet 3.24 system double"
include(FindPackageHandleStandardArgs)

set(SSV_BULLET "system" CACHE STRING "Bullet build SSV Toolkit uses (system: Debian's libbullet-dev, double precision)")
set_property(CACHE SSV_BULLET PROPERTY STRINGS system)
if(NOT SSV_BULLET STREQUAL "system")
  message(FATAL_ERROR "SSV_BULLET=${SSV_BULLET}: only 'system' is supported")
endif()
# The Bullet version a package was built against (set by SSVToolkitConfig.cmake); else any 3.24+.
if(NOT DEFINED SSV_BULLET_REQUIRED_VERSION)
  set(SSV_BULLET_REQUIRED_VERSION 3.24)
endif()

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  # pkg-config with IMPORTED_TARGET resolves absolute library paths (Bullet's own CONFIG file
  # gives paths relative to its prefix; CMake's FindBullet is single precision only).
  pkg_check_modules(BULLET QUIET IMPORTED_TARGET bullet-float64>=${SSV_BULLET_REQUIRED_VERSION})
endif()
find_library(SSV_HACD_LIBRARY NAMES HACD-float64)
if(SSV_HACD_LIBRARY AND NOT TARGET SSVBullet::HACD)
  add_library(SSVBullet::HACD UNKNOWN IMPORTED)
  set_target_properties(SSVBullet::HACD PROPERTIES IMPORTED_LOCATION "${SSV_HACD_LIBRARY}")
endif()
if(BULLET_FOUND)
  set(SSV_BULLET_VERSION "${BULLET_VERSION}")
  set(SSV_BULLET_PRECISION "double")
  set(SSV_BULLET_DESCRIPTION "Bullet ${SSV_BULLET_VERSION} ${SSV_BULLET} ${SSV_BULLET_PRECISION}")
endif()
find_package_handle_standard_args(SSVBullet
  REQUIRED_VARS SSV_BULLET_DESCRIPTION BULLET_LINK_LIBRARIES SSV_HACD_LIBRARY
  VERSION_VAR SSV_BULLET_VERSION
  REASON_FAILURE_MESSAGE "needs Bullet >= ${SSV_BULLET_REQUIRED_VERSION} in double precision (pkg-config bullet-float64, Debian: libbullet-dev) and HACD-float64 (libbullet-extras-dev)")
