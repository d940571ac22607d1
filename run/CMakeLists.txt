# aerl_run: experiments built from names, presets and overrides; one run end to end; the run
# directory's files; reading runs for reports, their statistics, figures' data and pages. The only
# library that wires algorithms to envs.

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
configure_file(build_info.h.in "${PROJECT_BINARY_DIR}/generated/run/build_info.h" @ONLY)

add_library(aerl_run
  bootstrap.cc
  child_process.cc
  config_difference.cc
  experiment.cc
  learning_curves.cc
  memory_estimate.cc
  order_stats.cc
  plot_script.cc
  published_scores.cc
  report.cc
  report_dir.cc
  report_figures.cc
  report_html.cc
  run_dir.cc
  run_lock.cc
  snapshot.cc
  sweep.cc
  table1.cc
  text_table.cc
  trainer.cc
  training.cc
)
target_include_directories(aerl_run PUBLIC "${PROJECT_BINARY_DIR}/generated")
target_link_libraries(aerl_run PUBLIC aerl_algos aerl_envs nlohmann_json::nlohmann_json)
