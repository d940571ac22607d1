# Classic control: Pendulum and MountainCarContinuous.
add_library(aerl_envs_classic
  mountain_car_continuous.cc
  pendulum.cc
)
target_link_libraries(aerl_envs_classic PUBLIC aerl_core)
