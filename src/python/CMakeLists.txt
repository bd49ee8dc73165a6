# `import buoysim`: the pybind11 extension module _buoysim and the pure-Python package around
# it, laid out in the build tree as it is installed (<build>/python/buoysim/), so that
# PYTHONPATH=<build>/python imports it without installing.
set(BUOYSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)

pybind11_add_module(_buoysim MODULE
  module.cpp
  py_assess.cpp
  py_fit.cpp
  py_scene.cpp
  py_run.cpp
  py_study.cpp
  python_interrupt.cpp
)
target_link_libraries(_buoysim PRIVATE buoysim_study buoysim_study_assessment buoysim_study_fit buoysim_console buoysim_options)
set_target_properties(_buoysim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BUOYSIM_PYTHON_DIR}/buoysim)

# The pure-Python part, copied beside the extension at build time.
set(BUOYSIM_PYTHON_SOURCES __init__.py assessment.py)
foreach(file ${BUOYSIM_PYTHON_SOURCES})
  configure_file(buoysim/${file} ${BUOYSIM_PYTHON_DIR}/buoysim/${file} COPYONLY)
endforeach()

# cmake --install --prefix VENV: into the virtual environment's site-packages (Python's
# 'venv' scheme, relative to the prefix: lib/python3.X/site-packages). Elsewhere give the
# folder, e.g. -DBUOYSIM_PYTHON_INSTALL_DIR=lib/python3/dist-packages for Debian's /usr/local.
if(NOT DEFINED BUOYSIM_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
                  "import sysconfig; scheme = 'venv' if 'venv' in sysconfig.get_scheme_names() else 'posix_prefix'; \
print(sysconfig.get_path('platlib', scheme, vars={'platbase': '.', 'base': '.'}))"
                  OUTPUT_VARIABLE BUOYSIM_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
install(TARGETS _buoysim LIBRARY DESTINATION ${BUOYSIM_PYTHON_INSTALL_DIR}/buoysim)
list(TRANSFORM BUOYSIM_PYTHON_SOURCES PREPEND buoysim/ OUTPUT_VARIABLE BUOYSIM_PYTHON_SOURCE_PATHS)
install(FILES ${BUOYSIM_PYTHON_SOURCE_PATHS} DESTINATION ${BUOYSIM_PYTHON_INSTALL_DIR}/buoysim)
target_link_libraries(_buoysim PRIVATE buoysim_cold_code)
