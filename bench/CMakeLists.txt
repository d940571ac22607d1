# The `aerl` program and the Google Benchmark programs.

# Facts of this build for config.json; refreshed whenever CMake configures (run.sh does so each build).
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE AERL_GIT_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AERL_GIT_REVISION)
  set(AERL_GIT_REVISION "unknown")
endif()
if(AERL_NATIVE)
  set(AERL_NATIVE_BOOL true)
else()
  set(AERL_NATIVE_BOOL false)
endif()
configure_file(build_info.h.in "${PROJECT_BINARY_DIR}/generated/bench/build_info.h" @ONLY)

add_executable(aerl
  aerl_main.cc
  compare_command.cc
  describe_command.cc
  envs_command.cc
  policy_factory.cc
  report_command.cc
  rollout_command.cc
  spec_json.cc
  stop_signal.cc
  trace_csv.cc
  train_command.cc
  training.cc
)
target_include_directories(aerl PRIVATE "${PROJECT_BINARY_DIR}/generated")
target_compile_definitions(aerl PRIVATE AERL_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(aerl PRIVATE aerl_envs aerl_algos CLI11::CLI11 nlohmann_json::nlohmann_json)

# The reporter every benchmark program shares.
add_library(aerl_bench_report STATIC ratio_reporter.cc)
target_include_directories(aerl_bench_report PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(aerl_bench_report PUBLIC benchmark::benchmark)

add_executable(bench_envs
  bench_envs.cc
  box2d_benchmarks.cc
  bullet_benchmarks.cc
  classic_benchmarks.cc
  env_benchmarks.cc
)
target_link_libraries(bench_envs PRIVATE aerl_envs aerl_bench_report)

add_executable(bench_nn bench_nn.cc)
target_link_libraries(bench_nn PRIVATE aerl_algos aerl_bench_report)

add_executable(bench_train bench_train.cc)
target_link_libraries(bench_train PRIVATE aerl_algos aerl_envs aerl_bench_report)

add_executable(bench_early_termination bench_early_termination.cc)
target_compile_definitions(bench_early_termination PRIVATE AERL_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(bench_early_termination PRIVATE aerl_algos aerl_envs aerl_bench_report)
