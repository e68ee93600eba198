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
option(EFSIM_BUILD_PYTHON "Build the Python module (pybind11-dev, python3-dev, python3-numpy)" ON)
option(EFSIM_MPI "Spread experiment/generate episodes over MPI ranks when MPI (libopenmpi-dev) is found" ON)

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

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# --- Dependencies: Debian 12 packages only (tools/setup installs them) --------
# The libraries' dependencies are found by cmake/efsimDependencies.cmake, which
# efsimConfig.cmake includes as well, so a consumer of the installed package
# finds exactly the same ones (Bullet in module mode, OSMesa via pkg-config).
include(${PROJECT_SOURCE_DIR}/cmake/efsimDependencies.cmake)
find_package(CLI11 REQUIRED CONFIG)  # the efsim binary only

# Usage requirements of one library folder (efsim_<dir>, exported as
# efsim::<dir>): headers are included as "<dir>/<name>.h" from the source root
# (build) or from <prefix>/include/efsim (install), and C++20 is required of
# every consumer. Each folder's CMakeLists.txt states its own dependencies.
function(efsim_library target dir)
  add_library(efsim::${dir} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${dir} POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/efsim>)
  file(GLOB headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.h)
  target_sources(${target} PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${headers})
  set_property(GLOBAL APPEND PROPERTY EFSIM_EXPORTED_TARGETS ${target})
endfunction()

# One static library per folder: efsim_planner, efsim_sim, efsim_agents,
# efsim_worlds, efsim_render. Arrows: planner and sim depend on nothing of ours;
# agents -> sim, planner; worlds -> sim, agents; render -> sim, planner.
foreach(dir planner sim agents worlds render)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(tools)
if(EFSIM_BUILD_PYTHON)
  # Debian's interpreter by default: its numpy/pytest/pybind11 are for
  # /usr/bin/python3, not for another python3 that may come first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built and tested for")
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(python)
endif()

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

# --- Install: cmake --install build --prefix P ---------------------------------
# P/bin/efsim, P/lib/libefsim_*.a, P/include/efsim/<dir>/*.h, P/share/efsim/worlds,
# P/lib/cmake/efsim/efsimConfig.cmake (+ version, targets, dependencies).
get_property(efsim_exported GLOBAL PROPERTY EFSIM_EXPORTED_TARGETS)
install(TARGETS ${efsim_exported} EXPORT efsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/efsim)
install(TARGETS efsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES worlds/t_intersection.xml worlds/table1.xml worlds/table1-four-way.xml worlds/four_way_stop.xml worlds/opendrive.typ.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/efsim/worlds)
set(EFSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/efsim)
install(EXPORT efsimTargets NAMESPACE efsim:: DESTINATION ${EFSIM_CMAKE_DIR})
configure_package_config_file(cmake/efsimConfig.cmake.in ${PROJECT_BINARY_DIR}/efsimConfig.cmake
                              INSTALL_DESTINATION ${EFSIM_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/efsimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/efsimConfig.cmake ${PROJECT_BINARY_DIR}/efsimConfigVersion.cmake
              cmake/efsimDependencies.cmake DESTINATION ${EFSIM_CMAKE_DIR})
