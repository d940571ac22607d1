# aerl_envs: every environment and the registry that names them.
add_library(aerl_envs
  box2d/bipedal_walker.cc
  box2d/bipedal_walker_sim.cc
  box2d/heuristics.cc
  box2d/lunar_lander.cc
  box2d/lunar_lander_sim.cc
  classic/mountain_car_continuous.cc
  classic/pendulum.cc
  registry.cc
)
target_link_libraries(aerl_envs PUBLIC aerl_core box2d::box2d)
add_subdirectory(bullet)
