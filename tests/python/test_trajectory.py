"""For a seed, the Python env fed a trace's actions gives exactly the trajectory of
`aerl rollout --trace`: every observation, reward and end flag, over two episodes (rollout's
seeds s and s + 1)."""

import numpy as np
import pytest

import aerl
from conftest import rollout_trace


@pytest.mark.parametrize("env_id", aerl.env_ids())
def test_python_env_replays_the_rollout_trace_exactly(tmp_path, env_id):
    seed = 7
    trace = rollout_trace(tmp_path, env_id, seed, episodes=2)
    env = aerl.make(env_id)
    for episode in (0, 1):
        rows = np.flatnonzero(trace["episode"] == episode)
        obs, _ = env.reset(seed=seed + episode)
        for k, row in enumerate(rows):
            np.testing.assert_array_equal(obs, trace["obs"][row], err_msg=f"episode {episode} step {k}")
            obs, reward, terminated, truncated, _ = env.step(trace["action"][row])
            assert reward == trace["reward"][row], f"episode {episode} step {k}"
            assert (terminated, truncated) == (trace["terminated"][row], trace["truncated"][row])
        assert terminated or truncated
