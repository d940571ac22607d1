# Bullet locomotion: the MJCF-subset loader, the multibody world, the locomotion task and robots.
target_sources(aerl_envs PRIVATE
  ant.cc
  fluid_drag.cc
  half_cheetah.cc
  hopper.cc
  locomotion_task.cc
  mjcf_loader.cc
  multibody_world.cc
  swimmer.cc
  walker2d.cc
)
target_link_libraries(aerl_envs PUBLIC aerl::bullet tinyxml2::tinyxml2)
target_compile_definitions(aerl_envs PRIVATE AERL_MODELS_DIR="${PROJECT_SOURCE_DIR}/data/models")
