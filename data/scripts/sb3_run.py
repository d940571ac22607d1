"""Stable-Baselines3's TD3 with the settings of an `aerl` preset, written as a run directory that
`aerl report` reads beside ours: the reference learner and loop on our env (through the Python
package) or on Gymnasium's, everything else equal.

The settings are the ones `aerl train` resolves for the same algorithm, env and preset set (this
script asks `aerl` for them: a 1-step run into a temporary directory, whose config.json it reads),
mapped onto SB3's TD3: one learning rate (actor_lr = critic_lr), net_arch (actor_hidden =
critic_hidden), buffer_size, learning_starts (uniform-random actions until then, as random_steps),
batch_size, tau, gamma, policy_delay, target smoothing, Gaussian exploration in normalised units,
one update per step. Evaluation as ours: every eval_every steps and at the budget, eval_episodes
episodes without noise on an env of its own, mean and population std of their returns.

    python data/scripts/sb3_run.py --aerl build/cli/aerl --env Pendulum-v1 --presets zoo --seed 0 \\
        --steps 20000 --env-impl aerl --out results/zoo-td3/sb3-td3-Pendulum-v1-s0-aerl

needs stable-baselines3 and gymnasium (the venv of `./run.sh torch`) and, for --env-impl aerl, the
`aerl` package (PYTHONPATH=build/python).
"""

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

# Gymnasium's id and arguments for each of our classic and Box2D ids.
GYMNASIUM = {"Pendulum-v1": ("Pendulum-v1", {}), "MountainCarContinuous-v0": ("MountainCarContinuous-v0", {}),
             "LunarLanderContinuous-v3": ("LunarLander-v3", {"continuous": True}),
             "BipedalWalker-v3": ("BipedalWalker-v3", {})}


def resolved_config(aerl: Path, env_id: str, presets: str) -> dict:
    """The configuration `aerl train --algo td3` resolves for `env_id` with `presets`."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        subprocess.run([str(aerl), "train", "--algo", "td3", "--env", env_id, "--presets", presets, "--steps", "1",
                        "--progress", "none", "--out", str(out)], check=True, capture_output=True, text=True)
        return json.loads((out / "config.json").read_text())


def make_env(env_id: str, impl: str) -> gym.Env:
    """Our env through the Python package, or Gymnasium's."""
    if impl == "aerl":
        import aerl  # noqa: PLC0415 (only this side needs the package)
        return aerl.make(env_id)
    name, kwargs = GYMNASIUM[env_id]
    return gym.make(name, **kwargs)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--aerl", type=Path, required=True, help="the aerl program (to resolve the settings)")
    parser.add_argument("--env", required=True, help="our env id")
    parser.add_argument("--env-impl", choices=("aerl", "gymnasium"), required=True, help="whose env SB3 trains on")
    parser.add_argument("--presets", default="zoo", help="the preset set (default zoo)")
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--steps", type=int, required=True, help="the step budget")
    parser.add_argument("--out", type=Path, required=True, help="the run directory to write")
    args = parser.parse_args()

    import torch  # noqa: PLC0415
    from stable_baselines3 import TD3  # noqa: PLC0415
    from stable_baselines3.common.callbacks import BaseCallback  # noqa: PLC0415
    from stable_baselines3.common.noise import NormalActionNoise  # noqa: PLC0415
    import stable_baselines3  # noqa: PLC0415

    torch.set_num_threads(1)
    recorded = resolved_config(args.aerl, args.env, args.presets)
    c = recorded["config"]
    for ours, same in (("actor_lr", "critic_lr"), ("actor_hidden", "critic_hidden"), ("random_steps", "learning_starts")):
        if c[ours] != c[same]:
            parser.error(f"SB3's TD3 has one value for {ours} and {same}; the preset gives {c[ours]} and {c[same]}")
    if (args.out / "progress.csv").exists():
        print(f"sb3_run: {args.out} already holds a run; remove it to run again", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)

    env, eval_env = make_env(args.env, args.env_impl), make_env(args.env, args.env_impl)
    act_dim = env.action_space.shape[0]
    model = TD3("MlpPolicy", env, learning_rate=c["actor_lr"], buffer_size=c["buffer_size"],
                learning_starts=c["learning_starts"], batch_size=c["batch_size"], tau=c["tau"], gamma=c["gamma"],
                train_freq=1, gradient_steps=1, policy_delay=c["policy_delay"], target_policy_noise=c["policy_noise"],
                target_noise_clip=c["noise_clip"],
                action_noise=NormalActionNoise(np.zeros(act_dim), c["exploration_noise"] * np.ones(act_dim)),
                policy_kwargs={"net_arch": c["actor_hidden"]}, seed=args.seed, device="cpu")
    eval_seeds = np.random.default_rng([args.seed, 7]).integers(0, 2**31, size=10_000)
    rows, start = [], time.perf_counter()
    state = {"episodes": 0, "evaluations": 0, "train_return": float("nan"), "running": 0.0}

    def evaluate(steps: int) -> None:
        returns = []
        for _ in range(c["eval_episodes"]):
            obs, _ = eval_env.reset(seed=int(eval_seeds[state["evaluations"]]))
            state["evaluations"] += 1
            total, done = 0.0, False
            while not done:
                action, _ = model.predict(obs, deterministic=True)
                obs, reward, terminated, truncated, _ = eval_env.step(action)
                total += float(reward)
                done = terminated or truncated
            returns.append(total)
        wall = time.perf_counter() - start
        rows.append([steps, state["episodes"], wall, steps / max(wall, 1e-9), float(np.mean(returns)),
                     float(np.std(returns)), model._n_updates, state["train_return"]])
        print(f"{args.out}: {steps}/{args.steps} steps, eval {rows[-1][4]:.1f}", file=sys.stderr)

    class Evaluations(BaseCallback):
        def _on_step(self) -> bool:
            state["running"] += float(self.locals["rewards"][0])
            if self.locals["dones"][0]:
                state["episodes"] += 1
                state["train_return"], state["running"] = state["running"], 0.0
            if self.num_timesteps % c["eval_every"] == 0 or self.num_timesteps == args.steps:
                evaluate(self.num_timesteps)
            return True

    model.learn(total_timesteps=args.steps, callback=Evaluations())
    header = "steps,episodes,wall_s,fps,eval_mean,eval_std,updates,train_return"
    (args.out / "progress.csv").write_text(header + "\n" + "".join(",".join(repr(v) for v in r) + "\n" for r in rows))
    config = dict(c, steps=args.steps, env_impl=args.env_impl)
    meta = {"algo": "sb3-td3", "env": args.env, "seed": args.seed, "presets": recorded.get("presets"),
            "library": f"stable-baselines3 {stable_baselines3.__version__}, torch {torch.__version__}",
            "command": " ".join([Path(sys.argv[0]).name, *sys.argv[1:]]), "config": config}
    (args.out / "config.json").write_text(json.dumps(meta, indent=2) + "\n")
    (args.out / "state.json").write_text(json.dumps({"state": "finished"}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
