# efsim_experiment: the paper's protocol (Table I) and beyond, orchestrating
# the other libraries: training episodes, learning, the Experience Filter and
# its baselines, evaluation, statistics and the result files.
file(GLOB EFSIM_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(efsim_experiment STATIC ${EFSIM_EXPERIMENT_SOURCES})
target_link_libraries(efsim_experiment PUBLIC nlohmann_json::nlohmann_json tinyxml2::tinyxml2 OpenMP::OpenMP_CXX)
foreach(lib efsim_planner efsim_sim efsim_agents efsim_worlds efsim_render)
  if(TARGET ${lib})
    target_link_libraries(efsim_experiment PUBLIC ${lib})
  endif()
endforeach()
target_compile_definitions(efsim_experiment PRIVATE EFSIM_VERSION="${PROJECT_VERSION}")
