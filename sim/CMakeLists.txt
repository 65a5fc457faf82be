# ssv::sim — SSV compound bodies and the SSV narrow phase inside Bullet (double precision).
# The only module that sees Bullet.
file(GLOB SSV_SIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(SSV_SIM_SOURCES)
  add_library(ssv_sim ${SSV_SIM_SOURCES})
  add_library(ssv::sim ALIAS ssv_sim)
  target_include_directories(ssv_sim PUBLIC include)
  target_link_libraries(ssv_sim PUBLIC ssv::geometry PkgConfig::BULLET)
  # The parallel narrow phase (SSVCollisionDispatcher).
  find_package(TBB REQUIRED)
  target_link_libraries(ssv_sim PRIVATE TBB::tbb)
endif()
if(TARGET ssv_sim)
  # HACD convex decomposition (Bullet extras, libbullet-extras-dev) for the `hull` baseline.
  target_link_libraries(ssv_sim PRIVATE SSVBullet::HACD)
endif()
if(TARGET ssv_sim AND SSV_SANITIZE)
  # btDefaultSerializer::allocate (LinearMath/btSerializer.h, inlined here) hands out chunk
  # headers at 4-byte offsets: UBSan's alignment check fires inside Bullet's own header code.
  set_source_files_properties(src/bullet_export.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
