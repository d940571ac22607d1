# Bullet locomotion: the MJCF-subset loader, the multibody world, the robot face, the locomotion
# task and the robots.
add_library(aerl_envs_bullet
  ant.cc
  fluid_drag.cc
  half_cheetah.cc
  hopper.cc
  locomotion_task.cc
  mjcf_loader.cc
  multibody_world.cc
  robot_env.cc
  swimmer.cc
  walker2d.cc
)
target_link_libraries(aerl_envs_bullet PUBLIC aerl_core aerl::bullet PRIVATE tinyxml2::tinyxml2)
