# ssv::io — mesh readers (OFF/OBJ/STL/PLY/glTF), mesh validation, the .ssv.json, edit-script,
# glTF and MJCF files. Converts ssv::approx's types to and from files; depends on ssv::approx,
# ssv::geometry, tinygltf, nlohmann-json and (privately) the Open Asset Import Library.
file(GLOB SSV_IO_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(ssv_io ${SSV_IO_SOURCES})
add_library(ssv::io ALIAS ssv_io)
target_include_directories(ssv_io PUBLIC include)
target_link_libraries(ssv_io PUBLIC ssv::approx ssv::geometry nlohmann_json::nlohmann_json PRIVATE TinyGLTF::TinyGLTF)  # and assimp, after it (top CMakeLists.txt)
if(SSV_BUILD_FUZZERS)
  # The weld and the mesh analysis (topology sorts, union-find, volumes) parse nothing: libFuzzer's
  # comparison tracing there took over half of a reader fuzzer's time and guides no mutation. Their
  # edges stay instrumented, so coverage still sees every branch.
  set_source_files_properties(src/mesh_io.cpp src/mesh_validate.cpp
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
endif()
