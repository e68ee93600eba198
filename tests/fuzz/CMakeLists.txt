# libFuzzer targets, one per reader (issue 10). Built only with -DEFSIM_FUZZ=ON
# in a separate build folder configured with clang-14 (Debian's libFuzzer is
# libclang-rt-14-dev):
#   cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
#         -DEFSIM_FUZZ=ON -DEFSIM_WERROR=OFF -DEFSIM_BUILD_TESTS=OFF -DEFSIM_BUILD_BENCH=OFF
# (-Werror stays the GCC build's gate: clang-14 warns about code of other folders,
# e.g. an unused private field, which must not stop the fuzz step)
#   cmake --build build-fuzz -j2 --target fuzz_all
#   sh tests/fuzz/run build-fuzz 60       # each target for 60 s on its seed corpus
# The readers are compiled here from their sources into fuzz-only static
# libraries with coverage + ASan + UBSan, so a fuzz build compiles only what
# the readers need (no renderer, no CLI) and does not depend on how the main
# targets are defined.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "EFSIM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
# -gline-tables-only: file:line in the sanitizers' stack traces is all a
# report needs, and full debug info of the nlohmann/tinyxml2 templates was a
# large part of the fuzz step's compile time (.ci/run's budget).
set(EFSIM_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -gline-tables-only -O1)
set(root ${PROJECT_SOURCE_DIR})

function(efsim_fuzz_lib name)
  add_library(${name} STATIC ${ARGN})
  target_compile_options(${name} PRIVATE ${EFSIM_FUZZ_FLAGS})
  target_include_directories(${name} PUBLIC ${root})  # "planner/pomdp.h", as in the tree
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_link_libraries(${name} PUBLIC nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
endfunction()
# Every planner source but those the readers never reach (checked with nm: the
# Experience Filter, kernel fitting (OpenMP), the .alpha writer, the simulator,
# the prior rescaling and the history-belief replay), so the fuzz step does not
# compile them; a new solver file is picked up by itself (the world reader
# checks <modia solver> against the solver registry, which names every solver).
file(GLOB fuzz_planner_srcs CONFIGURE_DEPENDS ${root}/planner/*.cpp)
foreach(f alpha_file experience_filter history_beliefs kernel_fit prior_rescale simulate)
  list(REMOVE_ITEM fuzz_planner_srcs ${root}/planner/${f}.cpp)
endforeach()
efsim_fuzz_lib(fuzz_planner ${fuzz_planner_srcs})
# The world reader: the scenario, its route conflict areas (computed when a
# world is loaded), every driver model (the reader checks <behavior model>;
# agents/driver_*.cpp, so a new model is picked up by itself) and the
# geometry. The experiment-config reader loads the world it names.
file(GLOB fuzz_driver_srcs CONFIGURE_DEPENDS ${root}/agents/driver_*.cpp)
efsim_fuzz_lib(fuzz_world ${root}/worlds/world_file.cpp ${root}/worlds/world_sanity.cpp ${root}/agents/scenario.cpp
               ${root}/agents/route_conflicts.cpp ${fuzz_driver_srcs} ${root}/sim/geometry.cpp)
target_link_libraries(fuzz_world PUBLIC fuzz_planner efsim::bullet)

# fuzz_NAME from NAME.cpp, linked with the listed libraries / extra sources.
set(EFSIM_FUZZ_TARGETS "")
function(efsim_fuzz name)
  cmake_parse_arguments(F "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp ${F_SOURCES})
  target_compile_options(fuzz_${name} PRIVATE ${EFSIM_FUZZ_FLAGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(fuzz_${name} PRIVATE ${root})
  target_compile_features(fuzz_${name} PRIVATE cxx_std_20)
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set(EFSIM_FUZZ_TARGETS ${EFSIM_FUZZ_TARGETS} fuzz_${name} PARENT_SCOPE)
endfunction()

efsim_fuzz(pomdp LIBS fuzz_planner)
efsim_fuzz(model_json LIBS fuzz_planner)
efsim_fuzz(params_json LIBS fuzz_planner)
efsim_fuzz(hist LIBS fuzz_planner)
efsim_fuzz(world_xml LIBS fuzz_world)
efsim_fuzz(experiment_config LIBS fuzz_world SOURCES ${root}/tools/experiment/config.cpp)
efsim_fuzz(trace_jsonl LIBS fuzz_planner efsim::bullet SOURCES ${root}/tools/debug/trace.cpp)
efsim_fuzz(trace_csv LIBS fuzz_planner PNG::PNG Freetype::Freetype PkgConfig::CAIRO
           SOURCES ${root}/render/episode_plots.cpp ${root}/render/svg_plot.cpp
           ${root}/render/image.cpp ${root}/render/text.cpp)
add_custom_target(fuzz_all DEPENDS ${EFSIM_FUZZ_TARGETS})
