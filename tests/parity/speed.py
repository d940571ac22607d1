"""The references' speed beside ours: env steps per CPU second with uniform random actions (resets
included) of PyBullet's pybullet_envs robots in Python, MuJoCo's HalfCheetah/Hopper/Walker2d/Ant/
Swimmer v5 through Gymnasium, and our BM_Env/<id>/random (bench_envs), with ours ÷ theirs.

Not a test (ctest runs test_*.py only). Usage, from the virtual environment with the references:
    python speed.py [--bench PATH_TO_bench_envs] [--seconds S] [--repeats N] [--json OUT.json]
PATH defaults to bench/bench_envs beside $AERL_BINARY's cli/ directory.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_bullet import reference_module  # noqa: E402

# Ours → (PyBullet class or None, Gymnasium MuJoCo id or None).
PAIRS = {"HalfCheetahBulletEnv-v0": ("HalfCheetahBulletEnv", "HalfCheetah-v5"),
         "HopperBulletEnv-v0": ("HopperBulletEnv", "Hopper-v5"),
         "Walker2DBulletEnv-v0": ("Walker2DBulletEnv", "Walker2d-v5"),
         "AntBulletEnv-v0": ("AntBulletEnv", "Ant-v5"),
         "SwimmerBulletEnv-v0": (None, "Swimmer-v5")}


def steps_per_second(reset, step, action_size, seconds, repeats):
    """Steps per CPU second (as Google Benchmark counts ours) of `step` with U(-1, 1) actions, the
    best of `repeats` runs of about `seconds` each (the machine may be shared), `reset` at each
    episode end (and every 1000 steps); the actions are drawn before the clock starts."""
    actions = np.random.default_rng(0).uniform(-1, 1, (1024, action_size)).astype(np.float32)
    reset()
    best, t = 0.0, 0
    for _ in range(repeats):
        steps, start = 0, time.process_time()
        while True:
            for a in actions:
                if step(a) or t == 999:
                    reset()
                    t = 0
                else:
                    t += 1
            steps += len(actions)
            elapsed = time.process_time() - start
            if elapsed >= seconds:
                break
        best = max(best, steps / elapsed)
    return best


def pybullet_speed(name, seconds, repeats):
    """Steps/s of pybullet_envs' `name` (a fresh env, reset once before timing)."""
    env = getattr(reference_module(), name)()
    try:
        env.reset()
        return steps_per_second(env.reset, lambda a: env.step(a)[2], env.action_space.low.shape[0],
                                seconds, repeats)
    finally:
        env.close()


def mujoco_speed(env_id, seconds, repeats):
    """Steps/s of Gymnasium's `env_id` on MuJoCo (its default TimeLimit wrapper included), made in
    a temporary working directory: MuJoCo writes its warnings (HalfCheetah-v5's deprecated
    settotalmass) to MUJOCO_LOG.TXT there."""
    import gymnasium
    here = os.getcwd()
    with tempfile.TemporaryDirectory() as tmp:
        os.chdir(tmp)
        try:
            env = gymnasium.make(env_id)
        finally:
            os.chdir(here)
    try:
        env.reset(seed=0)

        def step(a):
            _, _, terminated, truncated, _ = env.step(a)
            return terminated or truncated

        return steps_per_second(lambda: env.reset(), step, env.action_space.shape[0], seconds,
                                repeats)
    finally:
        env.close()


def our_speed(bench, seconds, repeats):
    """BM_Env/<id>/random's items per CPU second for every Bullet robot, the best of `repeats`."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "bench.json"
        subprocess.run([str(bench), "--benchmark_filter=BM_Env/.*BulletEnv-v0/random",
                        f"--benchmark_min_time={seconds}", f"--benchmark_repetitions={repeats}",
                        f"--benchmark_out={out}",
                        "--benchmark_out_format=json"], check=True, capture_output=True)
        runs = json.loads(out.read_text())["benchmarks"]
    best = {}
    for r in runs:
        if r.get("run_type") == "iteration":
            env_id = r["name"].split("/")[1]
            best[env_id] = max(best.get(env_id, 0.0), r["items_per_second"])
    return best


def main():
    """Measures and prints the table (and writes it as JSON with --json)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default_bench = None
    if os.environ.get("AERL_BINARY"):
        default_bench = Path(os.environ["AERL_BINARY"]).resolve().parents[1] / "bench" / "bench_envs"
    parser.add_argument("--bench", type=Path, default=default_bench)
    parser.add_argument("--seconds", type=float, default=2.0)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    if args.bench is None or not args.bench.is_file():
        sys.exit(f"bench_envs not found ({args.bench}); pass --bench or set AERL_BINARY")
    ours = our_speed(args.bench, args.seconds, args.repeats)
    rows = {}
    for env_id, (pb, mj) in PAIRS.items():
        row = {"ours": ours[env_id]}
        if pb:
            row["pybullet"] = pybullet_speed(pb, args.seconds, args.repeats)
            row["ours_over_pybullet"] = row["ours"] / row["pybullet"]
        if mj:
            row["mujoco_id"] = mj
            row["mujoco"] = mujoco_speed(mj, args.seconds, args.repeats)
            row["ours_over_mujoco"] = row["ours"] / row["mujoco"]
        rows[env_id] = row
    print("| env | ours (steps/s) | PyBullet pybullet_envs | ours ÷ PyBullet | MuJoCo via Gymnasium | ours ÷ MuJoCo |")
    print("|---|---|---|---|---|---|")
    for env_id, r in rows.items():
        pb = f"{r['pybullet'] / 1e3:.2f} k | {r['ours_over_pybullet']:.1f}×" if "pybullet" in r else "— | —"
        print(f"| `{env_id}` | {r['ours'] / 1e3:.1f} k | {pb} | {r['mujoco_id']} {r['mujoco'] / 1e3:.1f} k | "
              f"{r['ours_over_mujoco']:.2f}× |")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
