# The `aerl` program and the Google Benchmark programs.

add_executable(aerl
  aerl_main.cc
  describe_command.cc
  envs_command.cc
  policy_factory.cc
  rollout_command.cc
  trace_csv.cc
)
target_link_libraries(aerl PRIVATE aerl_envs aerl_algos CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(bench_envs
  bench_envs.cc
  bullet_benchmarks.cc
  classic_benchmarks.cc
  env_benchmarks.cc
  ratio_reporter.cc
)
target_link_libraries(bench_envs PRIVATE aerl_envs benchmark::benchmark)
