"""aerl.make and the Gymnasium registration: the API checker on every env, seeds, spaces, errors."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import aerl

IDS = aerl.env_ids()


def test_every_registry_id_is_listed():
    assert len(IDS) == 15 and "Pendulum-v1" in IDS and "SwimmerBulletEnv-v0" in IDS and "Ant-v5" in IDS


@pytest.mark.parametrize("env_id", IDS)
def test_check_env_passes(env_id):
    env = aerl.make(env_id)
    assert isinstance(env, gymnasium.Env)
    check_env(env, skip_render_check=True)


@pytest.mark.parametrize("env_id", IDS)
def test_gymnasium_make_builds_the_registered_env(env_id):
    env = gymnasium.make("aerl/" + env_id)
    assert isinstance(env.unwrapped, aerl.AerlEnv) and env.unwrapped.env_id == env_id
    obs, info = env.reset(seed=3)
    ref, _ = aerl.make(env_id).reset(seed=3)
    np.testing.assert_array_equal(obs, ref)
    assert env.spec.reward_threshold == aerl.make(env_id).reward_threshold


def test_spaces_and_dtypes_follow_the_spec():
    env = aerl.make("LunarLanderContinuous-v3")
    assert env.observation_space.shape == (8,) and env.action_space.shape == (2,)
    assert env.observation_space.dtype == np.float32 and env.action_space.dtype == np.float32
    np.testing.assert_array_equal(env.action_space.low, [-1, -1])
    assert env.max_episode_steps == 1000 and env.reward_threshold == 200
    obs, info = env.reset(seed=0)
    assert obs.dtype == np.float32 and obs.shape == (8,) and obs.strides == (4,) and info == {}
    assert len(set(obs.tolist())) > 1  # every element its own (not one value broadcast)
    obs, reward, terminated, truncated, info = env.step(np.zeros(2, np.float32))
    assert obs.dtype == np.float32 and isinstance(reward, float)
    assert terminated is False and truncated is False


def test_pendulum_box_is_in_its_own_units():
    env = aerl.make("Pendulum-v1")
    np.testing.assert_array_equal(env.action_space.high, [2.0])


def test_reset_without_seed_continues_with_the_next_episode_seed():
    env = aerl.make("Pendulum-v1")
    env.reset(seed=41)
    second, _ = env.reset()
    assert env.episode_seed == aerl.next_episode_seed(41) != 42
    np.testing.assert_array_equal(second, aerl.make("Pendulum-v1").reset(seed=env.episode_seed)[0])


def test_envs_seeded_one_apart_share_no_episode():
    # Under a +1 rule the env seeded 42 would replay the other's episodes one behind.
    seeds = []
    for first in (41, 42):
        env = aerl.make("Pendulum-v1")
        env.reset(seed=first)
        played = {env.episode_seed}
        for _ in range(100):
            env.reset()
            played.add(env.episode_seed)
        seeds.append(played)
    assert len(seeds[0]) == len(seeds[1]) == 101
    assert not seeds[0] & seeds[1]


def test_first_reset_without_seed_draws_one():
    a, b = aerl.make("Pendulum-v1"), aerl.make("Pendulum-v1")
    a.reset()
    b.reset()
    assert a.episode_seed != b.episode_seed


def test_time_limit_truncates_with_its_cause():
    env = aerl.make("Pendulum-v1")
    env.reset(seed=0)
    for t in range(200):
        _, _, terminated, truncated, info = env.step(np.zeros(1, np.float32))
        if t < 199:
            assert not truncated and info == {}
    assert truncated and not terminated and info == {"truncation": "time_limit"}


def test_unknown_id_is_a_value_error_naming_the_known_ones():
    with pytest.raises(ValueError, match="Nope-v0.*Pendulum-v1"):
        aerl.make("Nope-v0")


def test_wrong_action_shape_is_a_value_error():
    env = aerl.make("LunarLanderContinuous-v3")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"LunarLanderContinuous-v3: action has 3 elements, expected 2"):
        env.step(np.zeros(3, np.float32))
    with pytest.raises(ValueError, match=r"action has shape \(2, 1\), expected \(2,\)"):
        env.step(np.zeros((2, 1), np.float32))


def test_nan_action_is_a_value_error():
    env = aerl.make("HopperBulletEnv-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"HopperBulletEnv-v0: action\[1\] is nan, expected a finite value"):
        env.step(np.array([0.0, np.nan, 0.0], np.float32))


def test_step_after_the_end_is_a_runtime_error():
    env = aerl.make("Pendulum-v1")
    with pytest.raises(RuntimeError, match="no running episode"):
        env.step(np.zeros(1, np.float32))


def test_float64_and_list_actions_are_converted():
    a, b = aerl.make("Pendulum-v1"), aerl.make("Pendulum-v1")
    a.reset(seed=5)
    b.reset(seed=5)
    np.testing.assert_array_equal(a.step([0.5])[0], b.step(np.array([0.5], np.float32))[0])


def test_bad_seed_is_refused():
    env = aerl.make("Pendulum-v1")
    with pytest.raises(ValueError, match="seed must be in"):
        env.reset(seed=-1)
    with pytest.raises(TypeError, match="seed must be an int"):
        env.reset(seed=1.5)


def test_render_says_what_to_use_instead():
    with pytest.raises(NotImplementedError, match="does not render.*aerl rollout --env Pendulum-v1 --trace FILE"):
        aerl.make("Pendulum-v1").render()
