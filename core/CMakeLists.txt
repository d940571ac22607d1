# aerl_core: engine- and algorithm-agnostic machinery.
add_library(aerl_core
  adam.cc
  adaptive_mutation.cc
  atomic_file.cc
  checkpoint.cc
  compute.cc
  data_dir.cc
  early_termination.cc
  evaluation_order.cc
  env.cc
  mlp.cc
  mlp_policy.cc
  policy.cc
  population.cc
  replay_buffer.cc
  rng.cc
  rollout.cc
  run_log.cc
  spaces.cc
  stats.cc
)
target_include_directories(aerl_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(aerl_core PUBLIC aerl::linalg)
# The source tree's data/, where data_dir() looks unless AERL_DATA_DIR says otherwise.
target_compile_definitions(aerl_core PRIVATE AERL_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
