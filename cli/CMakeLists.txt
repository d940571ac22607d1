# The `aerl` program: one thin file per command around the run library.
add_executable(aerl
  aerl_main.cc
  compare_command.cc
  describe_command.cc
  envs_command.cc
  action_replay.cc
  policy_factory.cc
  progress_output.cc
  report_command.cc
  rollout_command.cc
  spec_json.cc
  stop_signal.cc
  trace_csv.cc
  train_command.cc
  train_summary.cc
  version.cc
)
target_link_libraries(aerl PRIVATE aerl_run CLI11::CLI11 nlohmann_json::nlohmann_json)
