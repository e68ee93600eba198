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
  elseif(dir STREQUAL "agents")
    set(libs efsim_agents efsim_worlds)  # agents' cases load the shipped world file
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

# Golden traces (tests/golden/golden.sh): a fresh `efsim run` for 3 envs x 2
# seeds diffed byte for byte. After an intended behaviour change:
#   cmake --build build --target golden_update    (then review git diff tests/golden)
# doctest names with ';' are split by CTest's discovery and silently run nothing.
add_test(NAME "tests: no semicolon in a test case name" COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_case_names.sh ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME golden COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.sh check $<TARGET_FILE:efsim>
                             ${PROJECT_SOURCE_DIR})
add_custom_target(golden_update COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.sh update
                  $<TARGET_FILE:efsim> ${PROJECT_SOURCE_DIR} DEPENDS efsim VERBATIM)

# The installed package: install to a temporary prefix, build a consumer with
# find_package(efsim REQUIRED) against it, run it (tests/package/). Not in a
# sanitizer build: the exported targets do not carry -fsanitize, so a plain
# consumer cannot link instrumented libraries (nor would that test memory).
if(NOT EFSIM_SANITIZE)
if(EFSIM_BUILD_PYTHON)
  set(efsim_python_exe ${Python3_EXECUTABLE})
else()
  find_program(efsim_python_exe NAMES python3 REQUIRED)
endif()
add_test(NAME package COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh ${PROJECT_BINARY_DIR}
                              ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND} ${efsim_python_exe}
                              $<IF:$<BOOL:${EFSIM_BUILD_PYTHON}>,with-python,no-python>)
set_tests_properties(package PROPERTIES RUN_SERIAL TRUE)  # compiles a project: not beside other suites
endif()

# The Python module's suite (pytest from Debian's python3-pytest).
if(EFSIM_BUILD_PYTHON)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;EFSIM_BINARY=$<TARGET_FILE:efsim>;EFSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

# The belief update's portable lane path (planner/belief.cpp without GCC
# vector extensions), checked by the belief/QMDP cases of the planner suite.
add_executable(test_planner_portable_lanes ${PROJECT_SOURCE_DIR}/planner/belief.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/planner/core_solver_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp)
target_compile_definitions(test_planner_portable_lanes PRIVATE EFSIM_PORTABLE_LANES)
target_link_libraries(test_planner_portable_lanes PRIVATE efsim_planner doctest::doctest)
doctest_discover_tests(test_planner_portable_lanes TEST_PREFIX "planner (portable lanes): ")

# The episode viewer in a real browser (headless Debian Chromium over the
# DevTools pipe, tests/browser/cdp.py); exits 77 (skipped) without Chromium.
set(EFSIM_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with Debian's modules, for the browser tests")
add_test(NAME "browser: viewer" COMMAND ${EFSIM_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer_test.py
         $<TARGET_FILE:efsim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser_viewer)
set_tests_properties("browser: viewer" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
add_test(NAME "browser: report loads offline, every image and video loads, not blank"
         COMMAND ${EFSIM_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_test.py $<TARGET_FILE:efsim>)
set_tests_properties("browser: report loads offline, every image and video loads, not blank"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# MPI (issue 15): experiment and generate under mpirun -np 2 / 3 give the
# bytes of --jobs 1 (tests/mpi/mpi_identical.sh; skipped without MPI).
get_property(efsim_have_mpi GLOBAL PROPERTY EFSIM_HAVE_MPI)
add_test(NAME mpi_identical COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_identical.sh $<TARGET_FILE:efsim>
                                    ${PROJECT_SOURCE_DIR} "$<$<BOOL:${efsim_have_mpi}>:${MPIEXEC_EXECUTABLE}>")
set_tests_properties(mpi_identical PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
