# Every public header compiles on its own: one generated translation unit per header under
# */include/ssv/**, compiled (never linked) as an OBJECT library that links only the header's
# own target, so a header that relies on an include it does not make, or on a dependency its
# target does not carry, breaks the test build.
#
# ssv_add_header_check(<name> <include dir> <target> [GLOB <pattern relative to include dir>])
function(ssv_add_header_check name include_dir target)
  cmake_parse_arguments(ARG "" "GLOB" "" ${ARGN})
  if(NOT ARG_GLOB)
    set(ARG_GLOB "ssv/*/*.h")
  endif()
  file(GLOB _headers CONFIGURE_DEPENDS RELATIVE ${include_dir} ${include_dir}/${ARG_GLOB})
  set(_sources "")
  foreach(_h ${_headers})
    string(MAKE_C_IDENTIFIER ${_h} _id)
    set(_cpp ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}/${_id}.cpp)
    # Included twice: the second include checks the include guard.
    file(CONFIGURE OUTPUT ${_cpp} CONTENT "#include \"${_h}\"\n#include \"${_h}\"\n" @ONLY)
    list(APPEND _sources ${_cpp})
  endforeach()
  if(_sources)
    add_library(header_check_${name} OBJECT ${_sources})
    target_link_libraries(header_check_${name} PRIVATE ${target})
  endif()
endfunction()

ssv_add_header_check(geometry ${PROJECT_SOURCE_DIR}/approx/geometry/include ssv::geometry)
ssv_add_header_check(io ${PROJECT_SOURCE_DIR}/approx/io/include ssv::io)
ssv_add_header_check(approx ${PROJECT_SOURCE_DIR}/approx/include ssv::approx)
if(TARGET ssv_sim)
  # sim's façade headers compile without Bullet's include paths (ssv::sim links Bullet
  # privately); the adapters under ssv/sim/bullet/ get them through ssv::sim_bullet.
  ssv_add_header_check(sim ${PROJECT_SOURCE_DIR}/sim/include ssv::sim)
  ssv_add_header_check(sim_bullet ${PROJECT_SOURCE_DIR}/sim/include ssv::sim_bullet
                       GLOB "ssv/sim/bullet/*.h")
endif()
if(TARGET ssv_scenes)
  ssv_add_header_check(scenes ${PROJECT_SOURCE_DIR}/scenes/include ssv::scenes)
endif()
if(TARGET ssv_viewer)
  ssv_add_header_check(viewer ${PROJECT_SOURCE_DIR}/viewer/include ssv_viewer)
endif()
