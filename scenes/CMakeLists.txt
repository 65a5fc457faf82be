# ssv::scenes — scene definitions (drop15, tori50, small test scenes), used by cli, viewer,
# tests and benchmarks.
file(GLOB SSV_SCENES_SOURCES CONFIGURE_DEPENDS *.cpp src/*.cpp)
if(SSV_SCENES_SOURCES AND TARGET ssv_sim)
  add_library(ssv_scenes ${SSV_SCENES_SOURCES})
  add_library(ssv::scenes ALIAS ssv_scenes)
  target_include_directories(ssv_scenes PUBLIC include)
  target_link_libraries(ssv_scenes PUBLIC ssv::approx ssv::sim ssv::io)
endif()
if(TARGET ssv_scenes)
  # drop15 finds data/meshes relative to the cwd, else in the source tree.
  target_compile_definitions(ssv_scenes PRIVATE SSV_SOURCE_DIR_FOR_SCENES="${PROJECT_SOURCE_DIR}")
endif()
