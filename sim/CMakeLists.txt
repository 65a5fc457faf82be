# ssv::sim — SSV compound bodies and the SSV narrow phase inside Bullet (double precision).
# The only module that sees Bullet. Its public headers come in two kinds:
#  * include/ssv/sim/*.h — the World façade and plain types (no Bullet header): link ssv::sim;
#  * include/ssv/sim/bullet/*.h — the adapters that plug SSVs into a user's own Bullet world
#    (shape, collision algorithm, dispatcher, conversions, baselines, .bullet export): link
#    ssv::sim_bullet, which adds Bullet's include paths and BT_USE_DOUBLE_PRECISION.
file(GLOB SSV_SIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(SSV_SIM_SOURCES)
  add_library(ssv_sim ${SSV_SIM_SOURCES})
  add_library(ssv::sim ALIAS ssv_sim)
  target_include_directories(ssv_sim PUBLIC include)
  target_link_libraries(ssv_sim PUBLIC ssv::geometry PRIVATE SSV::Bullet)
  add_library(ssv_sim_bullet INTERFACE)
  add_library(ssv::sim_bullet ALIAS ssv_sim_bullet)
  target_link_libraries(ssv_sim_bullet INTERFACE ssv_sim SSV::Bullet)
  # The parallel narrow phase (SSVCollisionDispatcher).
  target_link_libraries(ssv_sim PRIVATE TBB::tbb)
endif()
if(TARGET ssv_sim)
  # HACD convex decomposition (Bullet extras) for the `hull` baseline.
  target_link_libraries(ssv_sim PRIVATE SSV::BulletHACD)
endif()
if(TARGET ssv_sim AND SSV_SANITIZE)
  # btDefaultSerializer::allocate (LinearMath/btSerializer.h, inlined here) hands out chunk
  # headers at 4-byte offsets: UBSan's alignment check fires inside Bullet's own header code.
  set_source_files_properties(src/file_export.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
