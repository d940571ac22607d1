cmake_minimum_required(VERSION 3.25)
project(aerl VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "AERL: adaptive evolutionary reinforcement learning with early termination")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

include(AerlOptions)
include(AerlDependencies)

enable_testing()

# A fuzzing build (clang's libFuzzer, a build tree of its own): only what the fuzz targets read.
if(AERL_FUZZ)
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(envs)
add_subdirectory(algos)
add_subdirectory(experiment)
if(NOT AERL_PYTHON_ONLY)
  add_subdirectory(report)
  add_subdirectory(cli)
endif()
if(pybind11_FOUND)
  add_subdirectory(python)
endif()
if(NOT AERL_PYTHON_ONLY)
  add_subdirectory(bench)
  add_subdirectory(tests)
  # `cmake --install build --prefix P`: the programs in P/bin, the data they read in P/share/aerl
  # (found from the programs' own location; $AERL_DATA_DIR overrides it).
  include(GNUInstallDirs)
  install(DIRECTORY data/models data/policies data/presets data/reference data/scripts data/sweeps
          DESTINATION "${CMAKE_INSTALL_DATADIR}/aerl")
endif()
