#!/usr/bin/env python3
"""HalfCheetahBulletEnv-v0 beside MuJoCo's half_cheetah, in one run of this script.

MuJoCo's side: Debian's `mujoco-testspeed` (libmujoco-samples, MuJoCo 2.2.2) on Gymnasium's own
half_cheetah.xml, physics steps/s divided by Gymnasium's frame skip 5 = env steps/s. Ours:
bench_envs' BM_Env/HalfCheetahBulletEnv-v0/random (env steps/s under random actions) and the bare
Bullet world. Each is measured `--repetitions` times, alternating, and the median kept. Writes
OUT/mujoco.json.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
from pathlib import Path

FRAME_SKIP = 5  # Gymnasium's HalfCheetah-v5 frame_skip


def mujoco_env_steps(model: Path, physics_steps: int) -> float:
    """Env steps/s of MuJoCo on `model`: testspeed's physics steps/s over the frame skip."""
    out = subprocess.run(["mujoco-testspeed", str(model), str(physics_steps), "1", "0.01"],
                         check=True, capture_output=True, text=True).stdout
    match = re.search(r"Steps per second\s*:\s*([0-9.]+)", out)
    if match is None:
        raise SystemExit(f"mujoco_speed: no 'Steps per second' in mujoco-testspeed's output:\n{out}")
    return float(match.group(1)) / FRAME_SKIP


def ours(build: Path) -> dict:
    """Env steps/s of our HalfCheetah and of its bare world, from bench_envs."""
    out = subprocess.run([str(build / "bench" / "bench_envs"),
                          "--benchmark_filter=BM_(Env|BareWorld)/HalfCheetahBulletEnv-v0", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    return {b["name"]: b["items_per_second"] for b in json.loads(out)["benchmarks"]}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", type=Path, required=True, help="build tree with bench/bench_envs")
    parser.add_argument("--venv", type=Path, required=True, help="the parity venv (Gymnasium's half_cheetah.xml)")
    parser.add_argument("--out", type=Path, required=True, help="directory of mujoco.json")
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--physics-steps", type=int, default=200_000)
    args = parser.parse_args()

    models = sorted(args.venv.glob("lib/python3*/site-packages/gymnasium/envs/mujoco/assets/half_cheetah.xml"))
    if not models:
        raise SystemExit(f"mujoco_speed: no gymnasium/envs/mujoco/assets/half_cheetah.xml in {args.venv} "
                         "(./run.sh parity makes the venv)")
    mujoco, env, world = [], [], []
    for _ in range(args.repetitions):
        mujoco.append(mujoco_env_steps(models[0], args.physics_steps))
        o = ours(args.build)
        env.append(o["BM_Env/HalfCheetahBulletEnv-v0/random"])
        world.append(o["BM_BareWorld/HalfCheetahBulletEnv-v0"])
    result = {
        "load_average_1min": os.getloadavg()[0],
        "mujoco_env_steps_per_s": statistics.median(mujoco),
        "ours_env_steps_per_s": statistics.median(env),
        "ours_bare_world_steps_per_s": statistics.median(world),
    }
    result["ours_over_mujoco"] = result["ours_env_steps_per_s"] / result["mujoco_env_steps_per_s"]
    for key, value in result.items():
        print(f"  {key:32} {value:12.3f}")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "mujoco.json").write_text(json.dumps(result, indent=2) + "\n")
    print(f"written {args.out / 'mujoco.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
