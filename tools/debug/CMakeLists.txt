# efsim_debug: per-step planner traces (JSON Lines), their explanations and
# the episode viewer page (efsim trace / efsim explain / efsim view).
file(GLOB EFSIM_DEBUG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The viewer's page sources (tools/view/) embedded as string constants at
# build time; editing one regenerates view_assets.cpp.
set(EFSIM_VIEW_DIR ${PROJECT_SOURCE_DIR}/tools/view)
set(EFSIM_VIEW_ASSETS ${EFSIM_VIEW_DIR}/viewer.html ${EFSIM_VIEW_DIR}/viewer.css ${EFSIM_VIEW_DIR}/viewer.js)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp
  COMMAND ${CMAKE_COMMAND} "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp"
          -DHTML=${EFSIM_VIEW_DIR}/viewer.html -DCSS=${EFSIM_VIEW_DIR}/viewer.css -DJS=${EFSIM_VIEW_DIR}/viewer.js
          -P ${EFSIM_VIEW_DIR}/embed.cmake
  DEPENDS ${EFSIM_VIEW_ASSETS} ${EFSIM_VIEW_DIR}/embed.cmake
  COMMENT "Embedding the viewer page (tools/view)"
  VERBATIM)

add_library(efsim_debug STATIC ${EFSIM_DEBUG_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp)
target_link_libraries(efsim_debug PUBLIC efsim_agents efsim_worlds efsim_planner nlohmann_json::nlohmann_json)
