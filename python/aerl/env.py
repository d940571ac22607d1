"""One environment of the suite as a `gymnasium.Env`."""

import gymnasium

from . import _aerl
from ._seeds import check_seed, next_seed
from ._spaces import action_space, observation_space


class AerlEnv(gymnasium.Env):
    """An environment of the suite (`aerl.env_ids()`) under Gymnasium's API.

    Observations are float32 arrays the C++ env writes directly (a new array every step); actions
    are converted to float32 (without a copy when they already are C-contiguous float32) and are in
    the env's own Box units. The time limit is the env's own (`spec.max_episode_steps`): a step at
    the limit returns `truncated=True`, with `info["truncation"]` naming the cause ("time_limit",
    "non_finite" for a simulation that blew up, or "unstable" for a step MuJoCo warned about). `reset(seed=s)` starts the episode
    `aerl rollout --seed s` runs; a reset without a seed starts the episode of
    `aerl.next_episode_seed(previous seed)` (unrelated to the episodes after nearby seeds, as
    Gymnasium's own resets continue a stream), the very first one a seed drawn from OS entropy.
    """

    metadata = {"render_modes": []}

    def __init__(self, env_id: str, render_mode=None):
        """Builds environment `env_id`; ValueError naming the known ids for an unknown one."""
        if render_mode is not None:
            raise ValueError(f"{env_id}: render_mode {render_mode!r} is not supported (no rendering)")
        self._env = _aerl.Env(env_id)
        self.env_id = env_id
        spec = self._env.spec
        self.observation_space = observation_space(spec)
        self.action_space = action_space(spec)
        self.max_episode_steps = spec["max_episode_steps"]
        self.reward_threshold = spec["reward_threshold"]
        self._seed = None

    @property
    def episode_seed(self):
        """The seed of the running episode (None before the first reset)."""
        return self._seed

    def reset(self, *, seed=None, options=None):
        """Starts an episode (see the class doc for its seed); returns (observation, {})."""
        if seed is not None:
            seed = check_seed(seed)
        super().reset(seed=seed)
        self._seed = next_seed(seed, self._seed, self.np_random)
        observation = self._env.reset(self._seed)
        return observation, {}

    def step(self, action):
        """Applies `action`; returns (observation, reward, terminated, truncated, info).

        ValueError for an action of the wrong shape or with a NaN or infinite element,
        RuntimeError when no episode is running (before reset, after its end)."""
        observation, reward, terminated, truncated, cause = self._env.step(action)
        return observation, reward, terminated, truncated, ({"truncation": cause} if cause else {})

    def render(self):
        """There is no rendering: raises NotImplementedError saying what to use instead."""
        raise NotImplementedError(
            f"{self.env_id}: AerlEnv does not render; to watch an episode, run the reference env "
            f"(gymnasium.make(..., render_mode='human'), PyBullet's for the Bullet robots) with the same "
            f"actions, or record its states with `aerl rollout --env {self.env_id} --trace FILE`")

    def __repr__(self):
        return f"AerlEnv({self.env_id!r})"
