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

add_subdirectory(core)
add_subdirectory(envs)
add_subdirectory(algos)
add_subdirectory(run)
add_subdirectory(cli)
if(pybind11_FOUND)
  add_subdirectory(python)
endif()
if(NOT AERL_PYTHON_ONLY)
  add_subdirectory(bench)
  add_subdirectory(tests)
endif()
