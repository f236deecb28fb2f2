cmake_minimum_required(VERSION 3.21)
project(overwatch_experiment NONE)

# `overwatch_experiment` (also `overwatch experiment`): a Python 3 program on the installed
# executables (overwatch, overwatch_qos, deploy/launch_sim.sh). Nothing to compile.
find_package(overwatch_cmake REQUIRED)
# Debian's interpreter: python3-yaml and python3-matplotlib are Debian packages (a python3
# earlier on PATH, e.g. pyenv's, does not see them).
find_program(OW_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

get_filename_component(OVERWATCH_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(_pkg "${CMAKE_CURRENT_SOURCE_DIR}/overwatch_experiment")
file(GLOB _py CONFIGURE_DEPENDS "${_pkg}/*.py")
# Where deploy/ and config/ are (OVERWATCH_SOURCE_ROOT in the environment overrides it).
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/_build.py"
  "\"\"\"Written by CMake.\"\"\"\nSOURCE_ROOT = \"${OVERWATCH_SOURCE_ROOT}\"\n")
install(FILES ${_py} "${CMAKE_CURRENT_BINARY_DIR}/_build.py"
  DESTINATION lib/overwatch_experiment/overwatch_experiment)
install(PROGRAMS scripts/overwatch_experiment DESTINATION bin)

include(CTest)
if(BUILD_TESTING)
  set(_env "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}" "OVERWATCH_SOURCE_ROOT=${OVERWATCH_SOURCE_ROOT}"
    PYTHONDONTWRITEBYTECODE=1)
  # Pure Python: the plan, the metrics, the summary, the plots (no mission).
  overwatch_add_check(overwatch_experiment_unit LABEL unit
    COMMAND ${OW_PYTHON3} -m unittest -v test_units
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  # The command end to end on in-process runs (the installed `overwatch`): a two-run plan,
  # resume, Ctrl-C, bad plans. Needs overwatch on PATH (colcon test sets it from the install).
  overwatch_add_check(overwatch_experiment_cli LABEL integration
    COMMAND ${OW_PYTHON3} -m unittest -v test_cli
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  set_tests_properties(overwatch_experiment_unit overwatch_experiment_cli
    PROPERTIES ENVIRONMENT "${_env}")
endif()
