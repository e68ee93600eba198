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
# MPI (Debian libopenmpi-dev): `mpirun -np N efsim experiment|generate` spreads
# each stage's episodes over the ranks (mpi_pool.h). Optional: without it the
# binary is the same minus that, and refuses to run under a launcher with N > 1.
if(EFSIM_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    target_link_libraries(efsim_experiment PUBLIC MPI::MPI_C)
    target_compile_definitions(efsim_experiment PRIVATE EFSIM_HAVE_MPI=1)
    set_property(GLOBAL PROPERTY EFSIM_HAVE_MPI ON)  # tests/CMakeLists.txt: the MPI test runs
    message(STATUS "efsim: MPI found (${MPI_C_LIBRARIES}): mpirun -np N efsim experiment|generate")
  else()
    message(STATUS "efsim: MPI not found: no multi-process runs (install libopenmpi-dev)")
  endif()
endif()
