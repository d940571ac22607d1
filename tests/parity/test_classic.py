"""Parity of the classic-control tasks with their reference, Gymnasium 1.4.0 (NumPy 2.4).

Both sides start every episode from our draws (the reference's `np_random` replays them) and take
the same actions: zero, uniform random in the box, uniform random over three times the box (the
clipping rules), and for MountainCarContinuous a closed-loop pump (push along the velocity, run on
the reference and replayed to ours) that reaches the goal. Target: every observation and reward
within 1e-6 of the reference's, at every step. Figures as test_box2d.py's: max |Δobs| after 1, 10
and 100 steps, the 100-step reward sums, and the returns of 100 paired episodes per policy.

Run `pytest -s` to see the figures; AERL_PARITY_REPORT names a JSON file they are merged into.
"""

import math

import gymnasium as gym
import numpy as np
import pytest

from conftest import ReplayedDraws, max_abs_diff, report, rollout, t975

PENDULUM = "Pendulum-v1"
MOUNTAIN_CAR = "MountainCarContinuous-v0"
ENV_IDS = [PENDULUM, MOUNTAIN_CAR]
MAX_STEPS = {PENDULUM: 200, MOUNTAIN_CAR: 999}
ACTION_HIGH = {PENDULUM: 2.0, MOUNTAIN_CAR: 1.0}
RESET_DRAWS = {PENDULUM: 2, MOUNTAIN_CAR: 1}   # [θ, θ̇]; the car's position
SEQUENCES = {PENDULUM: ["zero", "random", "outside"], MOUNTAIN_CAR: ["zero", "random", "outside", "pump"]}
POLICIES = {PENDULUM: ["random"], MOUNTAIN_CAR: ["random", "pump"]}

STEPWISE_SEEDS = range(5)
PAIRED_SEEDS = range(100)
HORIZON = 100
RANDOM_ACTIONS_SEED = 54321
TOLERANCE = 1e-6  # per step, on every observation element and reward
# Paired-return interval: inside ±5% of the reference's mean return, or ±5 when it is near 0.
RETURN_FRACTION, RETURN_ABSOLUTE = 0.05, 5.0


class BroadcastDraws(ReplayedDraws):
    """ReplayedDraws that also tells how many draws the reference took."""

    @property
    def used(self) -> int:
        """How many of our draws the reference has taken."""
        return self._next


def actions_for(env_id: str, sequence: str, seed: int):
    """The open-loop action rows of `sequence` for one episode (float32, a row per step)."""
    shape = (MAX_STEPS[env_id], 1)
    if sequence == "zero":
        return np.zeros(shape, dtype=np.float32)
    scale = ACTION_HIGH[env_id] * (3.0 if sequence == "outside" else 1.0)
    rng = np.random.default_rng([RANDOM_ACTIONS_SEED, seed, sequence == "outside"])
    return rng.uniform(-scale, scale, shape).astype(np.float32)


def reference_episode(env_id: str, draws, actions=None, pump: bool = False) -> dict:
    """One Gymnasium episode from our reset draws, with `actions` or the closed-loop pump;
    returns obs (before each action, then the last), actions, rewards, end flags and the reset's
    draw count."""
    env = gym.make(env_id, disable_env_checker=True)
    replay = BroadcastDraws(draws)
    env.unwrapped._np_random = replay  # reset(seed=None) keeps the generator it finds
    obs, _ = env.reset()
    reset_draws = replay.used
    observations, taken, rewards = [obs], [], []
    terminated = truncated = False
    t = 0
    while not (terminated or truncated):
        a = np.array([1.0 if obs[1] >= 0 else -1.0], dtype=np.float32) if pump else actions[t]
        obs, reward, terminated, truncated, _ = env.step(a)
        observations.append(obs)
        taken.append(a)
        rewards.append(float(reward))
        t += 1
    env.close()
    return {"obs": np.array(observations, dtype=np.float32), "actions": np.array(taken, dtype=np.float32),
            "rewards": np.array(rewards), "terminated": terminated, "truncated": truncated,
            "reset_draws": reset_draws, "used_all": replay.used_all()}


def paired_episode(env_id: str, sequence: str, seed: int):
    """Our episode and Gymnasium's from the same draws and actions: (ours, reference)."""
    if sequence == "pump":
        # Our draws first (the reset's do not depend on the actions), then the pump on Gymnasium.
        draws = rollout(env_id, seed, actions_for(env_id, "zero", seed))[0].draws
        ref = reference_episode(env_id, draws, pump=True)
        rows = np.zeros((MAX_STEPS[env_id], 1), dtype=np.float32)
        rows[:len(ref["actions"])] = ref["actions"]
        ours = rollout(env_id, seed, rows)[0]
    else:
        rows = actions_for(env_id, sequence, seed)
        ours = rollout(env_id, seed, rows)[0]
        ref = reference_episode(env_id, ours.draws, actions=rows)
    assert len(ours.draws) == RESET_DRAWS[env_id] and ref["reset_draws"] == RESET_DRAWS[env_id] \
        and ref["used_all"], (
            f"{env_id} seed {seed}: we drew {len(ours.draws)} values at reset, Gymnasium "
            f"{ref['reset_draws']}, expected {RESET_DRAWS[env_id]}")
    return ours, ref


def step_errors(ours, ref) -> dict:
    """Max |Δobs| and |Δreward| over every step both episodes share, and the lengths."""
    n = min(len(ours.obs), len(ref["obs"]))
    m = min(len(ours.rewards), len(ref["rewards"]))
    return {"obs": max_abs_diff(ours.obs[:n], ref["obs"][:n]),
            "reward": max_abs_diff(ours.rewards[:m], ref["rewards"][:m]),
            "lengths": (len(ours.rewards), len(ref["rewards"]))}


def stepwise(env_id: str, sequence: str) -> dict:
    """Δobs after 1, 10 and 100 steps (max over STEPWISE_SEEDS), the worst per-step errors and the
    100-step reward sums of both sides for one action sequence."""
    deltas = {1: [], 10: [], HORIZON: []}
    worst = {"obs": 0.0, "reward": 0.0}
    sums, lengths = [], []
    for seed in STEPWISE_SEEDS:
        ours, ref = paired_episode(env_id, sequence, seed)
        for k in deltas:
            if k < len(ours.obs) and k < len(ref["obs"]):
                deltas[k].append(max_abs_diff(ours.obs[k], ref["obs"][k]))
        e = step_errors(ours, ref)
        worst = {key: max(worst[key], e[key]) for key in worst}
        lengths.append(e["lengths"])
        sums.append((float(np.sum(ours.rewards[:HORIZON])), float(np.sum(ref["rewards"][:HORIZON]))))
    return {"delta_obs": {k: max(v) if v else None for k, v in deltas.items()}, "worst": worst,
            "lengths": lengths, "reward_sums": sums}


def paired_returns(env_id: str, policy: str) -> dict:
    """Returns of both sides over PAIRED_SEEDS with `policy` ("random", or the car's "pump")."""
    a, b, worst = [], [], {"obs": 0.0, "reward": 0.0}
    for seed in PAIRED_SEEDS:
        ours, ref = paired_episode(env_id, policy, seed)
        e = step_errors(ours, ref)
        worst = {key: max(worst[key], e[key]) for key in worst}
        a.append(float(np.sum(ours.rewards)))
        b.append(float(np.sum(ref["rewards"])))
    a, b = np.array(a), np.array(b)
    d = a - b
    half = t975(len(d) - 1) * d.std(ddof=1) / math.sqrt(len(d))
    return {"ours_mean": a.mean(), "ours_std": a.std(), "ref_mean": b.mean(), "ref_std": b.std(),
            "diff_mean": d.mean(), "diff_ci": [d.mean() - half, d.mean() + half], "worst": worst}


_figures = {}


def figures(env_id: str) -> dict:
    """Every parity figure of `env_id`, computed once per session, printed and reported."""
    if env_id not in _figures:
        result = {"stepwise": {s: stepwise(env_id, s) for s in SEQUENCES[env_id]},
                  "paired": {p: paired_returns(env_id, p) for p in POLICIES[env_id]}}
        print_figures(env_id, result)
        report(env_id, result)
        _figures[env_id] = result
    return _figures[env_id]


def print_figures(env_id: str, result: dict):
    """The figures as a few readable lines (shown by pytest -s)."""
    print(f"\n{env_id}")
    for name, s in result["stepwise"].items():
        d = s["delta_obs"]
        sums = "; ".join(f"{o:.4f} vs {r:.4f}" for o, r in s["reward_sums"])
        print(f"  {name:8s} max|Δobs| step 1 {d[1]:.2e}, 10 {d[10]:.2e}, {HORIZON} {d[HORIZON]:.2e}; "
              f"every step: |Δobs| ≤ {s['worst']['obs']:.2e}, |Δr| ≤ {s['worst']['reward']:.2e} | "
              f"{HORIZON}-step reward sums ours vs ref: {sums}")
    for name, p in result["paired"].items():
        print(f"  paired {name:7s} ours {p['ours_mean']:9.3f} ± {p['ours_std']:7.3f}, ref "
              f"{p['ref_mean']:9.3f} ± {p['ref_std']:7.3f}, mean diff {p['diff_mean']:+.2e} "
              f"95% CI [{p['diff_ci'][0]:+.2e}, {p['diff_ci'][1]:+.2e}]")


@pytest.mark.parametrize("env_id,sequence", [(e, s) for e in ENV_IDS for s in SEQUENCES[e]])
def test_every_step_matches(env_id, sequence):
    """Every observation and reward of every step within 1e-6 of the reference's, same lengths."""
    s = figures(env_id)["stepwise"][sequence]
    assert s["worst"]["obs"] <= TOLERANCE and s["worst"]["reward"] <= TOLERANCE, (
        f"{env_id}, {sequence} actions: max |Δobs| {s['worst']['obs']:.3g} and |Δreward| "
        f"{s['worst']['reward']:.3g} over every step, tolerance {TOLERANCE}")
    for seed, (ours, ref) in zip(STEPWISE_SEEDS, s["lengths"]):
        assert ours == ref, f"{env_id}, {sequence} actions, seed {seed}: {ours} steps, Gymnasium {ref}"


@pytest.mark.parametrize("env_id,sequence", [(e, s) for e in ENV_IDS for s in SEQUENCES[e]])
def test_reward_sums_match(env_id, sequence):
    """The 100-step reward sums agree within 1% or 0.5, whichever is larger, on every episode."""
    for seed, (ours, ref) in zip(STEPWISE_SEEDS, figures(env_id)["stepwise"][sequence]["reward_sums"]):
        tolerance = max(0.01 * abs(ref), 0.5)
        assert abs(ours - ref) <= tolerance, (
            f"{env_id}, {sequence} actions, seed {seed}: {HORIZON}-step reward sum {ours:.6f}, "
            f"Gymnasium's {ref:.6f} (tolerance {tolerance:.3f})")


def test_pump_reaches_the_goal_on_both_sides():
    """The pump sequence exercises the goal's termination and +100 (else it would test little)."""
    s = figures(MOUNTAIN_CAR)["stepwise"]["pump"]
    for seed, (ours, ref) in zip(STEPWISE_SEEDS, s["lengths"]):
        assert ours == ref < MAX_STEPS[MOUNTAIN_CAR], (
            f"{MOUNTAIN_CAR}, pump, seed {seed}: ended after {ours} steps (Gymnasium {ref}), "
            f"expected the goal before the time limit")


@pytest.mark.parametrize("env_id,policy", [(e, p) for e in ENV_IDS for p in POLICIES[e]])
def test_paired_returns_match(env_id, policy):
    """Over 100 paired episodes every step agrees within 1e-6 and the mean paired return
    difference's 95% interval lies inside ±5% of the reference's mean return (±5 near 0)."""
    p = figures(env_id)["paired"][policy]
    assert p["worst"]["obs"] <= TOLERANCE and p["worst"]["reward"] <= TOLERANCE, (
        f"{env_id}, {policy} policy over {len(PAIRED_SEEDS)} episodes: max |Δobs| "
        f"{p['worst']['obs']:.3g}, |Δreward| {p['worst']['reward']:.3g}, tolerance {TOLERANCE}")
    bound = max(RETURN_FRACTION * abs(p["ref_mean"]), RETURN_ABSOLUTE)
    low, high = p["diff_ci"]
    assert -bound <= low and high <= bound, (
        f"{env_id}, {policy} policy: mean return difference {p['diff_mean']:+.3g}, 95% CI "
        f"[{low:+.3g}, {high:+.3g}], allowed ±{bound:.2f}")
