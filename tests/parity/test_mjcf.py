"""Every model file in data/models/ is valid MJCF: MuJoCo loads it unchanged, also when its compiler
says autolimits="false" (the default of MuJoCo before 2.3.3, which refuses a `range` without
`limited` and a `ctrlrange` without `ctrllimited`), and reads the same joints, limits and motors
as our loader does (its PyBullet reading of `limited` and `ctrllimited`)."""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from conftest import aerl_binary  # noqa: E402

DATA_DIR = Path(os.environ.get("AERL_DATA_DIR") or Path(__file__).resolve().parents[2] / "data")
MODELS = sorted((DATA_DIR / "models").glob("*.xml"))


def mujoco_module():
    """The mujoco package (a missing one is a failure, not a skip)."""
    try:
        import mujoco
    except ImportError as e:
        pytest.fail(f"the reference mujoco package cannot be imported: {e}")
    return mujoco


def test_there_are_models():
    """The data directory holds the five robots."""
    assert len(MODELS) == 5, f"expected 5 model files in {DATA_DIR / 'models'}, found {MODELS}"


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_mujoco_loads_the_file_unchanged(path):
    """MuJoCo compiles the file as it is."""
    mujoco = mujoco_module()
    try:
        mujoco.MjModel.from_xml_path(str(path))
    except ValueError as e:
        pytest.fail(f"{path.name}: MuJoCo {mujoco.__version__} refuses it: {e}")


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_mujoco_without_autolimits_loads_it_too(path):
    """With autolimits="false" MuJoCo needs every limited and ctrllimited said explicitly."""
    mujoco = mujoco_module()
    text = path.read_text()
    strict, count = re.subn(r"<compiler ", '<compiler autolimits="false" ', text, count=1)
    assert count == 1, f"{path.name}: no <compiler> element"
    try:
        mujoco.MjModel.from_xml_string(strict)
    except ValueError as e:
        pytest.fail(f"{path.name} with autolimits=\"false\": MuJoCo refuses it: {e}")


@pytest.mark.parametrize("path", MODELS, ids=lambda p: p.name)
def test_mujoco_reads_the_joints_limits_and_motors_we_read(path):
    """Joint names, which joints are limited and their ranges, and the motors' joints, gears and
    control ranges are the same in MuJoCo's compiled model and in our reading (as listed by
    `aerl describe --json`, which prints our loader's joints)."""
    mujoco = mujoco_module()
    m = mujoco.MjModel.from_xml_path(str(path))
    ids = {"half_cheetah.xml": "HalfCheetahBulletEnv-v0", "hopper.xml": "HopperBulletEnv-v0",
           "walker2d.xml": "Walker2DBulletEnv-v0", "ant.xml": "AntBulletEnv-v0",
           "swimmer.xml": "SwimmerBulletEnv-v0"}
    out = subprocess.run([str(aerl_binary()), "describe", "--env", ids[path.name], "--json"],
                         check=True, capture_output=True, text=True).stdout
    ours = {j["name"]: j for j in json.loads(out)["joints"]}
    for j in range(m.njnt):
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j)
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
            continue
        assert name in ours, f"{path.name}: MuJoCo's joint {name} is not among ours {sorted(ours)}"
        limited = bool(m.jnt_limited[j])
        assert limited == (ours[name]["range"] is not None), (
            f"{path.name}: joint {name} limited {limited} in MuJoCo, range {ours[name]['range']} in ours")
        if limited:
            # We read ranges in single precision, as PyBullet does; MuJoCo in double.
            np.testing.assert_allclose(ours[name]["range"], m.jnt_range[j], rtol=1e-6, atol=1e-7,
                                       err_msg=f"{path.name}: range of joint {name}")
    for a in range(m.nu):
        joint = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, m.actuator_trnid[a, 0])
        assert m.actuator_ctrllimited[a], f"{path.name}: motor {a} on {joint} is not ctrllimited in MuJoCo"
        np.testing.assert_allclose(m.actuator_ctrlrange[a], [-1, 1],
                                   err_msg=f"{path.name}: ctrlrange of the motor on {joint}")
        assert ours[joint]["action"] == a, (
            f"{path.name}: MuJoCo's motor {a} drives {joint}, ours drives it as action {ours[joint]['action']}")
        assert ours[joint]["torque_scale"] == pytest.approx(m.actuator_gear[a, 0]), (
            f"{path.name}: gear of the motor on {joint}: MuJoCo {m.actuator_gear[a, 0]}, "
            f"ours {ours[joint]['torque_scale']}")
