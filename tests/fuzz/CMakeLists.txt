# libFuzzer targets for the parsers of user files: the MJCF loader (up to the parsed model), the
# preset and `--set` parser, the checkpoint reader and the CSV reader. Configured by run_fuzz.sh in
# a build tree of its own (clang, AERL_FUZZ=ON); the parsers' sources are compiled here with
# libFuzzer's coverage, core/ as the library they stand on.
add_library(aerl_fuzz_parsers STATIC
  ${PROJECT_SOURCE_DIR}/algos/config_fields.cc
  ${PROJECT_SOURCE_DIR}/algos/presets.cc
  ${PROJECT_SOURCE_DIR}/envs/bullet/mjcf_loader.cc
)
target_link_libraries(aerl_fuzz_parsers PUBLIC aerl_core aerl::bullet tinyxml2::tinyxml2 yaml-cpp
                      nlohmann_json::nlohmann_json)

foreach(target mjcf preset checkpoint csv)
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_link_libraries(fuzz_${target} PRIVATE aerl_fuzz_parsers)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
