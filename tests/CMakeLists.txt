# One GoogleTest executable per *_test.cpp; tests mirror sources (tests/geometry/... etc.).
find_package(GTest REQUIRED)
include(GoogleTest)
include(header_check.cmake)

macro(ssv_add_tests_in dir)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(_t ${_tests})
    ssv_add_test(${_t} LIBS ${ARGN} LABELS ${dir})
  endforeach()
endmacro()

ssv_add_tests_in(geometry ssv::geometry)
ssv_add_tests_in(io ssv::io)
# The MJCF export test loads the models with MuJoCo's own parser (benchmarks/mujoco_peer.h).
target_link_libraries(mjcf_export_test PRIVATE mujoco::mujoco)
target_include_directories(mjcf_export_test PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
# The importer test checks the child-process wire format and the file rule (internal headers).
target_include_directories(asset_import_test PRIVATE ${PROJECT_SOURCE_DIR}/approx/io/src)
# The approx tests over the CGAL meshes read them with io's readers.
ssv_add_tests_in(approx ssv::approx ssv::io)
if(TARGET ssv_sim)
  ssv_add_tests_in(sim ssv::sim_bullet ssv::io)
  # The dispatcher test reaches the world's internal solver (sim/src) for its row-order switch.
  target_include_directories(ssv_collision_dispatcher_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
  # The .bullet export test loads the file back with Bullet's own importer (Bullet extras).
  if(TARGET bullet_export_test)
    target_link_libraries(bullet_export_test PRIVATE SSV::BulletImporter)
  endif()
endif()
if(TARGET ssv_scenes)
  ssv_add_tests_in(scenes ssv::scenes)
  target_link_libraries(scene_export_test PRIVATE mujoco::mujoco)
  target_include_directories(scene_export_test PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
endif()
# ssv_tests_sim_scenes: only the sim and scenes tests (the smaller suite CI runs against
# -DSSV_BULLET=system; tests/scripts/test.sh).
get_property(_ssv_sim_tests GLOBAL PROPERTY SSV_TESTS_sim)
get_property(_ssv_scenes_tests GLOBAL PROPERTY SSV_TESTS_scenes)
add_custom_target(ssv_tests_sim_scenes DEPENDS ${_ssv_sim_tests} ${_ssv_scenes_tests})
# Command-line tests run the built `ssv` executable (path in SSV_EXE).
file(GLOB _cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
foreach(_t ${_cli_tests})
  ssv_add_test(${_t} LIBS ssv::approx ssv::io nlohmann_json::nlohmann_json LABELS cli)
  get_filename_component(_n ${_t} NAME_WE)
  add_dependencies(${_n} ssv)
  target_compile_definitions(${_n} PRIVATE SSV_EXE="$<TARGET_FILE:ssv>")
endforeach()
# The tori50 hash it holds depends on the Bullet build (SSV_BULLET); `ssv --version` names it.
target_compile_definitions(determinism_test PRIVATE SSV_BULLET_THREADSAFE=$<BOOL:${SSV_BULLET_THREADSAFE}>)
target_compile_definitions(version_command_test PRIVATE SSV_BULLET_DESCRIPTION="${SSV_BULLET_DESCRIPTION}")
target_link_libraries(mjcf_command_test PRIVATE mujoco::mujoco)
target_include_directories(mjcf_command_test PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
# Viewer tests (tests/viewer/*_test.cpp): link the viewer library, run under `xvfb-run -a` so the
# hidden GLFW window gets a display (Mesa llvmpipe); they also run the built `ssv` (SSV_EXE).
if(TARGET ssv_viewer)
  pkg_check_modules(SSV_TEST_STB REQUIRED IMPORTED_TARGET stb)
  find_program(SSV_XVFB_RUN xvfb-run)
  file(GLOB _viewer_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*_test.cpp)
  foreach(_t ${_viewer_tests})
    get_filename_component(_n ${_t} NAME_WE)
    add_executable(${_n} ${_t})
    target_include_directories(${_n} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
    target_link_libraries(${_n} PRIVATE ssv_viewer ssv::approx ssv::io TinyGLTF::TinyGLTF
                          PkgConfig::SSV_TEST_STB GTest::gtest GTest::gtest_main Threads::Threads)
    target_compile_definitions(${_n} PRIVATE SSV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               SSV_BINARY_DIR="${PROJECT_BINARY_DIR}" SSV_EXE="$<TARGET_FILE:ssv>")
    add_dependencies(${_n} ssv)
    if(SSV_XVFB_RUN)
      add_test(NAME ${_n} COMMAND ${SSV_XVFB_RUN} -a $<TARGET_FILE:${_n}>
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    else()
      add_test(NAME ${_n} COMMAND ${_n} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    endif()
    set_tests_properties(${_n} PROPERTIES LABELS viewer TIMEOUT 300)
    if(SSV_SANITIZE)
      # Mesa's GL driver (dlopen'ed, unloaded at exit, so LSan sees "<unknown module>" frames
      # that no suppression can name) leaks a few bytes per context: leak checks off for the
      # windowed tests only; ASan and UBSan errors still abort them.
      set_tests_properties(${_n} PROPERTIES ENVIRONMENT
        "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1")
    endif()
  endforeach()
endif()

# The README's Quick start commands (runs examples/scripts/demo.sh against this build).
add_test(NAME readme_quickstart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(readme_quickstart PROPERTIES LABELS cli TIMEOUT 1200 RUN_SERIAL TRUE)

# README.md and docs/ (tests/cli/docs_test.py, no build needed): every relative link and image
# resolves, README.md stays within 15,000 characters, the Quick start holds exactly the two
# commands and .ci/run calls the test one.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_links
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_links PROPERTIES LABELS cli TIMEOUT 60)
endif()

# The layering (tests/layering/layering_test.py, no build needed): every ssv/, Bullet, OpenGL,
# GLFW, ImGui and MuJoCo include is an arrow the layers block of docs/design.md allows; the
# self-test proves on synthetic trees that forbidden arrows are found.
if(Python3_Interpreter_FOUND)
  add_test(NAME layering
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/layering_test.py
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME layering_self_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/layering_test.py
                   --self-test)
  set_tests_properties(layering layering_self_test PROPERTIES LABELS layering TIMEOUT 60)
endif()

# tests/scripts/stack_check.py (the tori50 guard for fit changes): one re-jittered copy, ssv only,
# a short run; it exits 0 only when every stack stands and the fitted ring was found.
if(Python3_Interpreter_FOUND)
  add_test(NAME stack_check_script
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/scripts/stack_check.py
                   --ssv $<TARGET_FILE:ssv> --seeds 1 --collision ssv --seconds 0.5)
  set_tests_properties(stack_check_script PROPERTIES LABELS cli TIMEOUT 300)
endif()

# The Python package (python/, tests/python/*.py with Debian's pytest) and its examples
# (examples/python/), against this build: PYTHONPATH=<build>/python, SSV_EXE = the CLI.
if(TARGET ssv_python)
  set(_ssv_py_env "PYTHONPATH=${SSV_PYTHON_DIR}" "SSV_EXE=$<TARGET_FILE:ssv>")
  add_test(NAME python_tests
           COMMAND ${SSV_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT "${_ssv_py_env}")
  foreach(_ex approximate_and_plot planner_distance)
    add_test(NAME python_example_${_ex}
             COMMAND ${SSV_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${_ex}.py
                     --out ${PROJECT_BINARY_DIR}/examples_python
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_example_${_ex} PROPERTIES LABELS python TIMEOUT 300
                         ENVIRONMENT "${_ssv_py_env}")
  endforeach()
endif()
