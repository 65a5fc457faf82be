# ssv::sim — SSV compound bodies and the SSV narrow phase inside Bullet (double precision).
# The only module that sees Bullet.
file(GLOB SSV_SIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(SSV_SIM_SOURCES)
  add_library(ssv_sim ${SSV_SIM_SOURCES})
  add_library(ssv::sim ALIAS ssv_sim)
  target_include_directories(ssv_sim PUBLIC include)
  target_link_libraries(ssv_sim PUBLIC ssv::geometry PkgConfig::BULLET)
endif()
