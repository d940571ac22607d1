"""N environments of one id stepped in C++ threads, as a `gymnasium.vector.VectorEnv`."""

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from . import _aerl
from ._seeds import check_seed, next_seed
from ._spaces import action_space, observation_space


class AerlVectorEnv(VectorEnv):
    """`num_envs` copies of one environment, stepped together by an OpenMP loop of up to
    `num_threads` threads with the GIL released (each sub-env is stepped by one thread and touches
    nothing shared, so results do not depend on `num_threads`).

    Autoreset is Gymnasium's default NEXT_STEP mode: the step after a sub-env's episode ended
    ignores its action and returns its reset observation, reward 0 and no end. Seeds are those
    Gymnasium's vector envs assign: `reset(seed=s)` seeds sub-env i with s + i, a list seeds each;
    a sub-env reset without a seed (by `reset()` or autoreset) takes `aerl.next_episode_seed` of
    its previous seed, as `aerl.make(id)` does, so sub-env i follows exactly `aerl.make(id)` reset
    with seed s + i, and no two sub-envs replay each other's episodes.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, env_id: str, num_envs: int, num_threads: int = 1):
        """ValueError for an unknown id, num_envs < 1 or num_threads < 1."""
        self._env = _aerl.VectorEnv(env_id, int(num_envs), int(num_threads))
        self.env_id = env_id
        self.num_envs = self._env.num_envs
        self.num_threads = self._env.num_threads
        spec = self._env.spec
        self.single_observation_space = observation_space(spec)
        self.single_action_space = action_space(spec)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)

    def reset(self, *, seed=None, options=None):
        """Resets every sub-env (see the class doc for the seeds); returns (observations, {})."""
        if seed is None or isinstance(seed, (int, np.integer)):
            seeds = [None if seed is None else check_seed(seed) + i for i in range(self.num_envs)]
            super().reset(seed=None if seed is None else int(seed))
        else:
            seeds = [None if s is None else check_seed(s) for s in seed]
            if len(seeds) != self.num_envs:
                raise ValueError(f"{len(seeds)} seeds for {self.num_envs} sub-environments")
        previous = self._env.seeds  # each sub-env's current episode seed (None before a reset)
        resolved = [next_seed(x, p, self.np_random) for x, p in zip(seeds, previous)]
        return self._env.reset(resolved), {}

    @property
    def episode_seeds(self):
        """The seed of each sub-env's running episode (None before the first reset)."""
        return self._env.seeds

    def step(self, actions):
        """Steps every sub-env; returns (observations, rewards, terminations, truncations, {}).

        ValueError, naming the sub-env, for actions of the wrong shape or with a NaN or infinite
        element (then no sub-env moves)."""
        observations, rewards, terminations, truncations = self._env.step(actions)
        return observations, rewards, terminations, truncations, {}

    def render(self):
        """There is no rendering: raises NotImplementedError saying what to use instead."""
        raise NotImplementedError(
            f"{self.env_id}: AerlVectorEnv does not render; record an episode's states with "
            f"`aerl rollout --env {self.env_id} --trace FILE`, or run the reference env with "
            f"render_mode='human'")

    def __repr__(self):
        return f"AerlVectorEnv({self.env_id!r}, num_envs={self.num_envs}, num_threads={self.num_threads})"
