# The learners against PyTorch (label `torch`, not in CI: PyTorch is large): learner_update_dump
# writes a TD3 or DDPG learner's parameters around updates on given batches, and pytest repeats
# those updates in PyTorch, in the virtual environment `./run.sh torch` creates in the build tree.
add_executable(learner_update_dump learner_update_dump.cc)
target_link_libraries(learner_update_dump PRIVATE aerl_algos CLI11::CLI11 nlohmann_json::nlohmann_json)

set(AERL_TORCH_PYTHON "${PROJECT_BINARY_DIR}/torch-venv/bin/python")
file(GLOB torch_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test ${torch_tests})
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME "torch.${name}"
           COMMAND "${AERL_TORCH_PYTHON}" -m pytest -q -p no:cacheprovider "${test}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties("torch.${name}" PROPERTIES LABELS torch TIMEOUT 600
                       ENVIRONMENT "AERL_LEARNER_UPDATE_DUMP=$<TARGET_FILE:learner_update_dump>")
endforeach()
