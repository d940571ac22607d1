# Box2D: LunarLanderContinuous, BipedalWalker (and Hardcore) and their heuristic controllers.
add_library(aerl_envs_box2d
  bipedal_walker.cc
  bipedal_walker_sim.cc
  box2d_v23.cc
  heuristics.cc
  lunar_lander.cc
  lunar_lander_sim.cc
)
target_link_libraries(aerl_envs_box2d PUBLIC aerl_core box2d::box2d)
