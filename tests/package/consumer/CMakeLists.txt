# A project outside efsim's tree, built against an installed efsim
# (tests/package/install_test.sh): find_package + one exported target.
cmake_minimum_required(VERSION 3.25)
project(efsim_consumer LANGUAGES CXX)
find_package(efsim 0.1 REQUIRED)
add_executable(app app.cpp)
target_link_libraries(app PRIVATE efsim::worlds efsim::agents)
target_compile_definitions(app PRIVATE EFSIM_WORLDS_DIR="${EFSIM_WORLDS_DIR}")
