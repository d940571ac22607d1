# Parity against the reference implementations (label `parity`): one ctest per test_*.py, run by
# pytest in the virtual environment `./run.sh parity` (and `./run.sh test`) creates in the build tree.
file(GLOB parity_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test ${parity_tests})
  get_filename_component(name "${test}" NAME_WE)
  aerl_add_pytest("parity.${name}" "${test}" "${AERL_PARITY_PYTHON}" parity 900
                  "AERL_BINARY=$<TARGET_FILE:aerl>;AERL_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endforeach()
