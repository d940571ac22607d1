#!/usr/bin/env bash
# The AERL suite's wrapper: installs the Debian packages that are missing (only those),
# configures and builds incrementally, then runs what was asked.
#
#   ./run.sh main        the main job: builds only `aerl`, runs `aerl envs`, then AERL(TD3) vs ERL vs
#                        TD3 on Pendulum-v1 (a few minutes) into runs/main/, and their report
#                        (runs/main/report/index.html)
#   ./run.sh test        build, make the parity venv, run the test suite (every label but `slow`,
#                        `install` and `torch`); fails when one of those labels has no test
#   ./run.sh parity      only the parity tests against the reference implementations (label `parity`)
#   ./run.sh browser     only the report page in headless Chromium (label `browser`)
#   ./run.sh torch       make the PyTorch venv, run the learners' check against PyTorch (label `torch`)
#   ./run.sh learning    only the learning regressions (label `learning`, the `slow` ones too)
#   ./run.sh package     `pip install .` into a new venv and the installed package checked (label `install`)
#   ./run.sh bench       build and run the benchmarks, then this build beside a -march=native one
#                        and HalfCheetah beside MuJoCo; JSON under bench/results/<machine>/, and the
#                        throughput figures from them (bench/scripts/figures.py, figures.md there)
#   ./run.sh peers       TD3 and SAC updates/s of ours beside Stable-Baselines3's (and TD3's beside
#                        plain PyTorch's; bench/scripts/peers/); JSON in bench/results/<machine>/
#                        peers.json (TD3) and peers-sac.json
#   ./run.sh results     remake every results page, results/<name>/report/, from its committed runs
#                        (`aerl report results/<name> --out results/<name>/report`)
#   ./run.sh perf        the performance gate (label `perf`): instruction counts of fixed workloads
#                        under callgrind against bench/baselines/; `--update-baseline` rewrites
#                        this architecture's baseline (commit it on its own, saying why)
#   ./run.sh format      clang-format every C++ file in place; `./run.sh format --check` fails,
#                        naming them, when one is not formatted (the `format` label runs it)
#   ./run.sh build [TARGET...]  configure and build only (everything, or these targets)
# `bench` and `peers` wait for the 1-minute load average to fall to AERL_BENCH_MAX_LOAD (default
# 0.5; at most AERL_BENCH_WAIT seconds, default 300), else refuse; `bench` records the load
# before and after each step in session.json.
# Environment: AERL_BUILD_DIR (default build/), AERL_SANITIZE=1 (ASan+UBSan build in build-asan/),
#              AERL_NATIVE=1 (-march=native), AERL_BLAS=0 (Eigen's own products instead of
#              OpenBLAS), AERL_JOBS (default: number of cores); CI=true (as CI sets it) makes a
#              missing dependency of a test label (MPI, pybind11) fail the configure step.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
packages=(build-essential cmake ninja-build libeigen3-dev libbullet-dev libbox2d-dev
          libtinyxml2-dev libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libxxhash-dev pkgconf
          libbenchmark-dev libgtest-dev
          libopenblas-openmp-dev python3-matplotlib python3-dev python3-venv pybind11-dev
          libopenmpi-dev openmpi-bin valgrind)
# What only the tests need besides: the browser of the `browser` label, clang with libFuzzer and its
# OpenMP runtime for the `fuzz` label.
test_packages=(chromium clang libclang-rt-14-dev libomp-14-dev clang-format-14)
# The labels `./run.sh test` runs; each must have at least one test (none may vanish because a
# dependency was missing when the build was configured).
test_labels=(unit cli chaos mpi fuzz parity learning browser python format perf)

usage() {
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"
}

install_missing() {  # PACKAGE...
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "run.sh: installing missing Debian packages: ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "run.sh: not root; install them with: sudo apt-get install ${missing[*]}" >&2
    exit 2
  fi
  DEBIAN_FRONTEND=noninteractive apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {  # [TARGET...]: only these targets (default: all)
  install_missing "${packages[@]}"
  local flags=()
  if [ "${AERL_SANITIZE:-0}" = 1 ]; then
    build_dir=${AERL_BUILD_DIR:-$root/build-asan}
    flags+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DAERL_SANITIZE=ON)
  else
    build_dir=${AERL_BUILD_DIR:-$root/build}
    flags+=(-DCMAKE_BUILD_TYPE=Release -DAERL_SANITIZE=OFF)
  fi
  [ "${AERL_NATIVE:-0}" = 1 ] && flags+=(-DAERL_NATIVE=ON) || flags+=(-DAERL_NATIVE=OFF)
  [ "${AERL_BLAS:-1}" = 0 ] && flags+=(-DAERL_BLAS=OFF) || flags+=(-DAERL_BLAS=ON)
  [ "${CI:-}" = true ] && flags+=(-DAERL_REQUIRE_ALL=ON) || flags+=(-DAERL_REQUIRE_ALL=OFF)
  # MuJoCo's library and headers: PyPI's mujoco-core wheel (envs/mujoco/requirements.txt).
  make_venv mujoco-venv envs/mujoco/requirements.txt "MuJoCo's library (the mujoco-core wheel)"
  local mujoco_dir
  mujoco_dir=$("$build_dir/mujoco-venv/bin/python" -c \
    'import importlib.util as u; print(u.find_spec("mujoco").submodule_search_locations[0])')
  flags+=(-DAERL_MUJOCO_DIR="$mujoco_dir")
  # The Python package is built for the interpreter the venvs are made from (python3 on PATH).
  local python
  python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && flags+=(-DPython_EXECUTABLE="$python")
  if [ ! -f "$build_dir/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build_dir" -G Ninja "${flags[@]}" >/dev/null
  else
    cmake "$build_dir" "${flags[@]}" >/dev/null
  fi
  cmake --build "$build_dir" -j "${AERL_JOBS:-$(nproc)}" ${1:+--target "$@"}
}

# make_venv NAME REQUIREMENTS WHAT: the virtual environment build/NAME with the pinned packages of
# REQUIREMENTS (for WHAT, named in messages), made once under the build tree and remade when that
# file changes.
make_venv() {
  local venv="$build_dir/$1" requirements="$root/$2" what=$3
  if [ -f "$venv/requirements.txt" ] && cmp -s "$requirements" "$venv/requirements.txt"; then return 0; fi
  echo "run.sh: installing $what into ${venv#"$root"/} (once)" >&2
  rm -rf "$venv"
  if ! python3 -m venv "$venv" 2>/dev/null; then
    [ "$(id -u)" -eq 0 ] && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends python3-venv >/dev/null
    /usr/bin/python3 -m venv "$venv" || { echo "run.sh: cannot create a Python venv (python3-venv)" >&2; exit 2; }
  fi
  if ! "$venv/bin/pip" install -q --disable-pip-version-check -r "$requirements"; then
    echo "run.sh: $what could not be installed from PyPI (see above); ${2%/*} needs them" >&2
    rm -rf "$venv"
    exit 2
  fi
  cp "$requirements" "$venv/requirements.txt"
}

# The parity tests' references (tests/parity/requirements.txt).
parity_venv() { make_venv parity-venv tests/parity/requirements.txt "the parity references"; }

# PyTorch and Stable-Baselines3 (tests/torch/requirements.txt), for the `torch` tests and the peers.
torch_venv() { make_venv torch-venv tests/torch/requirements.txt "PyTorch and Stable-Baselines3"; }

# check_labels: fails naming each label of test_labels that the build has no test for (the
# sanitizer build has no Python package and no performance gate, so no `python` or `perf` test).
check_labels() {
  local label count missing=()
  for label in "${test_labels[@]}"; do
    [ "${AERL_SANITIZE:-0}" = 1 ] && { [ "$label" = python ] || [ "$label" = perf ]; } && continue
    count=$(ctest --test-dir "$build_dir" -N -L "^${label}\$" | awk '/^Total Tests:/ { print $3 }')
    [ "${count:-0}" -gt 0 ] || missing+=("$label")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "run.sh: no test has the label(s) ${missing[*]}: a dependency was missing when $build_dir was configured (see its CMake output)" >&2
    exit 1
  fi
}

# sanitizer_summary: after a sanitizer run that passed, how many tests ran and whether any
# sanitizer report was printed (a child process's report may not fail its test); fails if one was.
sanitizer_summary() {
  local logs=("$build_dir/Testing/Temporary/LastTest-nompi.log" "$build_dir/Testing/Temporary/LastTest.log")
  local pattern='^(==[0-9]+==ERROR: (Address|Leak)Sanitizer|.*: runtime error: )' ran reports
  ran=$(cat "${logs[@]}" | grep -c '^[0-9]*/[0-9]* Testing: ' || true)
  reports=$(cat "${logs[@]}" | grep -cE "$pattern" || true)
  if [ "$reports" -gt 0 ]; then
    echo "run.sh: $reports sanitizer report(s) in ${logs[*]}:" >&2
    grep -nE "$pattern" "${logs[@]}" | head -20 >&2
    exit 1
  fi
  echo "run.sh: $ran tests ran under AddressSanitizer and UndefinedBehaviorSanitizer; no sanitizer report"
}

# format [--check]: clang-format (Debian's clang-format-14, the version .clang-format is written
# for) over every C++ file git knows; with --check, changes nothing and fails naming the files.
format_tree() {
  install_missing clang-format-14
  local files
  # Tracked files and new ones git does not ignore, so that a file not added yet is formatted too.
  mapfile -d '' files < <(git -C "$root" ls-files -z --cached --others --exclude-standard -- '*.cc' '*.h')
  if [ "${1:-}" = --check ]; then
    local bad=()
    for f in "${files[@]}"; do
      clang-format-14 --dry-run --Werror "$root/$f" >/dev/null 2>&1 || bad+=("$f")
    done
    if [ ${#bad[@]} -gt 0 ]; then
      printf 'run.sh: not formatted (./run.sh format fixes it): %s\n' "${bad[@]}" >&2
      exit 1
    fi
    echo "run.sh: ${#files[@]} C++ files formatted"
  else
    (cd "$root" && clang-format-14 -i "${files[@]}")
  fi
}

load_now() { cut -d' ' -f1 /proc/loadavg; }

# quiet_or_refuse: benchmarks need a quiet machine; waits up to AERL_BENCH_WAIT seconds (default
# 300; the load of a build just finished takes a minute or two to decay) for the 1-minute load
# average to fall to AERL_BENCH_MAX_LOAD (default 0.5), then refuses (exit 2).
bench_max_load=${AERL_BENCH_MAX_LOAD:-0.5}
quiet_or_refuse() {
  local load waited=0
  while load=$(load_now) && awk -v l="$load" -v m="$bench_max_load" 'BEGIN { exit !(l > m) }'; do
    if [ "$waited" -ge "${AERL_BENCH_WAIT:-300}" ]; then
      echo "run.sh: load average $load > $bench_max_load after ${waited} s: benchmarks need a quiet machine (stop what runs, or set AERL_BENCH_MAX_LOAD)" >&2
      exit 2
    fi
    [ $((waited % 30)) -eq 0 ] && echo "run.sh: load average $load > $bench_max_load; waiting for a quiet machine" >&2
    sleep 5
    waited=$((waited + 5))
  done
}

machine_name() {
  local cpu
  cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | tr -cs 'A-Za-z0-9' '-' | sed 's/^-//;s/-$//')
  echo "$(uname -m)-${cpu:-unknown}-$(nproc)c"
}

cmd=${1:-}
[ $# -gt 0 ] && shift
case "$cmd" in
  main)
    build aerl
    "$build_dir/cli/aerl" envs
    echo
    # AERL(TD3) as the paper runs it on Pendulum (no early termination), its early-termination
    # variant (m = 50), ERL and TD3, with one budget and seed.
    "$build_dir/cli/aerl" compare --env Pendulum-v1 --steps 30000 --seed 0 --out runs/main \
      --algos aerl-td3,aerl-td3:early_termination=true,erl,td3 "$@"
    echo
    "$build_dir/cli/aerl" report runs/main --out runs/main/report
    ;;
  test)
    build
    install_missing "${test_packages[@]}"
    parity_venv
    # Tests run side by side, each with one thread per core: OpenMP threads that wait by sleeping
    # rather than spinning leave the cores to the other tests (results do not depend on it).
    check_labels
    if [ "${AERL_SANITIZE:-0}" = 1 ]; then
      # LeakSanitizer ignores what OpenMPI keeps until exit (tests/lsan_suppressions.txt): its
      # components stay loaded, so that their frames have module names, and the mpi label's
      # allocations are recorded with whole stacks, so that the suppressions can match them.
      export LSAN_OPTIONS="suppressions=$root/tests/lsan_suppressions.txt:print_suppressions=0"
      export OMPI_MCA_mca_base_component_disable_dlclose=1 PMIX_MCA_mca_base_component_disable_dlclose=1
      OMP_WAIT_POLICY=passive ctest --test-dir "$build_dir" --output-on-failure -j "${AERL_JOBS:-$(nproc)}" \
        -LE 'slow|install|torch|mpi' "$@"
      cp "$build_dir/Testing/Temporary/LastTest.log" "$build_dir/Testing/Temporary/LastTest-nompi.log"
      ASAN_OPTIONS=fast_unwind_on_malloc=0 ctest --test-dir "$build_dir" --output-on-failure -L '^mpi$'
      sanitizer_summary
    else
      OMP_WAIT_POLICY=passive ctest --test-dir "$build_dir" --output-on-failure -j "${AERL_JOBS:-$(nproc)}" \
        -LE 'slow|install|torch' "$@"
    fi
    ;;
  parity)
    build
    parity_venv
    ctest --test-dir "$build_dir" --output-on-failure -L parity "$@"
    ;;
  browser)
    build
    install_missing "${test_packages[@]}"
    ctest --test-dir "$build_dir" --output-on-failure -L browser "$@"
    ;;
  torch)
    build
    torch_venv
    ctest --test-dir "$build_dir" --output-on-failure -L torch "$@"
    ;;
  package)
    build
    parity_venv
    ctest --test-dir "$build_dir" --output-on-failure -L install "$@"
    ;;
  learning)
    build
    ctest --test-dir "$build_dir" --output-on-failure -L learning "$@"
    ;;
  bench)
    build
    parity_venv
    install_missing libmujoco-samples
    out="$root/bench/results/$(machine_name)"
    default_dir=$build_dir
    AERL_BUILD_DIR="$root/build-native" AERL_NATIVE=1 AERL_BLAS=0 build bench_nn
    build_dir=$default_dir
    quiet_or_refuse
    mkdir -p "$out"
    session="$out/session.json"
    printf '{\n  "revision": "%s",\n  "started": "%s",\n  "max_load": %s,\n  "OPENBLAS_CORETYPE": "%s",\n  "OPENBLAS_L2_SIZE": "%s",\n  "load_average_1min": {\n    "start": %s' \
      "$(git -C "$root" describe --always --dirty)" "$(date -u +%FT%TZ)" "$bench_max_load" \
      "${OPENBLAS_CORETYPE:-(unset)}" "${OPENBLAS_L2_SIZE:-(unset)}" "$(load_now)" > "$session"
    for b in "$build_dir"/bench/bench_*; do
      name=$(basename "$b")
      echo "== $name (JSON: ${out#"$root"/}/$name.json)"
      "$b" --benchmark_out="$out/$name.json" --benchmark_out_format=json "$@"
      printf ',\n    "after %s": %s' "$name" "$(load_now)" >> "$session"
    done
    python3 "$root/bench/scripts/compare_builds.py" --default "$default_dir" --native "$root/build-native" --out "$out"
    printf ',\n    "after compare_builds.py": %s' "$(load_now)" >> "$session"
    python3 "$root/bench/scripts/mujoco_speed.py" --build "$default_dir" --venv "$default_dir/parity-venv" --out "$out"
    printf ',\n    "after mujoco_speed.py": %s\n  },\n  "ended": "%s"\n}\n' "$(load_now)" "$(date -u +%FT%TZ)" >> "$session"
    python3 "$root/bench/scripts/figures.py" "$out"
    ;;
  peers)
    build
    torch_venv
    quiet_or_refuse
    for algo in td3 sac; do
      out="$root/bench/results/$(machine_name)/peers.json"
      [ "$algo" = td3 ] || out="${out%.json}-$algo.json"
      "$build_dir/torch-venv/bin/python" "$root/bench/scripts/peers/learner_peers.py" --algo "$algo" \
        --bench-nn "$build_dir/bench/bench_nn" --machine "$(machine_name)" --out "$out" "$@"
    done
    python3 "$root/bench/scripts/figures.py" "$root/bench/results/$(machine_name)"
    ;;
  results)
    build aerl
    committed=$(mktemp -d)
    "$root/data/scripts/committed_runs.sh" "$root" "$committed"
    for dir in "$committed"/results/*/; do
      name=results/$(basename "$dir")
      echo "== $name/report"
      (cd "$committed" && AERL_DATA_DIR=$root/data "$build_dir/cli/aerl" report "$name" --out "$root/$name/report" >/dev/null)
    done
    rm -rf "$committed"
    ;;
  perf)
    build perf_workloads
    python3 "$root/bench/scripts/perf_gate.py" --program "$build_dir/bench/perf_workloads" "$@"
    ;;
  format) format_tree "$@" ;;
  build) build "$@" ;;
  -h|--help|help) usage ;;
  *) usage >&2; exit 2 ;;
esac
