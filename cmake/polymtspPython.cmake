# The Python module `polymtsp` (pybind11, issue 17): python/polymtsp_module.cpp compiled into
# polymtsp/_core*.so next to the package's pure-Python files, in <build>/python so that
# PYTHONPATH=<build>/python imports it from the build tree; `cmake --install` copies the package
# into POLYMTSP_PYTHON_INSTALL_DIR (default: the interpreter's site-packages, platlib).
# On by default when Python 3 (interpreter + development files) and pybind11 are found, except in
# sanitizer builds (an ASan-instrumented extension cannot load into an uninstrumented python) and
# when embedded with add_subdirectory().
# Debian's interpreter by default: the one its python3-numpy, python3-pytest and python3-pybind11
# serve (a python earlier on PATH, e.g. pyenv's, lacks them). -DPython3_EXECUTABLE=... for another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
set(polymtsp_python_default OFF)
if(polymtsp_top_level AND Python3_FOUND AND NOT POLYMTSP_SANITIZE AND NOT POLYMTSP_FUZZ)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    set(polymtsp_python_default ON)
  endif()
endif()
option(POLYMTSP_PYTHON "Build the polymtsp Python module (needs python3-dev and pybind11-dev)" ${polymtsp_python_default})
if(NOT POLYMTSP_PYTHON)
  if(polymtsp_top_level)
    message(STATUS "Python module off (POLYMTSP_PYTHON=OFF, or python3-dev / pybind11-dev not found)")
  endif()
  return()
endif()
if(NOT Python3_FOUND)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
endif()
if(NOT pybind11_FOUND)
  find_package(pybind11 CONFIG REQUIRED)
endif()

set(polymtsp_python_dir ${PROJECT_BINARY_DIR}/python/polymtsp)
pybind11_add_module(polymtsp_python MODULE ${PROJECT_SOURCE_DIR}/python/polymtsp_module.cpp)
set_target_properties(polymtsp_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${polymtsp_python_dir})
target_link_libraries(polymtsp_python PRIVATE polymtsp_plan polymtsp_sensing polymtsp_io)
target_compile_options(polymtsp_python PRIVATE ${polymtsp_warning_flags})
target_compile_definitions(polymtsp_python PRIVATE POLYMTSP_PY_VERSION="${PROJECT_VERSION}")

# The pure-Python part of the package, copied next to the extension (again whenever it changes).
set(polymtsp_python_files __init__.py __init__.pyi py.typed)
set(polymtsp_python_copies "")
foreach(f ${polymtsp_python_files})
  add_custom_command(OUTPUT ${polymtsp_python_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/python/polymtsp/${f} ${polymtsp_python_dir}/${f}
    DEPENDS ${PROJECT_SOURCE_DIR}/python/polymtsp/${f})
  list(APPEND polymtsp_python_copies ${polymtsp_python_dir}/${f})
endforeach()
add_custom_target(polymtsp_python_package ALL DEPENDS ${polymtsp_python_copies})
add_dependencies(polymtsp_python polymtsp_python_package)

if(NOT POLYMTSP_INSTALL)
  return()
endif()
# The interpreter's own platlib (Debian: /usr/local/lib/python3.X/dist-packages, on its sys.path and
# outside the package manager's /usr/lib/python3/dist-packages).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE polymtsp_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT polymtsp_platlib)
  set(polymtsp_platlib ${Python3_SITEARCH})
endif()
set(POLYMTSP_PYTHON_INSTALL_DIR "${polymtsp_platlib}" CACHE PATH "Where cmake --install puts the polymtsp Python package")
install(TARGETS polymtsp_python LIBRARY DESTINATION ${POLYMTSP_PYTHON_INSTALL_DIR}/polymtsp COMPONENT python)
foreach(f ${polymtsp_python_files})
  install(FILES ${PROJECT_SOURCE_DIR}/python/polymtsp/${f} DESTINATION ${POLYMTSP_PYTHON_INSTALL_DIR}/polymtsp COMPONENT python)
endforeach()
