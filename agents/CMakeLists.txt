# efsim_agents: who drives (rival driver model, traffic, ego) and what the ego
# perceives, plus the closed-loop episode runner. Depends on sim and planner.
file(GLOB EFSIM_AGENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(efsim_agents STATIC ${EFSIM_AGENTS_SOURCES})
efsim_library(efsim_agents agents)
target_link_libraries(efsim_agents PUBLIC efsim_sim efsim_planner PRIVATE nlohmann_json::nlohmann_json)
