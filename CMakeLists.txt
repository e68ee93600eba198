cmake_minimum_required(VERSION 3.25)
project(efsim VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Headless driving simulator and MODIA planner reproducing the Experience Filter paper")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(EFSIM_WERROR "Treat warnings as errors" ON)
option(EFSIM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(EFSIM_BUILD_TESTS "Build the doctest suites" ON)
option(EFSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra)
# GCC 12's -Wrestrict misfires inside libstdc++ on std::string concatenation
# (GCC bug 105329); it reports no real defect in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(EFSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(EFSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Dependencies: Debian 12 packages only (tools/setup installs them) --------
# Bullet in module mode: Debian's BulletConfig.cmake has broken include paths.
find_package(Bullet REQUIRED MODULE)
add_library(efsim_bullet INTERFACE)
target_include_directories(efsim_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(efsim_bullet INTERFACE ${BULLET_LIBRARIES})
find_package(Eigen3 REQUIRED CONFIG)
find_package(tinyxml2 REQUIRED CONFIG)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
# OSMesa only: linking libGL beside it makes glGetString return NULL.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Every target includes from the project root: #include "planner/qmdp.h".
include_directories(${PROJECT_SOURCE_DIR})

# One static library per folder: efsim_planner, efsim_sim, efsim_agents,
# efsim_worlds, efsim_render. Arrows: planner and sim depend on nothing of ours;
# agents -> sim, planner; worlds -> sim, agents; render -> sim, planner.
foreach(dir planner sim agents worlds render)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(tools)

# libFuzzer targets for every reader (issue 10): a self-contained block, see
# tests/fuzz/CMakeLists.txt. Off by default; needs clang-14 in its own build folder.
option(EFSIM_FUZZ "Build the libFuzzer targets in tests/fuzz (configure with clang++-14)" OFF)
if(EFSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(EFSIM_BUILD_TESTS)
  find_package(doctest REQUIRED CONFIG)
  enable_testing()
  add_subdirectory(tests)
endif()

install(TARGETS efsim RUNTIME DESTINATION bin)
install(FILES worlds/t_intersection.xml worlds/table1.xml DESTINATION share/efsim/worlds OPTIONAL)
