# GoogleTest programs, one per module, mirroring the source tree; the parity tests in parity/, the
# report page in a browser in browser/, the learners against PyTorch in torch/.
include(GoogleTest)
# The interpreters of the venvs `./run.sh` makes: from tests/parity/requirements.txt (parity and
# python tests) and from tests/torch/requirements.txt (torch tests).
set(AERL_PARITY_PYTHON "${PROJECT_BINARY_DIR}/parity-venv/bin/python")
set(AERL_TORCH_PYTHON "${PROJECT_BINARY_DIR}/torch-venv/bin/python")

# aerl_add_pytest(NAME FILE PYTHON LABEL TIMEOUT ENVIRONMENT): one pytest file as one ctest test,
# run by `PYTHON` in the calling directory with `ENVIRONMENT` (a ;-list of VAR=value).
function(aerl_add_pytest name file python label timeout environment)
  add_test(NAME "${name}" COMMAND "${python}" -m pytest -q -p no:cacheprovider "${file}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties("${name}" PROPERTIES LABELS ${label} TIMEOUT ${timeout} ENVIRONMENT "${environment}")
endfunction()
add_subdirectory(browser)
add_subdirectory(parity)
if(TARGET _aerl)
  add_subdirectory(python)
endif()
add_subdirectory(torch)

# aerl_add_test(NAME SOURCES ... LIBS ... LABELS ...): a test program whose tests ctest
# discovers at run time, with the labels of docs/testing.md (unit, cli, learning, slow, ...); the
# default test command leaves `slow` out. Learning tests may take up to 30 minutes each, slow
# ones 3 hours.
function(aerl_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    message(FATAL_ERROR "aerl_add_test(${name}): give it LABELS (see docs/testing.md)")
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  set(timeout 300)
  if("slow" IN_LIST T_LABELS)
    set(timeout 10800)
  elseif("learning" IN_LIST T_LABELS)
    set(timeout 1800)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT ${timeout})
  # The labels are set once the tests are discovered: gtest_discover_tests would split a list.
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${script}" "set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()

aerl_add_test(core_test
  SOURCES core/adam_test.cc core/adaptive_mutation_test.cc core/checkpoint_test.cc core/checksum_test.cc
          core/compute_test.cc
          core/gaussian_head_test.cc core/genetic_memory_test.cc core/observation_normalizer_test.cc
          core/data_dir_test.cc
          core/early_termination_test.cc core/env_test.cc core/mlp_policy_test.cc core/numpy_sum_test.cc core/policy_test.cc
          core/population_test.cc core/replay_buffer_test.cc core/rng_test.cc core/rollout_test.cc
          core/run_log_test.cc core/spaces_test.cc core/state_io_test.cc
  LIBS aerl_core LABELS unit)
# The test reads the build's default data directory.
target_compile_definitions(core_test PRIVATE AERL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                            AERL_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
# Apart, because it replaces the global operator new to count allocations.
aerl_add_test(mlp_test SOURCES core/mlp_test.cc LIBS aerl_core LABELS unit)
aerl_add_test(envs_test
  SOURCES envs/classic/mountain_car_continuous_test.cc envs/classic/pendulum_test.cc
          envs/golden_test.cc envs/registry_test.cc envs/robot_golden_test.cc
  LIBS aerl_envs LABELS unit)
target_compile_definitions(envs_test PRIVATE AERL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
aerl_add_test(algos_test
  SOURCES algos/actor_critic_test.cc algos/aerl_test.cc algos/erl_test.cc algos/esac_test.cc
          algos/pderl_test.cc algos/presets_test.cc algos/sac_test.cc
  LIBS aerl_experiment LABELS unit)
aerl_add_test(experiment_test
  SOURCES experiment/experiment_test.cc experiment/memory_estimate_test.cc experiment/run_dir_test.cc
          experiment/snapshot_test.cc experiment/training_loop_test.cc experiment/training_test.cc
  LIBS aerl_report LABELS unit)
aerl_add_test(report_test
  SOURCES report/bootstrap_test.cc report/learning_curves_test.cc report/order_stats_test.cc
          report/published_scores_test.cc report/report_figures_test.cc report/table1_test.cc
          report/time_to_score_test.cc
  LIBS aerl_report LABELS unit)
aerl_add_test(learning_test SOURCES algos/learning_test.cc LIBS aerl_report LABELS learning)
aerl_add_test(sparse_reward_test SOURCES algos/sparse_reward_test.cc LIBS aerl_report LABELS learning slow)
aerl_add_test(lunarlander_learning_test SOURCES algos/lunarlander_learning_test.cc LIBS aerl_report LABELS learning slow)
aerl_add_test(cli_test SOURCES cli/cli_test.cc LIBS aerl_core nlohmann_json::nlohmann_json LABELS cli)
target_compile_definitions(cli_test PRIVATE AERL_BINARY="$<TARGET_FILE:aerl>")
add_dependencies(cli_test aerl)
aerl_add_test(resume_test SOURCES cli/resume_test.cc LIBS aerl_experiment LABELS cli)
target_compile_definitions(resume_test PRIVATE AERL_BINARY="$<TARGET_FILE:aerl>")
add_dependencies(resume_test aerl)
aerl_add_test(disk_full_test SOURCES cli/disk_full_test.cc LIBS aerl_experiment LABELS cli)
target_compile_definitions(disk_full_test PRIVATE AERL_BINARY="$<TARGET_FILE:aerl>")
add_dependencies(disk_full_test aerl)
# A sweep under random SIGKILLs of its parent and its runs (label chaos).
aerl_add_test(chaos_test SOURCES cli/chaos_test.cc LIBS aerl_experiment LABELS chaos)
target_compile_definitions(chaos_test PRIVATE AERL_BINARY="$<TARGET_FILE:aerl>")
add_dependencies(chaos_test aerl)
aerl_add_test(sweep_test SOURCES cli/sweep_test.cc LIBS aerl_experiment LABELS cli)
target_compile_definitions(sweep_test PRIVATE AERL_BINARY="$<TARGET_FILE:aerl>" AERL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sweep_test aerl)
# The same sweep over two MPI ranks, when the build has MPI (label mpi).
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  aerl_add_test(sweep_mpi_test SOURCES cli/sweep_mpi_test.cc LIBS aerl_experiment LABELS mpi)
  target_compile_definitions(sweep_mpi_test PRIVATE AERL_BINARY="$<TARGET_FILE:aerl>"
                             AERL_MPIRUN="${MPIEXEC_EXECUTABLE}")
  add_dependencies(sweep_mpi_test aerl)
endif()
aerl_add_test(bad_input_test SOURCES cli/bad_input_test.cc LIBS aerl_core LABELS cli)
target_compile_definitions(bad_input_test PRIVATE AERL_BINARY="$<TARGET_FILE:aerl>"
                           AERL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                           AERL_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
add_dependencies(bad_input_test aerl)
# The installed program, run from a temporary prefix with the source tree out of reach.
add_test(NAME program_install COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/install_test.sh" "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}")
set_tests_properties(program_install PROPERTIES LABELS cli TIMEOUT 600)
# Every committed results page is what `aerl report` makes of its committed runs.
add_test(NAME results_pages COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/report/results_pages_test.sh" "${PROJECT_SOURCE_DIR}"
                                    "$<TARGET_FILE:aerl>")
set_tests_properties(results_pages PROPERTIES LABELS cli TIMEOUT 300)
# Every C++ file git knows is clang-format clean (`./run.sh format` fixes them).
add_test(NAME format_check COMMAND bash "${PROJECT_SOURCE_DIR}/run.sh" format --check)
set_tests_properties(format_check PROPERTIES LABELS format TIMEOUT 300)
# The fuzz targets, built in a tree of their own with clang and each run for 10 s on its corpus.
add_test(NAME fuzz_parsers COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh" "${PROJECT_BINARY_DIR}/fuzz" 10)
set_tests_properties(fuzz_parsers PROPERTIES LABELS fuzz TIMEOUT 1800)
aerl_add_test(box2d_test
  SOURCES envs/box2d/bipedal_walker_sim_test.cc envs/box2d/bipedal_walker_test.cc
          envs/box2d/heuristics_test.cc envs/box2d/lunar_lander_sim_test.cc
          envs/box2d/lunar_lander_test.cc
  LIBS aerl_envs LABELS unit)
aerl_add_test(bullet_test
  SOURCES envs/bullet/mjcf_loader_test.cc envs/bullet/multibody_world_test.cc
          envs/bullet/locomotion_task_test.cc envs/bullet/hopper_test.cc envs/bullet/walker2d_test.cc
          envs/bullet/half_cheetah_test.cc envs/bullet/fluid_drag_test.cc envs/bullet/ant_test.cc
          envs/bullet/swimmer_test.cc
  LIBS aerl_envs LABELS unit)
aerl_add_test(mujoco_test SOURCES envs/mujoco/mujoco_env_test.cc LIBS aerl_envs LABELS unit)
