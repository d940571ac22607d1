# aerl_run: experiments built from names, presets and overrides; one run end to end; the run
# directory's files; reading runs for reports, their statistics, figures' data and pages. The only
# library that wires algorithms to envs.

# Facts of this build for config.json, written when CMake configures; the revision, which changes
# without a configure, at every build.
if(AERL_NATIVE)
  set(AERL_NATIVE_BOOL true)
else()
  set(AERL_NATIVE_BOOL false)
endif()
configure_file(build_info.h.in "${PROJECT_BINARY_DIR}/generated/run/build_info.h" @ONLY)
set(AERL_GIT_REVISION_HEADER "${PROJECT_BINARY_DIR}/generated/run/git_revision.h")
add_custom_target(aerl_git_revision
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/git_revision.h.in"
          "-DOUTPUT=${AERL_GIT_REVISION_HEADER}" -P "${PROJECT_SOURCE_DIR}/cmake/WriteGitRevision.cmake"
  BYPRODUCTS "${AERL_GIT_REVISION_HEADER}"
  VERBATIM)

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
add_dependencies(aerl_run aerl_git_revision)
target_link_libraries(aerl_run PUBLIC aerl_algos aerl_envs nlohmann_json::nlohmann_json)
