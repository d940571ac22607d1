"""The seed of each episode: the one reset was given, else the one that follows the previous
episode's (`next_episode_seed`)."""

import numpy as np

from . import _aerl


def check_seed(seed) -> int:
    """`seed` as an int in [0, 2**64); TypeError or ValueError otherwise."""
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"seed must be an int or None, got {type(seed).__name__}")
    if not 0 <= int(seed) < 2**64:
        raise ValueError(f"seed must be in [0, 2**64), got {seed}")
    return int(seed)


def next_seed(seed, previous, rng: np.random.Generator) -> int:
    """The seed of the episode a reset with `seed` (an int or None) starts: `seed` when given,
    else the one that follows the `previous` episode's (unrelated for nearby seeds, so that envs
    seeded s and s + 1 do not replay each other's episodes, as they would under a +1 rule), else
    (no episode yet) a seed drawn from `rng`."""
    if seed is not None:
        return check_seed(seed)
    if previous is None:
        return int(rng.integers(0, 2**63))
    return _aerl.next_episode_seed(previous)
