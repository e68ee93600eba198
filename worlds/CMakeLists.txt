# efsim_worlds: world files (*.xml) and the loader that turns one into an
# agents::Scenario. Depends on sim and agents (and tinyxml2).
file(GLOB EFSIM_WORLDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(efsim_worlds STATIC ${EFSIM_WORLDS_SOURCES})
efsim_library(efsim_worlds worlds)
target_link_libraries(efsim_worlds PUBLIC efsim_sim efsim_agents PRIVATE tinyxml2::tinyxml2)
