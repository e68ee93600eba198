# efsim_debug: per-step planner traces (JSON Lines) and their explanations
# (efsim trace / efsim explain).
file(GLOB EFSIM_DEBUG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(efsim_debug STATIC ${EFSIM_DEBUG_SOURCES})
target_link_libraries(efsim_debug PUBLIC efsim_agents efsim_worlds efsim_planner nlohmann_json::nlohmann_json)
