"""What the Python package's tests share: the `aerl` program (for traces) and an env's trace."""

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest


def aerl_binary() -> Path:
    """The `aerl` program of the same build (ctest passes it in AERL_BINARY)."""
    path = os.environ.get("AERL_BINARY")
    if not path or not Path(path).is_file():
        pytest.fail("AERL_BINARY does not name the built aerl program; run these tests through ctest")
    return Path(path)


def rollout_trace(tmp_path: Path, env_id: str, seed: int, episodes: int, policy: str = "random") -> dict:
    """Runs `aerl rollout --trace` and returns its columns: episode, t, obs (float32), action
    (float32), reward (float64), terminated, truncated (bool)."""
    trace = tmp_path / f"{env_id}-{seed}.csv"
    subprocess.run([str(aerl_binary()), "rollout", "--env", env_id, "--seed", str(seed), "--episodes",
                    str(episodes), "--policy", policy, "--trace", str(trace)],
                   check=True, capture_output=True, text=True)
    with open(trace) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    col = {name: i for i, name in enumerate(header)}
    obs_cols = [i for i, h in enumerate(header) if h.startswith("obs_")]
    act_cols = [i for i, h in enumerate(header) if h.startswith("action_")]
    # 9 significant digits round-trip float32 exactly; rewards are written with 17 (float64).
    return {
        "episode": np.array([int(r[col["episode"]]) for r in body]),
        "obs": np.array([[np.float32(r[i]) for i in obs_cols] for r in body], dtype=np.float32),
        "action": np.array([[np.float32(r[i]) for i in act_cols] for r in body], dtype=np.float32),
        "reward": np.array([float(r[col["reward"]]) for r in body]),
        "terminated": np.array([r[col["terminated"]] in ("1", "true") for r in body]),
        "truncated": np.array([r[col["truncated"]] in ("1", "true") for r in body]),
    }
