"""`pip install .` builds the package from the source tree into a new venv, and the installed
package runs on its own: its data (models, presets, policies) is the copy inside it, not the source
tree's, and a Bullet env, a shipped policy and the threaded vector env work from it."""

import os
import subprocess
import sys
import textwrap
from pathlib import Path

SOURCE = Path(os.environ.get("AERL_SOURCE_DIR", Path(__file__).resolve().parents[2]))

CHECK = textwrap.dedent("""
    import sys, numpy as np, aerl
    from pathlib import Path
    package = Path(aerl.__file__).resolve().parent
    assert aerl.data_dir() == package / "data", aerl.data_dir()
    for name in ("models/half_cheetah.xml", "presets/td3.yml", "policies/LunarLanderContinuous-v3.ckpt"):
        assert (aerl.data_dir() / name).is_file(), name
    env = aerl.make("HalfCheetahBulletEnv-v0")  # reads its model from the data directory
    obs, _ = env.reset(seed=0)
    assert obs.shape == (26,)
    policy = aerl.load_policy(aerl.data_dir() / "policies" / "LunarLanderContinuous-v3.ckpt",
                              env="LunarLanderContinuous-v3")
    envs = aerl.make_vec("LunarLanderContinuous-v3", 2, num_threads=2)
    obs, _ = envs.reset(seed=0)
    for _ in range(50):
        obs, *_ = envs.step(policy(obs))
    print("installed", package)
""")


def run(cmd, **kw):
    """Runs `cmd`, failing with its output when it fails."""
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))} failed:\n{r.stdout[-4000:]}\n{r.stderr[-4000:]}"
    return r


def test_pip_install_builds_a_self_contained_package(tmp_path):
    venv = tmp_path / "venv"
    run([sys.executable, "-m", "venv", venv])
    python = venv / "bin" / "python"
    run([python, "-m", "pip", "install", "-q", "--disable-pip-version-check", SOURCE])
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "AERL_DATA_DIR")}
    r = run([python, "-c", CHECK], cwd=tmp_path, env=env)
    assert "installed" in r.stdout and str(venv) in r.stdout
