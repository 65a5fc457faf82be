# The viewer: the only module that sees GLFW, OpenGL and Dear ImGui.
file(GLOB SSV_VIEWER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(SSV_VIEWER_SOURCES)
  find_package(glfw3 3.3 REQUIRED)
  find_package(OpenGL REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  add_library(ssv_viewer ${SSV_VIEWER_SOURCES})
  target_include_directories(ssv_viewer PUBLIC include)
  # tinygltf: the replay .glb loader. Dear ImGui's GLFW backend calls X11-free GLFW only.
  target_link_libraries(ssv_viewer PUBLIC ssv::approx ssv::io
                        PRIVATE glfw OpenGL::GL PkgConfig::IMGUI PkgConfig::STB TinyGLTF::TinyGLTF
                                ${CMAKE_DL_LIBS})
endif()
