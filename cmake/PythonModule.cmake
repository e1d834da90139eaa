# The Python module cdprbound, built into build/python/ when pybind11 is found. Debian's numpy,
# pytest and matplotlib belong to the system's interpreter, so that one is taken when present.
option(CDPR_BUILD_PYTHON "Build the Python module (pybind11)" ON)
set(CDPR_PYTHON_BUILT 0)
if(CDPR_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
if(CDPR_BUILD_PYTHON AND pybind11_FOUND)
  set(CDPR_PYTHON_BUILT 1)
  # NO_EXTRAS: no link-time optimisation of the module (the libraries in it are built without).
  pybind11_add_module(cdprbound_python NO_EXTRAS python/Module.cpp python/JsonPython.cpp)
  set_target_properties(cdprbound_python PROPERTIES OUTPUT_NAME cdprbound
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_link_libraries(cdprbound_python PRIVATE cdpr_api)
endif()
