cmake_minimum_required(VERSION 3.25)
project(ssv_toolkit VERSION 0.1.0 LANGUAGES CXX)

# ---- Build options -------------------------------------------------------------------------
option(SSV_WERROR "Treat warnings as errors (-Wall -Wextra -Werror)" ON)
option(SSV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SSV_BUILD_BENCHMARKS "Build the Google Benchmark executable ssv_bench and ssv_option_search" ON)
option(SSV_BUILD_VIEWER "Build the GLFW/OpenGL viewer" ON)
option(SSV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SSV_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_compile_options(-Wall -Wextra)
if(SSV_WERROR)
  add_compile_options(-Werror)
endif()
if(SSV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SSV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SSV_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for the libraries under test
endif()

# ---- Dependencies (Debian 12 packages only; see examples/scripts/setup.sh) ---------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nanoflann 1.4 REQUIRED)  # k-d trees for nearest-vertex queries
find_package(CLI11 2.1 REQUIRED)      # command-line parsing of the ssv command
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)          # the one way to run work in parallel (approx, batch, sim)
find_package(assimp 5 REQUIRED)      # the Open Asset Import Library: FBX, COLLADA, .blend, 3DS, ... (io)
# Debian's libdraco (a dependency of libassimp) exports a tinygltf of its own: loaded before
# libtinygltf it would interpose tinygltf's symbols with another layout (heap corruption in the
# glTF reader). assimp is therefore linked only as a dependency of tinygltf, so libtinygltf is
# needed (and searched) first in every binary; asset_import_test and mesh_io_test read glTF files
# in a process that also imports through assimp.
set_property(TARGET TinyGLTF::TinyGLTF APPEND PROPERTY INTERFACE_LINK_LIBRARIES assimp::assimp)
find_package(PkgConfig REQUIRED)
# Bullet 3.24 in double precision: -DSSV_BULLET=source (default; thread-safe, built once from
# Debian's source package, cached outside the clone) or system (libbullet-dev). One module,
# installed with the CMake package so that its users find the same Bullet build.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cli/package)
find_package(SSVBullet MODULE REQUIRED)
# MuJoCo (Debian's libmujoco-dev): the peer of the benchmarks and the loader of the MJCF tests;
# never linked by the toolkit's libraries (the MJCF writer is plain text, approx/io).
if(SSV_BUILD_TESTS OR SSV_BUILD_BENCHMARKS)
  find_package(mujoco 2.2 REQUIRED)
  # Debian's mujocoConfig also names /usr/include/libqhull_r/ (qhull's headers, which MuJoCo's
  # public headers do not include and libmujoco-dev does not pull in): keep existing paths only.
  get_target_property(_ssv_mujoco_include mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_ssv_mujoco_existing "")
  foreach(_dir ${_ssv_mujoco_include})
    if(EXISTS "${_dir}")
      list(APPEND _ssv_mujoco_existing "${_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
                        "${_ssv_mujoco_existing}")
endif()

include(tests/ssv_add_test.cmake)

# ---- Modules ---------------------------------------------------------------------------------
add_subdirectory(approx)
add_subdirectory(sim)
add_subdirectory(scenes)
if(SSV_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
add_subdirectory(cli)
option(SSV_BUILD_PYTHON "Build the Python package ssv (pybind11; python/)" ON)
if(SSV_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cli/package/SSVInstall.cmake)  # install rules, CMake package, pkg-config files, .deb
if(SSV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SSV_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(SSV_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
