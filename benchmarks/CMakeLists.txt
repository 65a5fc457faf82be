# ssv_bench: Google Benchmark executable (run with --benchmark_format=json).
find_package(benchmark REQUIRED)
file(GLOB SSV_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
if(SSV_BENCH_SOURCES)
  add_executable(ssv_bench ${SSV_BENCH_SOURCES})
  target_link_libraries(ssv_bench PRIVATE ssv::approx ssv::io benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(ssv_bench PRIVATE SSV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # collide_bench.cpp and bullet_bench.cpp compare against Bullet directly (benchmarks may see
  # Bullet); bullet_bench.cpp also uses sim's Bullet adapters (ssv::sim_bullet).
  target_link_libraries(ssv_bench PRIVATE SSV::Bullet)
  # scene_bench.cpp steps the exported scenes in MuJoCo (the peer; mujoco_peer.h).
  target_link_libraries(ssv_bench PRIVATE mujoco::mujoco)
  if(TARGET ssv_sim)
    target_link_libraries(ssv_bench PRIVATE ssv::sim_bullet)
    target_compile_definitions(ssv_bench PRIVATE SSV_HAVE_SIM=1)
  endif()
  if(TARGET ssv_scenes)
    target_link_libraries(ssv_bench PRIVATE ssv::scenes)
  endif()
  # batch_distance_bench.cpp: the batched queries of the Python module (python/).
  if(TARGET ssv_python_queries)
    target_link_libraries(ssv_bench PRIVATE ssv::python_queries)
  else()
    set_source_files_properties(batch_distance_bench.cpp PROPERTIES HEADER_FILE_ONLY ON)
  endif()
endif()

# ssv_option_search: seeded random search over the medial pipeline's options on one mesh
# (which ε/diag–IoU pairs the method reaches; docs/results.md).
add_executable(ssv_option_search tools/option_search.cpp)
target_link_libraries(ssv_option_search PRIVATE ssv::approx ssv::io CLI11::CLI11)
if(SSV_BUILD_TESTS)
  add_test(NAME option_search_test
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/benchmarks/option_search_test.sh
                   $<TARGET_FILE:ssv_option_search> ${PROJECT_SOURCE_DIR})
  set_tests_properties(option_search_test PROPERTIES LABELS benchmarks SKIP_RETURN_CODE 77
                       TIMEOUT 300)
endif()

# ssv_mujoco_run: steps an exported MJCF in MuJoCo and prints ssv simulate's metrics (the
# MuJoCo rows of benchmarks/scripts/bench_report.py).
add_executable(ssv_mujoco_run tools/mujoco_run.cpp)
target_include_directories(ssv_mujoco_run PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ssv_mujoco_run PRIVATE mujoco::mujoco CLI11::CLI11 nlohmann_json::nlohmann_json)
