"""Policies of the suite (trained checkpoints, or the named policies of `aerl rollout`) as callables."""

import os

import numpy as np

from . import _aerl
from .env import AerlEnv


class Policy:
    """Maps observations to actions in one environment's action box, as `aerl rollout --policy`
    acts: a checkpoint's tanh outputs in [-1, 1] map affinely onto the box."""

    def __init__(self, core):
        """Wraps a policy the extension module loaded (use `aerl.load_policy`)."""
        self._policy = core

    @property
    def env_id(self) -> str:
        """The environment the policy acts in."""
        return self._policy.env_id

    def reset(self, seed: int) -> None:
        """Starts an episode seeded `seed` (the random policy reseeds; heuristics restart)."""
        self._policy.reset(int(seed))

    def __call__(self, observation) -> np.ndarray:
        """The float32 action for one observation, or an (N, act) batch for an (N, obs) batch;
        ValueError for another shape."""
        return self._policy(observation)

    def __repr__(self):
        return f"Policy(env_id={self.env_id!r})"


def load_policy(path, env=None, force=False) -> Policy:
    """The policy of checkpoint `path` (e.g. `runs/td3-Pendulum-v1-s0/best.ckpt` written by
    `aerl train`, or a shipped `data/policies/<id>.ckpt`), acting in `env` (an id or an AerlEnv);
    without `env`, the environment the checkpoint records. `force=True` uses a checkpoint trained
    on another env (if its shapes fit). `path` may also be "zero", "random" or "heuristic" (the
    env's reference controller, `env` then required), as for `aerl rollout --policy`. ValueError
    for a missing file, an unknown env or a network that does not fit it, RuntimeError for a bad
    checkpoint file (naming the problem)."""
    env_id = env.env_id if isinstance(env, AerlEnv) else (env or "")
    return Policy(_aerl.load_policy(os.fspath(path), env_id, force))
