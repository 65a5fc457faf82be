# python/: the `ssv` Python package — the extension module ssv._ssv (pybind11 + NumPy) and the
# batched queries library it shares with the benchmarks. Built into ${CMAKE_BINARY_DIR}/python
# (the package folder: import with PYTHONPATH=build/python, or `pip install .`, docs/python.md).
find_package(TBB REQUIRED)
add_library(ssv_python_queries STATIC src/batch_queries.cpp)
add_library(ssv::python_queries ALIAS ssv_python_queries)
target_include_directories(ssv_python_queries PUBLIC include)
target_link_libraries(ssv_python_queries PUBLIC ssv::geometry PRIVATE TBB::tbb)

# Not in the sanitizer / fuzzer builds: Debian's python3 cannot load an ASan-instrumented module
# (the Release build's ctest runs the Python tests).
if(SSV_SANITIZE OR SSV_BUILD_FUZZERS)
  message(STATUS "ssv Python module: not built with SSV_SANITIZE / SSV_BUILD_FUZZERS")
  return()
endif()
# Debian's python3 (never a pyenv build on PATH), its pybind11 and NumPy.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python_FOUND OR NOT TARGET ssv_scenes)
  message(STATUS "ssv Python module: not built (needs pybind11-dev, python3-dev and ssv::scenes)")
  return()
endif()

set(SSV_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "importable folder of the package")
set(SSV_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the python3 the module is for")
pybind11_add_module(ssv_python_module MODULE src/module.cpp src/glue.cpp
                    src/approximation_bindings.cpp src/approximation_class.cpp
                    src/query_bindings.cpp src/simulate_bindings.cpp)
set_target_properties(ssv_python_module PROPERTIES OUTPUT_NAME _ssv
                      LIBRARY_OUTPUT_DIRECTORY ${SSV_PYTHON_DIR}/ssv)
target_link_libraries(ssv_python_module PRIVATE ssv::python_queries ssv::scenes ssv::approx
                      ssv::io ssv::sim)
# The pure-Python part of the package beside the module (copied on every build).
file(GLOB SSV_PYTHON_FILES CONFIGURE_DEPENDS ssv/*.py ssv/*.pyi ssv/py.typed)
add_custom_target(ssv_python ALL
                  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${SSV_PYTHON_FILES} ${SSV_PYTHON_DIR}/ssv/
                  DEPENDS ssv_python_module
                  COMMENT "ssv Python package in ${SSV_PYTHON_DIR}")
