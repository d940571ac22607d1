"""aerl.load_policy: a checkpoint acts in Python exactly as in `aerl rollout --policy`, the
checkpoint (or, for version 1, its run directory) tells its env, and bad input is refused with our
messages."""

import subprocess

import numpy as np
import pytest

import aerl
from conftest import aerl_binary, rollout_trace


def test_shipped_checkpoint_acts_as_in_rollout(tmp_path):
    env_id = "LunarLanderContinuous-v3"
    checkpoint = aerl.data_dir() / "policies" / f"{env_id}.ckpt"
    trace = rollout_trace(tmp_path, env_id, seed=3, episodes=1, policy=str(checkpoint))
    policy = aerl.load_policy(checkpoint, env=env_id)
    assert policy.env_id == env_id
    env = aerl.make(env_id)
    obs, _ = env.reset(seed=3)
    for row in range(len(trace["reward"])):
        np.testing.assert_array_equal(obs, trace["obs"][row])
        action = policy(obs)
        assert action.dtype == np.float32
        np.testing.assert_array_equal(action, trace["action"][row], err_msg=f"step {row}")
        obs, reward, *_ = env.step(action)
        assert reward == trace["reward"][row]
    batch = trace["obs"][:5]
    np.testing.assert_array_equal(policy(batch), trace["action"][:5])


def test_run_directory_tells_the_env(tmp_path):
    run = tmp_path / "run"
    subprocess.run([str(aerl_binary()), "train", "--algo", "td3", "--env", "Pendulum-v1", "--steps", "200",
                    "--eval-every", "200", "--set", "random_steps=100", "--set", "learning_starts=100",
                    "--set", "batch_size=16", "--set", "actor_hidden=[8, 8]", "--out", str(run)],
                   check=True, capture_output=True, text=True)
    policy = aerl.load_policy(run / "best.ckpt")
    assert policy.env_id == "Pendulum-v1"
    action = policy(np.zeros(3, np.float32))
    assert action.shape == (1,) and -2.0 <= action[0] <= 2.0


def test_named_policies_of_rollout(tmp_path):
    heuristic = aerl.load_policy("heuristic", env=aerl.make("BipedalWalker-v3"))
    trace = rollout_trace(tmp_path, "BipedalWalker-v3", seed=0, episodes=1, policy="heuristic")
    heuristic.reset(0)
    np.testing.assert_array_equal(heuristic(trace["obs"][0]), trace["action"][0])
    np.testing.assert_array_equal(aerl.load_policy("zero", env="Pendulum-v1")(np.ones(3, np.float32)), [0.0])


def test_the_checkpoint_tells_the_env_and_force_takes_another(tmp_path):
    checkpoint = aerl.data_dir() / "policies" / "LunarLanderContinuous-v3.ckpt"
    assert aerl.load_policy(checkpoint).env_id == "LunarLanderContinuous-v3"
    with pytest.raises(ValueError, match="trained on LunarLanderContinuous-v3, not BipedalWalker-v3; pass force=True"):
        aerl.load_policy(checkpoint, env="BipedalWalker-v3")
    with pytest.raises(ValueError, match="policy network maps 8 → 2, the environment needs 24 → 4"):
        aerl.load_policy(checkpoint, env="BipedalWalker-v3", force=True)


def test_bad_input_is_refused(tmp_path):
    checkpoint = aerl.data_dir() / "policies" / "LunarLanderContinuous-v3.ckpt"
    with pytest.raises(ValueError, match="policy file '.*missing.ckpt' not found"):
        aerl.load_policy(tmp_path / "missing.ckpt")
    with pytest.raises(ValueError, match="load_policy\\('heuristic'\\): pass env=ID"):
        aerl.load_policy("heuristic")
    with pytest.raises(ValueError, match="policy network maps 8 → 2, the environment needs 3 → 1"):
        aerl.load_policy(checkpoint, env="Pendulum-v1", force=True)
    with pytest.raises(ValueError, match="policy file '.*missing.ckpt' not found"):
        aerl.load_policy(tmp_path / "missing.ckpt", env="Pendulum-v1")
    with pytest.raises(ValueError, match="unknown policy 'clever'"):
        aerl.load_policy("clever", env="Pendulum-v1")
    broken = tmp_path / "broken.ckpt"
    broken.write_bytes(b"not a checkpoint")
    with pytest.raises(RuntimeError, match="broken.ckpt"):
        aerl.load_policy(broken, env="Pendulum-v1")
    with pytest.raises(ValueError, match=r"observations have shape \(4,\), expected \(8,\)"):
        aerl.load_policy(checkpoint, env="LunarLanderContinuous-v3")(np.zeros(4, np.float32))
