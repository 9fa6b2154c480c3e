# The Python module: granflux._core (pybind11) and the granflux package around it, laid out in
# build/<preset>/python so that PYTHONPATH=build/<preset>/python finds it; installed into the prefix's
# lib/python3.X/dist-packages, where Debian's python3 looks under /usr/local.
pybind11_add_module(granflux_python MODULE module.cpp bind_scene.cpp bind_continuum.cpp bind_runs.cpp)
set_target_properties(granflux_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/granflux)
target_link_libraries(granflux_python PRIVATE granflux_coupling)
configure_file(granflux/__init__.py ${CMAKE_BINARY_DIR}/python/granflux/__init__.py COPYONLY)
configure_file(granflux/_build.py.in ${CMAKE_BINARY_DIR}/python/granflux/_build.py @ONLY)
set(GRANFLUX_PYTHON_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where the Python package is installed, relative to the prefix")
install(TARGETS granflux_python LIBRARY DESTINATION ${GRANFLUX_PYTHON_DIR}/granflux)
install(FILES granflux/__init__.py ${CMAKE_BINARY_DIR}/python/granflux/_build.py
        DESTINATION ${GRANFLUX_PYTHON_DIR}/granflux)
