# The Python module (python/, docs/python.md) through CTest: Debian's interpreter, the one the
# module was built for (the top CMakeLists.txt), with PYTHONPATH at the module's folder and
# the command line's binary at hand, since several tests hold the module to what it prints.
set(python_env "PYTHONPATH=$<TARGET_FILE_DIR:granlab_python>" "GRANLAB_BIN=$<TARGET_FILE:granlab>"
               "GRANLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME Python.Module
  COMMAND ${Python3_EXECUTABLE} -m unittest -v test_module
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# network, table1, sweep against their commands, and every study's bad input (seconds).
add_test(NAME Python.Studies
  COMMAND ${Python3_EXECUTABLE} -m unittest -v test_studies
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# compare against its command at its quickest options: minutes (test_compare.py).
add_test(NAME Python.CompareAgreesWithCommand
  COMMAND ${Python3_EXECUTABLE} -m unittest -v test_compare
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# The SciPy example against `granlab inverse` on the quick study (examples/inverse_scipy.py).
add_test(NAME Python.InverseExampleAgreesWithCommand
  COMMAND ${Python3_EXECUTABLE} -m unittest -v test_inverse_example
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

set_tests_properties(Python.Module Python.Studies PROPERTIES LABELS unit ENVIRONMENT "${python_env}" TIMEOUT 300)
set_tests_properties(Python.CompareAgreesWithCommand PROPERTIES LABELS verification ENVIRONMENT "${python_env}"
  TIMEOUT 1200)
# Alone: it times the example against its 60 s budget (10 s on an idle machine).
set_tests_properties(Python.InverseExampleAgreesWithCommand PROPERTIES LABELS verification
  ENVIRONMENT "${python_env}" TIMEOUT 300 RUN_SERIAL TRUE)
