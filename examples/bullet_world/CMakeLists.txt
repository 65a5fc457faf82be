# An SSV Toolkit consumer: only the installed CMake package (find_package), no toolkit sources.
#   cmake -S examples/bullet_world -B build-example -DCMAKE_PREFIX_PATH=<toolkit prefix>
#   cmake --build build-example && build-example/bullet_world data/meshes/bunny00.off
cmake_minimum_required(VERSION 3.25)
project(ssv_bullet_world LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(SSVToolkit CONFIG REQUIRED)
message(STATUS "SSV Toolkit ${SSVToolkit_VERSION}, .ssv.json format ${SSVToolkit_FORMAT_VERSION}, ${SSV_BULLET_DESCRIPTION}")

add_executable(bullet_world main.cpp)
target_link_libraries(bullet_world PRIVATE ssv::approx ssv::io ssv::sim_bullet)
