# Parity against the reference implementations (label `parity`): one ctest per test_*.py, run by
# pytest in the virtual environment `./run.sh parity` (and `./run.sh test`) creates in the build tree.
file(GLOB parity_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test ${parity_tests})
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME "parity.${name}"
           COMMAND "${AERL_PARITY_PYTHON}" -m pytest -q -p no:cacheprovider "${test}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties("parity.${name}" PROPERTIES LABELS parity TIMEOUT 900
                       ENVIRONMENT "AERL_BINARY=$<TARGET_FILE:aerl>;AERL_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endforeach()
