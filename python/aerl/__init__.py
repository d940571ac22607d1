"""The AERL suite's environments under Gymnasium's API.

    import aerl
    env = aerl.make("LunarLanderContinuous-v3")          # a gymnasium.Env
    envs = aerl.make_vec("HopperBulletEnv-v0", 8, num_threads=2)  # a gymnasium.vector.VectorEnv
    policy = aerl.load_policy("runs/td3-Pendulum-v1-s0/best.ckpt")  # observations -> actions

Importing the package registers every environment with Gymnasium as "aerl/<id>", so
`gymnasium.make("aerl/Pendulum-v1")` and `gymnasium.make_vec("aerl/Pendulum-v1", 4,
vectorization_mode="vector_entry_point")` work too.
"""

import os
from pathlib import Path

# The vector env's OpenMP threads sleep when they wait rather than spin (unless the user chose):
# on a machine whose cores are all busy, spinning threads at the end of each step's parallel loop
# made 2 threads 3-24x slower than 1; sleeping costs a wake-up of microseconds per step. libgomp
# reads this when it is loaded, i.e. by the import of _aerl below.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import gymnasium  # noqa: E402

from . import _aerl  # noqa: E402
from ._seeds import check_seed  # noqa: E402
from .env import AerlEnv  # noqa: E402
from .policy import Policy, load_policy  # noqa: E402
from .vector_env import AerlVectorEnv  # noqa: E402

__all__ = ["AerlEnv", "AerlVectorEnv", "Policy", "data_dir", "env_ids", "load_policy", "make", "make_vec",
           "next_episode_seed"]

# An installed package ships its models, presets and policies in aerl/data/ and reads them there
# ($AERL_DATA_DIR still wins); imported from a build tree it has none and reads the source tree's.
_PACKAGE_DATA = Path(__file__).resolve().parent / "data"
if _PACKAGE_DATA.is_dir():
    _aerl.set_default_data_dir(os.fspath(_PACKAGE_DATA))


def data_dir() -> Path:
    """The data directory the environments and policies read (models, presets, policies)."""
    return Path(_aerl.data_dir())


def env_ids() -> list:
    """Every environment id, in the order `aerl envs` lists them."""
    return [spec["id"] for spec in _aerl.env_specs()]


def next_episode_seed(seed: int) -> int:
    """The seed of the episode a reset without a seed starts after the episode seeded `seed`."""
    return _aerl.next_episode_seed(check_seed(seed))


def make(env_id: str) -> AerlEnv:
    """A fresh `AerlEnv` of `env_id`; ValueError naming the known ids for an unknown one."""
    return AerlEnv(env_id)


def make_vec(env_id: str, num_envs: int, num_threads: int = 1) -> AerlVectorEnv:
    """`num_envs` copies of `env_id` stepped in up to `num_threads` C++ threads (see AerlVectorEnv)."""
    return AerlVectorEnv(env_id, num_envs, num_threads)


def _register_all():
    """Registers every environment with Gymnasium as "aerl/<id>".

    No `max_episode_steps` is registered: the env enforces its own limit, and Gymnasium would add a
    second TimeLimit wrapper that ends the episode at the same step."""
    for spec in _aerl.env_specs():
        name = "aerl/" + spec["id"]
        if name in gymnasium.registry:
            continue
        gymnasium.register(
            id=name,
            entry_point="aerl.env:AerlEnv",
            vector_entry_point="aerl.vector_env:AerlVectorEnv",
            reward_threshold=spec["reward_threshold"],
            kwargs={"env_id": spec["id"]},
        )


_register_all()
