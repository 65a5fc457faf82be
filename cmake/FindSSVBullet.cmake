# Bullet 3.24 in double precision, found in one place. SSV_BULLET picks the build:
#  * source (default): Debian's source package built thread-safe (BULLET2_MULTITHREADING=ON) by
#    examples/scripts/build_bullet.sh into SSV_BULLET_PREFIX (default
#    <source>/.cache/bullet/<version>/prefix, built here at configure time when missing, once
#    per version); the toolkit then compiles with BT_THREADSAFE=1 and sim::World steps on
#    Bullet's parallel world;
#  * system: Debian's libbullet-dev and libbullet-extras-dev (not thread-safe: one thread for
#    the solver).
# Defines the imported targets
#   SSV::Bullet          LinearMath, BulletCollision, BulletDynamics (+ BT_USE_DOUBLE_PRECISION,
#                        and BT_THREADSAFE=1 with the source build)
#   SSV::BulletHACD      HACD (the hull baseline)
#   SSV::BulletImporter  BulletWorldImporter + BulletFileLoader (the .bullet export test)
# and SSV_BULLET_THREADSAFE (ON with the source build).
set(SSV_BULLET "source" CACHE STRING "Bullet build: source (thread-safe, built from Debian's source package) or system (libbullet-dev)")
set_property(CACHE SSV_BULLET PROPERTY STRINGS source system)
set(SSV_BULLET_VERSION "3.24+dfsg-2" CACHE STRING "Debian version of the bullet source package (SSV_BULLET=source)")

if(SSV_BULLET STREQUAL "source")
  set(SSV_BULLET_PREFIX "${PROJECT_SOURCE_DIR}/.cache/bullet/${SSV_BULLET_VERSION}/prefix"
      CACHE PATH "Install prefix of the thread-safe Bullet (SSV_BULLET=source)")
  if(NOT EXISTS "${SSV_BULLET_PREFIX}/.ssv-built")
    get_filename_component(_ssv_bullet_cache "${SSV_BULLET_PREFIX}/../.." ABSOLUTE)
    message(STATUS "Building Bullet ${SSV_BULLET_VERSION} into ${SSV_BULLET_PREFIX}")
    execute_process(
      COMMAND ${CMAKE_COMMAND} -E env SSV_BULLET_VERSION=${SSV_BULLET_VERSION}
              bash "${PROJECT_SOURCE_DIR}/examples/scripts/build_bullet.sh" "${_ssv_bullet_cache}"
      RESULT_VARIABLE _ssv_bullet_rc OUTPUT_QUIET)
    if(NOT _ssv_bullet_rc EQUAL 0 OR NOT EXISTS "${SSV_BULLET_PREFIX}/.ssv-built")
      message(FATAL_ERROR "Bullet ${SSV_BULLET_VERSION} did not build into ${SSV_BULLET_PREFIX} "
                          "(examples/scripts/build_bullet.sh); -DSSV_BULLET=system uses libbullet-dev")
    endif()
  endif()
  set(_ssv_bullet_hints HINTS "${SSV_BULLET_PREFIX}/lib" NO_DEFAULT_PATH)
  set(_ssv_bullet_include "${SSV_BULLET_PREFIX}/include/bullet")
  set(SSV_BULLET_THREADSAFE ON)
elseif(SSV_BULLET STREQUAL "system")
  set(_ssv_bullet_hints PATH_SUFFIXES lib)
  find_path(_ssv_bullet_include NAMES btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
  set(SSV_BULLET_THREADSAFE OFF)
else()
  message(FATAL_ERROR "SSV_BULLET is '${SSV_BULLET}': source or system")
endif()

# One imported static-or-shared library per Bullet library, linked in dependency order.
function(_ssv_bullet_library target name)
  find_library(SSV_BULLET_${name}_LIBRARY NAMES ${name}-float64 ${_ssv_bullet_hints} REQUIRED)
  add_library(${target} UNKNOWN IMPORTED)
  set_target_properties(${target} PROPERTIES IMPORTED_LOCATION "${SSV_BULLET_${name}_LIBRARY}")
endfunction()
if(NOT TARGET SSV::Bullet)
  _ssv_bullet_library(_ssv_bullet_linear_math LinearMath)
  _ssv_bullet_library(_ssv_bullet_collision BulletCollision)
  _ssv_bullet_library(_ssv_bullet_dynamics BulletDynamics)
  _ssv_bullet_library(_ssv_bullet_hacd HACD)
  _ssv_bullet_library(_ssv_bullet_file_loader BulletFileLoader)
  _ssv_bullet_library(_ssv_bullet_world_importer BulletWorldImporter)
  set_target_properties(_ssv_bullet_linear_math PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${_ssv_bullet_include}"
    INTERFACE_COMPILE_DEFINITIONS
      "BT_USE_DOUBLE_PRECISION;$<$<BOOL:${SSV_BULLET_THREADSAFE}>:BT_THREADSAFE=1>"
    INTERFACE_LINK_LIBRARIES Threads::Threads)
  set_target_properties(_ssv_bullet_collision PROPERTIES INTERFACE_LINK_LIBRARIES _ssv_bullet_linear_math)
  set_target_properties(_ssv_bullet_dynamics PROPERTIES INTERFACE_LINK_LIBRARIES _ssv_bullet_collision)
  set_target_properties(_ssv_bullet_hacd PROPERTIES INTERFACE_LINK_LIBRARIES _ssv_bullet_linear_math)
  set_target_properties(_ssv_bullet_file_loader PROPERTIES INTERFACE_LINK_LIBRARIES _ssv_bullet_linear_math)
  set_target_properties(_ssv_bullet_world_importer PROPERTIES
    INTERFACE_LINK_LIBRARIES "_ssv_bullet_file_loader;_ssv_bullet_dynamics")
  add_library(SSV::Bullet INTERFACE IMPORTED)
  set_target_properties(SSV::Bullet PROPERTIES INTERFACE_LINK_LIBRARIES _ssv_bullet_dynamics)
  add_library(SSV::BulletHACD INTERFACE IMPORTED)
  set_target_properties(SSV::BulletHACD PROPERTIES INTERFACE_LINK_LIBRARIES _ssv_bullet_hacd)
  add_library(SSV::BulletImporter INTERFACE IMPORTED)
  set_target_properties(SSV::BulletImporter PROPERTIES INTERFACE_LINK_LIBRARIES _ssv_bullet_world_importer)
endif()
message(STATUS "Bullet: ${SSV_BULLET} (${SSV_BULLET_LinearMath_LIBRARY}; thread-safe ${SSV_BULLET_THREADSAFE})")
