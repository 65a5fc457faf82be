# The `ssv` command: a thin front end over the libraries.
file(GLOB SSV_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(ssv ${SSV_CLI_SOURCES})
target_link_libraries(ssv PRIVATE ssv::approx ssv::io CLI11::CLI11 Threads::Threads)
if(TARGET ssv_scenes)
  target_link_libraries(ssv PRIVATE ssv::scenes)
  target_compile_definitions(ssv PRIVATE SSV_HAVE_SCENES=1)
endif()
