# ssv::scenes — scene definitions (built-in scenes and scene files) realized into sim::World
# bodies; used by cli, tests and benchmarks. Its headers show sim's World façade and io's types
# (no Bullet); the approximation pipeline is an implementation detail.
file(GLOB SSV_SCENES_SOURCES CONFIGURE_DEPENDS *.cpp src/*.cpp)
if(SSV_SCENES_SOURCES AND TARGET ssv_sim)
  add_library(ssv_scenes ${SSV_SCENES_SOURCES})
  add_library(ssv::scenes ALIAS ssv_scenes)
  target_include_directories(ssv_scenes PUBLIC include)
  target_link_libraries(ssv_scenes PUBLIC ssv::geometry ssv::sim ssv::io PRIVATE ssv::approx)
endif()
if(TARGET ssv_scenes)
  # drop15 finds data/meshes relative to the cwd, else in the source tree.
  target_compile_definitions(ssv_scenes PRIVATE SSV_SOURCE_DIR_FOR_SCENES="${PROJECT_SOURCE_DIR}")
endif()
