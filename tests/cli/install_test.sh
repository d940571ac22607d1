#!/usr/bin/env bash
# The installed program: `cmake --install BUILD --prefix P` into a temporary prefix, the prefix
# moved elsewhere (the data is found from the program's own location, not a compiled-in path),
# then, with the source tree and its build hidden behind an empty mount (a private mount
# namespace, where the machine allows one), `aerl --version`, `aerl train` on a Bullet robot, a
# rollout of a shipped policy, the README's tour (a shipped sweep listed, a checkpoint rolled out
# without --env) and a benchmark program run from there.
#
#   tests/cli/install_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail

source_dir=$(cd "$1" && pwd) build_dir=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/first" >/dev/null
mv "$work/first" "$work/prefix"
prefix=$work/prefix
for f in bin/aerl bin/bench_envs bin/bench_nn bin/bench_train bin/bench_early_termination \
         share/aerl/presets/td3.yml share/aerl/models/hopper.xml share/aerl/policies/BipedalWalker-v3.ckpt \
         share/aerl/reference/paper-table1.csv share/aerl/scripts/plot_report.py \
         share/aerl/sweeps/table1-small.yml; do
  [ -e "$prefix/$f" ] || { echo "install_test: $f is not installed" >&2; exit 1; }
done

# What runs from the installed tree alone.
cat >"$work/from_prefix.sh" <<SCRIPT
set -euo pipefail
unset AERL_DATA_DIR
cd "$work"
"$prefix/bin/aerl" --version | grep -qx "data: $prefix/share/aerl" || { "$prefix/bin/aerl" --version; echo "install_test: data not found in the prefix" >&2; exit 1; }
"$prefix/bin/aerl" train --algo aerl-td3 --env HopperBulletEnv-v0 --steps 400 --eval-every 400 \
  --set population_size=2 --set eval_episodes=1 --set random_steps=100 --set learning_starts=100 --out run >/dev/null 2>&1
test -f run/best.ckpt && test -f run/sigma.csv
grep -q '"env": "HopperBulletEnv-v0"' run/config.json
"$prefix/bin/aerl" rollout --env LunarLanderContinuous-v3 --policy "$prefix/share/aerl/policies/LunarLanderContinuous-v3.ckpt" | grep -q "mean return"
# The tour from an empty work directory: the envs, one described, a shipped sweep by the path the
# docs give, a checkpoint rolled out without --env, the run's report.
"$prefix/bin/aerl" envs --ids | grep -qx "Pendulum-v1"
"$prefix/bin/aerl" describe --env HopperBulletEnv-v0 | grep -q "HopperBulletEnv-v0"
"$prefix/bin/aerl" sweep data/sweeps/table1-small.yml --list | grep -q "to start"
"$prefix/bin/aerl" report run | grep -q "| HopperBulletEnv-v0 | aerl-td3 |"
"$prefix/bin/aerl" rollout --policy run/best.ckpt | grep -q "^HopperBulletEnv-v0: 1 episode of policy"
"$prefix/bin/bench_nn" --benchmark_filter=BM_ActOne --benchmark_min_time=0.01 >/dev/null 2>&1
SCRIPT
if unshare --mount true 2>/dev/null; then
  # The source tree (and the build tree inside it) out of reach: an empty file system over it.
  unshare --mount bash -c "mount -t tmpfs tmpfs '$build_dir' && mount -t tmpfs tmpfs '$source_dir' && bash '$work/from_prefix.sh'"
  echo "install_test: the installed tree trains with $source_dir hidden"
else
  bash "$work/from_prefix.sh"
  echo "install_test: the installed tree trains (no mount namespace here: the source tree was not hidden)"
fi
