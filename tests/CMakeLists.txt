# One doctest executable per library folder (tests/<folder>/*.cpp -> test_<folder>),
# each registered with CTest. Tests that need ../shared (the spec's example
# files) live in tests/shared/ and exit 77 (reported as skipped) when it is absent.
include(doctest)
set(EFSIM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The spec's shared folder (optional)")
foreach(dir planner sim agents worlds render experiment debug cli shared)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  if(dir STREQUAL "shared")
    add_executable(test_${dir} ${srcs})   # has its own main: exit 77 without ../shared
  else()
    add_executable(test_${dir} ${srcs} ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp)
  endif()
  target_link_libraries(test_${dir} PRIVATE doctest::doctest nlohmann_json::nlohmann_json)
  # Each suite links only its own library (and what that pulls in), so a
  # half-edited folder elsewhere does not stop it building.
  if(dir STREQUAL "cli")
    set(libs efsim_planner efsim_sim efsim_agents efsim_worlds efsim_render efsim_experiment efsim_debug)
  elseif(dir STREQUAL "shared")
    set(libs efsim_planner)
  else()
    set(libs efsim_${dir})
  endif()
  foreach(lib ${libs})
    if(TARGET ${lib})
      target_link_libraries(test_${dir} PRIVATE ${lib})
    endif()
  endforeach()
  target_compile_definitions(test_${dir} PRIVATE
    EFSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    EFSIM_SHARED_DIR="${EFSIM_SHARED_DIR}"
    EFSIM_BINARY="$<TARGET_FILE:efsim>")
  if(dir STREQUAL "cli")
    add_dependencies(test_${dir} efsim)  # the CLI suite runs the binary
  endif()
  if(dir STREQUAL "shared")
    add_test(NAME shared COMMAND test_shared)
    set_tests_properties(shared PROPERTIES SKIP_RETURN_CODE 77)
  else()
    doctest_discover_tests(test_${dir} TEST_PREFIX "${dir}: ")
  endif()
endforeach()

# Browser tests (Python, Debian's /usr/bin/python3 and headless Chromium over
# tests/browser/cdp.py); 77 = skipped where Chromium is missing.
add_test(NAME "browser: report loads offline, every image and video loads, not blank"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_test.py $<TARGET_FILE:efsim>)
set_tests_properties("browser: report loads offline, every image and video loads, not blank"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
