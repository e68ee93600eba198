# efsim_sim: the physical world (geometry, kinematic bicycle, Bullet collision
# world, raycaster). Depends on nothing else of ours; Bullet types stay in .cpp.
file(GLOB EFSIM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(efsim_sim STATIC ${EFSIM_SIM_SOURCES})
efsim_library(efsim_sim sim)
target_link_libraries(efsim_sim PRIVATE efsim::bullet)
