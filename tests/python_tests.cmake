# The Python module's tests (tests/python/, pytest) with the system's Python and the build's module
# (PYTHONPATH=<build>/python), one ctest per file; and the example notebook executed by
# jupyter-nbconvert. Built only with VOL_BUILD_PYTHON, which the sanitizer preset turns off (an
# extension cannot be loaded into an uninstrumented python with the sanitizers' runtime).
if(VOL_BUILD_PYTHON)
  set(VOL_PYTHON_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "VOLUMETRICS_CLI=$<TARGET_FILE:volumetrics>" "PYTHONDONTWRITEBYTECODE=1")
  file(GLOB VOL_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${VOL_PYTHON_TESTS})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME Python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.${name} PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT "${VOL_PYTHON_ENV}")
  endforeach()
  # its timing (a 10^6 x 20 DataFrame made a table in at most 0.3 s) alone on the machine
  set_tests_properties(Python.test_memory PROPERTIES RUN_SERIAL TRUE)
  find_program(VOL_NBCONVERT jupyter-nbconvert)
  if(VOL_NBCONVERT)
    set(nb ${CMAKE_CURRENT_BINARY_DIR}/notebook)
    add_test(NAME Python.notebook
             COMMAND ${VOL_NBCONVERT} --to notebook --execute --ExecutePreprocessor.timeout=120 --output-dir ${nb} --output volumetrics
                     ${CMAKE_SOURCE_DIR}/docs/examples/volumetrics.ipynb)
    set_tests_properties(Python.notebook PROPERTIES LABELS python TIMEOUT 300
                         ENVIRONMENT "${VOL_PYTHON_ENV};JUPYTER_RUNTIME_DIR=${nb}/runtime;IPYTHONDIR=${nb}/ipython;JUPYTER_PLATFORM_DIRS=1")
  else()
    message(STATUS "Python notebook test: off (needs jupyter-nbconvert and python3-ipykernel: scripts/bootstrap.sh installs them)")
  endif()
endif()
