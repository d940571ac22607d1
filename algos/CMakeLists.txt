# aerl_algos: the learning algorithms (DDPG, TD3, ERL, AERL); they name no environment.
add_library(aerl_algos INTERFACE)
target_link_libraries(aerl_algos INTERFACE aerl_core)
