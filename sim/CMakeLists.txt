# ssv::sim — SSV compound bodies and the SSV narrow phase inside Bullet (double precision).
# The only module that sees Bullet.
file(GLOB SSV_SIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(SSV_SIM_SOURCES)
  add_library(ssv_sim ${SSV_SIM_SOURCES})
  add_library(ssv::sim ALIAS ssv_sim)
  target_include_directories(ssv_sim PUBLIC include)
  target_link_libraries(ssv_sim PUBLIC ssv::geometry PkgConfig::BULLET)
endif()
if(TARGET ssv_sim)
  # HACD convex decomposition (Bullet extras, libbullet-extras-dev) for the `hull` baseline.
  find_library(SSV_HACD_LIBRARY NAMES HACD-float64 REQUIRED)
  target_link_libraries(ssv_sim PRIVATE ${SSV_HACD_LIBRARY})
endif()
