# The Python module `capmesh` (pybind11 over the host library), built when
# Debian's pybind11-dev and python3-dev are there: build/python/capmesh/ is
# the package (PYTHONPATH=build/python), `cmake --install` puts it in
# Python's dist-packages.
if(CAPMESH_SANITIZE)
  # An instrumented extension cannot load into Debian's uninstrumented Python.
  message(STATUS "capmesh: sanitizer build: the Python module is not built")
  return()
endif()
find_program(CAPMESH_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CAPMESH_PYTHON3)
  message(STATUS "capmesh: no /usr/bin/python3: the Python module is not built")
  return()
endif()
set(PYTHON_EXECUTABLE "${CAPMESH_PYTHON3}" CACHE FILEPATH "The Python the module is built for")
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "capmesh: pybind11 not found (Debian: pybind11-dev): the Python module is not built")
  return()
endif()

set(CAPMESH_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/python/capmesh")
pybind11_add_module(capmesh_python module.cpp)
set_target_properties(capmesh_python PROPERTIES OUTPUT_NAME _capmesh LIBRARY_OUTPUT_DIRECTORY "${CAPMESH_PYTHON_PACKAGE_DIR}")
target_link_libraries(capmesh_python PRIVATE capmesh_library capmesh_warnings)
# Installed, the module finds libcapmesh (and through it the plugins) in
# <prefix>/<libdir>, from <prefix>/lib/python3/dist-packages/capmesh.
include(GNUInstallDirs)
set_target_properties(capmesh_python PROPERTIES INSTALL_RPATH "$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR}")
foreach(file __init__.py batch.py)
  configure_file(capmesh/${file} "${CAPMESH_PYTHON_PACKAGE_DIR}/${file}" COPYONLY)
endforeach()
# Where capmesh.batch finds the command: the build tree's, or the install's.
file(GENERATE OUTPUT "${CAPMESH_PYTHON_PACKAGE_DIR}/_paths.py" CONTENT "CAPMESH_CLI = \"$<TARGET_FILE:capmesh>\"\n")
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py"
     CONTENT "CAPMESH_CLI = \"${CMAKE_INSTALL_FULL_BINDIR}/capmesh\"\n")

# Under the install prefix, where Debian's Python looks (/usr/lib/python3/dist-packages
# for the prefix /usr; with another prefix, put <prefix>/lib/python3/dist-packages on PYTHONPATH).
set(_site "lib/python3/dist-packages")
install(TARGETS capmesh_python LIBRARY DESTINATION "${_site}/capmesh")
install(FILES capmesh/__init__.py capmesh/batch.py "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py"
        DESTINATION "${_site}/capmesh")
