# approx/: the geometry core (Eigen only), the approximation pipeline, and file I/O (which converts
# the pipeline's types to and from files).
add_subdirectory(geometry)

file(GLOB SSV_APPROX_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(ssv_approx ${SSV_APPROX_SOURCES})
target_link_libraries(ssv_approx PUBLIC ssv::geometry PRIVATE TBB::tbb nanoflann::nanoflann)
target_include_directories(ssv_approx PUBLIC include)
add_library(ssv::approx ALIAS ssv_approx)

add_subdirectory(io)
