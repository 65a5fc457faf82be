# ssv::geometry — SSV types, closest points, distance, pair collide functions, mass properties.
# Depends on Eigen only.
file(GLOB SSV_GEOMETRY_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(ssv_geometry ${SSV_GEOMETRY_SOURCES})
add_library(ssv::geometry ALIAS ssv_geometry)
target_include_directories(ssv_geometry PUBLIC include)
target_link_libraries(ssv_geometry PUBLIC Eigen3::Eigen)
