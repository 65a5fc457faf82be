# approx/: the geometry core (Eigen only), file I/O, and the approximation pipeline.
add_subdirectory(geometry)
add_subdirectory(io)

file(GLOB SSV_APPROX_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(SSV_APPROX_SOURCES)
  add_library(ssv_approx ${SSV_APPROX_SOURCES})
  target_link_libraries(ssv_approx PUBLIC ssv::geometry ssv::io PRIVATE TBB::tbb nanoflann::nanoflann)
  target_include_directories(ssv_approx PUBLIC include)
else()
  add_library(ssv_approx INTERFACE)
  target_link_libraries(ssv_approx INTERFACE ssv::geometry ssv::io)
endif()
add_library(ssv::approx ALIAS ssv_approx)
