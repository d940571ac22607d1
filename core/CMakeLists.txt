# aerl_core: engine- and algorithm-agnostic machinery.
add_library(aerl_core
  adam.cc
  adaptive_mutation.cc
  atomic_file.cc
  checkpoint.cc
  checksum.cc
  compute.cc
  data_dir.cc
  early_termination.cc
  episode_seed.cc
  evaluation_order.cc
  gaussian_head.cc
  genetic_memory.cc
  env.cc
  mlp.cc
  mlp_policy.cc
  nearest_name.cc
  observation_normalizer.cc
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
# Adam's update has one loop per instruction set (adam.cc); unfused, they round alike.
set_source_files_properties(adam.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
target_link_libraries(aerl_core PUBLIC aerl::linalg PRIVATE PkgConfig::XXHASH)
# Where data_dir() looks unless AERL_DATA_DIR says otherwise: the data installed beside the program
# (bin/ → share/aerl/), else the source tree's data/.
include(GNUInstallDirs)
file(RELATIVE_PATH AERL_RELATIVE_DATA_DIR "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_DATADIR}/aerl")
target_compile_definitions(aerl_core PRIVATE AERL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                             AERL_RELATIVE_DATA_DIR="${AERL_RELATIVE_DATA_DIR}")
