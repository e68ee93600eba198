add_subdirectory(experiment)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/debug/CMakeLists.txt)
  add_subdirectory(debug)  # efsim_debug: per-step planner traces and explanations
endif()

# The efsim command line: main.cpp builds the CLI11 app, each cmd_*.cpp
# registers one group of subcommands (kept thin: parse, call libraries, print).
file(GLOB EFSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/efsim/*.cpp)
add_executable(efsim ${EFSIM_CLI_SOURCES})
target_link_libraries(efsim PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
# The data folder relative to the installed binary (not the configure-time
# prefix), so an installed tree finds its worlds wherever it was installed.
file(RELATIVE_PATH EFSIM_DATA_DIR_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/efsim/worlds)
target_compile_definitions(efsim PRIVATE EFSIM_VERSION="${PROJECT_VERSION}" EFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EFSIM_DATA_DIR_FROM_BIN="${EFSIM_DATA_DIR_FROM_BIN}")
foreach(lib efsim_planner efsim_sim efsim_agents efsim_worlds efsim_render efsim_experiment efsim_debug)
  if(TARGET ${lib})
    target_link_libraries(efsim PRIVATE ${lib})
  endif()
endforeach()
set_target_properties(efsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(EFSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
  # One Google Benchmark program per bench/*.cpp file: bench_<name>.
  file(GLOB EFSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${EFSIM_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE benchmark::benchmark)
    foreach(lib efsim_planner efsim_sim efsim_agents efsim_worlds efsim_render efsim_experiment efsim_debug)
      if(TARGET ${lib})
        target_link_libraries(${name} PRIVATE ${lib})
      endif()
    endforeach()
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  endforeach()
endif()

# worlds/README.md's parameter tables, generated from the settings tables
# (issue 11 item 7); tests/worlds/params_doc_test.cpp fails when they are stale.
add_executable(efsim_world_params_doc ${CMAKE_CURRENT_SOURCE_DIR}/doc/world_params_doc.cpp)
target_link_libraries(efsim_world_params_doc PRIVATE efsim_worlds efsim_planner)
add_custom_target(world_params_doc COMMAND efsim_world_params_doc ${PROJECT_SOURCE_DIR}/worlds/README.md
                  COMMENT "worlds/README.md: parameter tables from agents/scenario_params.h")
