# The Python module's tests (pytest, Debian's python3), one ctest a file, label python.
set(python_tests render arrays errors queries progress_threads examples paint)
foreach(name ${python_tests})
  add_test(NAME python.${name}
           COMMAND ${HAIRSHADE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT ${HAIRSHADE_TEST_TIMEOUT}
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;HAIRSHADE_BIN=$<TARGET_FILE:hairshade>;HAIRSHADE_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
