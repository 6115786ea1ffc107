# cmake --install into a temporary prefix, a consumer project built against it (find_package) and
# run, the installed Python module imported from the prefix (tests/install/install_test.sh). Left out
# of the sanitizer build: it checks what is installed, not how input is handled.
if(NOT VOL_SANITIZE)
  set(VOL_TEST_PYTHON 0)
  if(VOL_BUILD_PYTHON)
    set(VOL_TEST_PYTHON 1)
  endif()
  add_test(NAME InstallAndBuildAConsumer
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/install_work ${VOL_TEST_PYTHON})
  set_tests_properties(InstallAndBuildAConsumer PROPERTIES LABELS install TIMEOUT 300)
endif()
