# efsim's Python module (pybind11): python/efsim/ (pure Python: run_episode,
# the Gymnasium-shaped Env) + efsim/_efsim (the binding, efsim_module.cpp).
# Built into <build>/python/efsim so PYTHONPATH=<build>/python imports it;
# installed to <prefix>/${EFSIM_PYTHON_INSTALL_DIR}/efsim.
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(efsim_python MODULE NO_EXTRAS efsim_module.cpp)  # no LTO: slow links on shared cores
set_target_properties(efsim_python PROPERTIES OUTPUT_NAME _efsim
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/efsim)
target_link_libraries(efsim_python PRIVATE efsim_agents efsim_worlds efsim_render efsim_planner)
file(GLOB EFSIM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/efsim/*.py)
foreach(f ${EFSIM_PY_SOURCES})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/efsim/${n} COPYONLY)
endforeach()
# Debian's interpreter looks in <prefix>/lib/python3.X/dist-packages for
# prefix /usr/local (its sys.path), others in site-packages.
if(Python3_SITEARCH MATCHES "dist-packages")
  set(efsim_py_packages dist-packages)
else()
  set(efsim_py_packages site-packages)
endif()
set(EFSIM_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${efsim_py_packages}"
    CACHE STRING "Where the efsim Python package is installed, relative to the prefix")
install(TARGETS efsim_python LIBRARY DESTINATION ${EFSIM_PYTHON_INSTALL_DIR}/efsim)
install(FILES ${EFSIM_PY_SOURCES} DESTINATION ${EFSIM_PYTHON_INSTALL_DIR}/efsim)
