# The Python package's tests (pytest), one ctest per test_*.py, importing `aerl` from the build
# tree (PYTHONPATH=<build>/python). Labels: `python` (the parity venv: Gymnasium, NumPy, pytest),
# `torch` (test_sb3.py: Stable-Baselines3 in the venv `./run.sh torch` makes), `install`
# (test_install.py: `pip install .` into a new venv; not in `./run.sh test`).
set(AERL_PYTHON_TEST_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python;AERL_BINARY=$<TARGET_FILE:aerl>;AERL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test ${python_tests})
  get_filename_component(name "${test}" NAME_WE)
  set(python "${AERL_PARITY_PYTHON}")
  set(label python)
  set(timeout 300)
  if(name STREQUAL "test_sb3")
    set(python "${AERL_TORCH_PYTHON}")
    set(label torch)
  elseif(name STREQUAL "test_install")
    set(label install)
    set(timeout 1800)
  endif()
  aerl_add_pytest("python.${name}" "${test}" "${python}" ${label} ${timeout} "${AERL_PYTHON_TEST_ENV}")
endforeach()
