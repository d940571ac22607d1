# The policies a command line or the Python package names (zero, random, heuristic, a checkpoint).
add_library(aerl_policy_factory policy_factory.cc)
target_link_libraries(aerl_policy_factory PUBLIC aerl_envs)

if(AERL_PYTHON_ONLY)
  return()
endif()

# The `aerl` program: one thin file per command around the run library.
add_executable(aerl
  aerl_main.cc
  compare_command.cc
  describe_command.cc
  envs_command.cc
  number_checks.cc
  action_replay.cc
  progress_output.cc
  report_command.cc
  rollout_command.cc
  spec_json.cc
  stop_signal.cc
  sweep_command.cc
  sweep_mpi.cc
  sweep_runner.cc
  trace_csv.cc
  train_command.cc
  train_summary.cc
  version.cc
)
target_link_libraries(aerl PRIVATE aerl_run aerl_policy_factory CLI11::CLI11 nlohmann_json::nlohmann_json)
# `aerl sweep` over MPI ranks when the build has MPI (see cmake/AerlDependencies.cmake).
if(MPI_CXX_FOUND)
  target_link_libraries(aerl PRIVATE MPI::MPI_CXX)
  target_compile_definitions(aerl PRIVATE AERL_HAVE_MPI)
endif()
install(TARGETS aerl RUNTIME)
