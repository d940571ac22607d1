# aerl_core: engine- and algorithm-agnostic machinery.
add_library(aerl_core
  adam.cc
  adaptive_mutation.cc
  atomic_file.cc
  checkpoint.cc
  early_termination.cc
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
)
target_include_directories(aerl_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(aerl_core PUBLIC Eigen3::Eigen)
