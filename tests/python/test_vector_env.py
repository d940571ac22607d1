"""aerl.make_vec equals N single envs stepped in order, for 1 and 2 threads, NEXT_STEP autoreset and
Gymnasium's seeds included."""

import gymnasium
import numpy as np
import pytest

import aerl


def singles_reference(env_id, seed, actions):
    """What N aerl.make envs give for `actions` (steps × N × act), with NEXT_STEP autoreset done by
    hand: the step after an episode's end resets (reset() without a seed), reward 0, no end."""
    n = actions.shape[1]
    envs = [aerl.make(env_id) for _ in range(n)]
    obs = [env.reset(seed=seed + i)[0] for i, env in enumerate(envs)]
    ended = [False] * n
    out = [(np.stack(obs), None, None, None)]
    for step_actions in actions:
        rows = []
        for i, env in enumerate(envs):
            if ended[i]:
                rows.append((env.reset()[0], 0.0, False, False))
                ended[i] = False
            else:
                o, r, term, trunc, _ = env.step(step_actions[i])
                ended[i] = term or trunc
                rows.append((o, r, term, trunc))
        out.append(tuple(np.array(c) for c in zip(*rows)))
    return out


@pytest.mark.parametrize("num_threads", [1, 2])
@pytest.mark.parametrize("env_id,steps", [("Pendulum-v1", 450), ("HopperBulletEnv-v0", 120),
                                          ("LunarLanderContinuous-v3", 250)])
def test_vector_env_equals_single_envs(env_id, steps, num_threads):
    n, seed = 3, 11
    envs = aerl.make_vec(env_id, n, num_threads=num_threads)
    rng = np.random.default_rng(0)
    space = envs.single_action_space
    actions = rng.uniform(space.low, space.high, size=(steps, n, space.shape[0])).astype(np.float32)
    expected = singles_reference(env_id, seed, actions)
    obs, info = envs.reset(seed=seed)
    assert info == {} and envs.episode_seeds == [seed, seed + 1, seed + 2]
    np.testing.assert_array_equal(obs, expected[0][0])
    ends = 0
    for t, step_actions in enumerate(actions):
        obs, rewards, terminations, truncations, _ = envs.step(step_actions)
        e_obs, e_rew, e_term, e_trunc = expected[t + 1]
        np.testing.assert_array_equal(obs, e_obs, err_msg=f"step {t}")
        np.testing.assert_array_equal(rewards, e_rew, err_msg=f"step {t}")
        np.testing.assert_array_equal(terminations, e_term, err_msg=f"step {t}")
        np.testing.assert_array_equal(truncations, e_trunc, err_msg=f"step {t}")
        ends += int(np.sum(terminations | truncations))
    assert ends >= n  # autoreset was exercised


def test_vector_api_follows_gymnasium():
    envs = aerl.make_vec("HalfCheetahBulletEnv-v0", 4, num_threads=2)
    assert isinstance(envs, gymnasium.vector.VectorEnv)
    assert envs.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.NEXT_STEP
    assert envs.observation_space.shape == (4, 26) and envs.action_space.shape == (4, 6)
    obs, _ = envs.reset(seed=[5, 6, 7, 8])
    assert obs.dtype == np.float32 and obs.strides == (26 * 4, 4) and obs in envs.observation_space
    obs, rewards, terminations, truncations, infos = envs.step(envs.action_space.sample())
    assert rewards.dtype == np.float64 and terminations.dtype == np.bool_ and truncations.dtype == np.bool_
    assert rewards.strides == (8,) and terminations.strides == (1,) and len(set(rewards.tolist())) == 4
    assert infos == {}


def test_gymnasium_make_vec_uses_the_vector_entry_point():
    envs = gymnasium.make_vec("aerl/Pendulum-v1", num_envs=2, vectorization_mode="vector_entry_point")
    assert isinstance(envs.unwrapped, aerl.AerlVectorEnv) and envs.num_envs == 2


def test_reset_without_seed_continues_each_sub_env():
    envs = aerl.make_vec("Pendulum-v1", 2)
    envs.reset(seed=20)
    obs, _ = envs.reset()
    assert envs.episode_seeds == [aerl.next_episode_seed(20), aerl.next_episode_seed(21)]
    np.testing.assert_array_equal(obs[1], aerl.make("Pendulum-v1").reset(seed=envs.episode_seeds[1])[0])


def test_sub_envs_share_no_episode():
    # Seeded 5, 6, 7: under a +1 autoreset each would replay its neighbour's episodes one behind.
    envs = aerl.make_vec("Pendulum-v1", 3)
    envs.reset(seed=5)
    played = [{s} for s in envs.episode_seeds]
    actions = np.zeros((3, 1), dtype=np.float32)
    for _ in range(10 * 201):  # ten 200-step episodes each, and the autoreset steps
        envs.step(actions)
        for i, s in enumerate(envs.episode_seeds):
            played[i].add(s)
    assert all(len(p) == 11 for p in played)
    assert not (played[0] & played[1]) and not (played[1] & played[2]) and not (played[0] & played[2])


def test_bad_actions_name_the_sub_env_and_move_nothing():
    envs = aerl.make_vec("Pendulum-v1", 3, num_threads=2)
    envs.reset(seed=0)
    actions = np.zeros((3, 1), np.float32)
    actions[2, 0] = np.inf
    with pytest.raises(ValueError, match=r"sub-env 2: Pendulum-v1: action\[0\] is inf"):
        envs.step(actions)
    with pytest.raises(ValueError, match=r"actions have shape \(3,\), expected \(3, 1\)"):
        envs.step(np.zeros(3, np.float32))
    obs, *_ = envs.step(np.zeros((3, 1), np.float32))
    singles = [aerl.make("Pendulum-v1") for _ in range(3)]
    for i, env in enumerate(singles):
        env.reset(seed=i)
        np.testing.assert_array_equal(obs[i], env.step(np.zeros(1, np.float32))[0])


def test_bad_sizes_are_refused():
    with pytest.raises(ValueError, match="num_envs is 0"):
        aerl.make_vec("Pendulum-v1", 0)
    with pytest.raises(ValueError, match="num_threads is 0"):
        aerl.make_vec("Pendulum-v1", 2, num_threads=0)
    with pytest.raises(ValueError, match="Nope-v0"):
        aerl.make_vec("Nope-v0", 2)
    with pytest.raises(RuntimeError, match="before reset"):
        aerl.make_vec("Pendulum-v1", 2).step(np.zeros((2, 1), np.float32))


def test_seed_lists_are_checked():
    envs = aerl.make_vec("Pendulum-v1", 2)
    with pytest.raises(ValueError, match="3 seeds for 2 sub-environments"):
        envs.reset(seed=[1, 2, 3])
    with pytest.raises(ValueError, match="seed must be in"):
        envs.reset(seed=[1, -2])
    envs.reset(seed=[4, None])
    assert envs.episode_seeds[0] == 4
