# GoogleTest programs, one per module, mirroring the source tree.
include(GoogleTest)

# aerl_add_test(NAME SOURCES ... LIBS ...): a test program whose tests ctest discovers at run time.
function(aerl_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

aerl_add_test(core_test
  SOURCES core/env_test.cc core/policy_test.cc core/rng_test.cc core/rollout_test.cc
          core/spaces_test.cc
  LIBS aerl_core)
aerl_add_test(envs_test
  SOURCES envs/classic/mountain_car_continuous_test.cc envs/classic/pendulum_test.cc
          envs/registry_test.cc
  LIBS aerl_envs)
aerl_add_test(cli_test SOURCES bench/cli_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE AERL_BINARY="$<TARGET_FILE:aerl>")
add_dependencies(cli_test aerl)
aerl_add_test(bullet_test
  SOURCES envs/bullet/mjcf_loader_test.cc envs/bullet/multibody_world_test.cc
          envs/bullet/locomotion_task_test.cc envs/bullet/hopper_test.cc envs/bullet/walker2d_test.cc
          envs/bullet/half_cheetah_test.cc envs/bullet/fluid_drag_test.cc envs/bullet/ant_test.cc
          envs/bullet/swimmer_test.cc
  LIBS aerl_envs)
