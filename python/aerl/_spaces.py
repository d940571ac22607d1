"""Gymnasium spaces from the suite's environment specs."""

import numpy as np
from gymnasium import spaces


def observation_space(spec: dict) -> spaces.Box:
    """The float32 Box of an env's observations (infinite bounds where the task has none)."""
    return spaces.Box(spec["observation_low"], spec["observation_high"], dtype=np.float32)


def action_space(spec: dict) -> spaces.Box:
    """The float32 Box of an env's actions, in the env's own units."""
    return spaces.Box(spec["action_low"], spec["action_high"], dtype=np.float32)
