# aerl_envs: every environment and the registry that names them.
add_library(aerl_envs
  classic/mountain_car_continuous.cc
  classic/pendulum.cc
  registry.cc
)
target_link_libraries(aerl_envs PUBLIC aerl_core)
add_subdirectory(bullet)
