"""TD3 and DDPG against PyTorch, numerically: `learner_update_dump` builds our learner from a seed
and a configuration and applies ActorCritic::update(batch) to random minibatches; the same
updates are made here with torch.nn (Linear, LayerNorm, ReLU/Tanh/ELU), F.mse_loss,
torch.optim.Adam with its defaults and clip_grad_norm_, from the same initial parameters and
batches, and every network's parameters after each update are compared.

Tolerance: float32 rounding, measured rather than guessed. Both sides compute in float32 and may
differ by rounding only (the order of the sums in the matrix products, fused multiply-adds,
libm's tanh and exp). The updates are made once more in float64 from the same start: that is the
exact result up to float32's own error. Per parameter tensor and update, PyTorch's float32
gradient differs from the float64 one by at most e; ours may differ by 4·e (another BLAS, other
summation orders). Adam maps a gradient error onto a parameter error that depends on the
gradient: tiny for a gradient well away from 0 (its step is ≈ ±lr whatever the rounding), up to
a whole step for a gradient within rounding of 0 (whose sign float32 cannot decide). So each
parameter's bound is the largest change of its float64 Adam path when each step's gradient moves
within ±4·e (a grid of offsets), plus 8 roundings (2⁻²⁴ relative) of the parameter and of its
move; a target network gets τ times its network's bound per Polyak update. Both PyTorch's
float32 run and ours must stay within it against float64 (PyTorch's run validates the bound),
and for all but 5% of each trained network's parameters the bound must be below 1% of the
parameter's move, so the check stays sharp: a wrong clip, γ, τ, delay or order of steps moves
parameters by far more (each was tried and caught).

One real difference was found, on our side, and fixed: core/adam.cc computed the bias corrections
1 − β^t as 1.0f − float(β^t), rounding β^t before the subtraction cancels it, where PyTorch computes
them in double; at t = 2, 1 − β2² was 0.00199896097 instead of 0.00199897428, so the second step was
3.4e-6 (relative) short, 60 times float32's rounding of the step. It computes them in double now.

TD3's target smoothing noise is drawn from our generator, which PyTorch cannot reproduce: the TD3
check runs with policy_noise = 0, so a' = clip(π'(s'), −1, 1) on both sides (the noise and its
clip are the only part of the update left unchecked).
"""

import subprocess

import numpy as np
import pytest
import torch
import torch.nn.functional as F
from torch import nn

from update_check import (assert_moved, assert_tight, build_mlp, check_updates, dump_binary,
                          flatten, run_dump)


class ReferenceLearner:
    """DDPG or TD3 in PyTorch as algos/actor_critic.cc, algos/td3.cc and algos/ddpg.cc define the
    update, on the initial parameters of a dump:

    - y = r + γ·not_done·min_i Q'_i(s', a') with a' = π'(s') (TD3: clipped to [−1, 1] after the
      smoothing noise, which is 0 here); computed once, before any critic moves;
    - each critic: one Adam step on mean((Q_i(s, a) − y)²), its own optimiser, the gradient's
      global L2 norm clipped to critic_max_grad_norm when that is > 0 (DDPG: 10);
    - then (DDPG every update, TD3 when the update count is a multiple of policy_delay) one Adam
      step of the actor on −mean Q_0(s, π(s)) through the critic just updated, and every target
      network ← τ·network + (1 − τ)·target.

    Every optimiser step's gradient (after clipping) is kept in `gradients`, keyed as the dump's
    networks ("actor", 0) and ("critics", i), with the update it belongs to.
    """

    def __init__(self, doc: dict, dtype: torch.dtype):
        self.algo, self.config, self.dtype = doc["algo"], doc["config"], dtype
        initial, actor_spec, critic_spec = doc["initial"], doc["actor_spec"], doc["critic_spec"]
        self.actor = build_mlp(actor_spec, initial["actor"], dtype)
        self.target_actor = build_mlp(actor_spec, initial["target_actor"], dtype)
        self.critics = [build_mlp(critic_spec, p, dtype) for p in initial["critics"]]
        self.target_critics = [build_mlp(critic_spec, p, dtype) for p in initial["target_critics"]]
        # Adam with PyTorch's own defaults (β 0.9, 0.999, ε 1e-8): ours claims to be that Adam.
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=self.config["actor_lr"])
        self.critic_opts = [torch.optim.Adam(c.parameters(), lr=self.config["critic_lr"]) for c in self.critics]
        self.updates = 0
        self.gradients = {("actor", 0): []} | {("critics", i): [] for i in range(len(self.critics))}
        self.critic_grad_norms = []  # per update, per critic: the gradient's norm before clipping
        self.soft_updates = []       # the updates that moved the targets
        self.nets = {("actor", 0): self.actor} | {("critics", i): c for i, c in enumerate(self.critics)}

    def tensor(self, rows) -> torch.Tensor:
        """A float32 batch field as a tensor of this learner's dtype (one sample per row)."""
        return torch.tensor(np.asarray(rows, dtype=np.float32)).to(self.dtype)

    def update(self, step: dict) -> None:
        """One update on the dump's update entry `step` (its batch: lists of samples)."""
        batch = step["batch"]
        self.updates += 1
        s, a, s2 = (self.tensor(batch[k]) for k in ("obs", "action", "next_obs"))
        r, not_done = self.tensor(batch["reward"])[:, None], self.tensor(batch["not_done"])[:, None]
        with torch.no_grad():
            next_action = self.target_actor(s2)
            if self.algo == "td3":
                next_action = next_action.clamp(-1.0, 1.0)
            next_input = torch.cat([s2, next_action], dim=1)
            q_next = torch.stack([t(next_input) for t in self.target_critics]).min(dim=0).values
            y = r + self.config["gamma"] * not_done * q_next
        norms = []
        for i, (critic, opt) in enumerate(zip(self.critics, self.critic_opts)):
            opt.zero_grad()
            F.mse_loss(critic(torch.cat([s, a], dim=1)), y).backward()
            max_norm = self.config["critic_max_grad_norm"]
            total = torch.nn.utils.clip_grad_norm_(critic.parameters(), max_norm if max_norm > 0 else float("inf"))
            norms.append(float(total))
            self.gradients[("critics", i)].append((self.updates, flatten(critic, grads=True)))
            opt.step()
        self.critic_grad_norms.append(norms)
        if self.algo == "ddpg" or self.updates % self.config["policy_delay"] == 0:
            self.actor_opt.zero_grad()
            (-self.critics[0](torch.cat([s, self.actor(s)], dim=1)).mean()).backward()
            self.gradients[("actor", 0)].append((self.updates, flatten(self.actor, grads=True)))
            self.actor_opt.step()
            tau = self.config["tau"]
            with torch.no_grad():
                for target, net in [(self.target_actor, self.actor), *zip(self.target_critics, self.critics)]:
                    for tp, p in zip(target.parameters(), net.parameters()):
                        tp.copy_(tau * p + (1.0 - tau) * tp)
            self.soft_updates.append(self.updates)

    def parameters(self) -> dict:
        """Every network's parameters, keyed as `gradients` and ("target_actor", 0), ("target_critics", i)."""
        out = {("actor", 0): flatten(self.actor), ("target_actor", 0): flatten(self.target_actor)}
        for i, (c, t) in enumerate(zip(self.critics, self.target_critics)):
            out[("critics", i)], out[("target_critics", i)] = flatten(c), flatten(t)
        return out


def check_learner(doc: dict):
    """check_updates() for a TD3 or DDPG dump; returns its measurements and the float32 reference."""
    ref32, ref64 = ReferenceLearner(doc, torch.float32), ReferenceLearner(doc, torch.float64)
    config = doc["config"]
    optimisers = {"actor": (config["actor_lr"], 1e-8), "critics": (config["critic_lr"], 1e-8)}
    targets = {("target_actor", 0): ("actor", 0)} | {
        ("target_critics", i): ("critics", i) for i in range(len(ref64.critics))}
    return check_updates(doc, ref32, ref64, optimisers, targets, config["tau"]), ref32


@pytest.fixture(scope="module")
def td3_doc(tmp_path_factory) -> dict:
    """Two TD3 updates with its reference settings (256-256, Adam 3e-4, γ 0.99, τ 0.005, delay 2,
    batch 256) and policy_noise = 0."""
    doc = run_dump(tmp_path_factory.mktemp("td3"), "--algo", "td3", "--seed", "3", "--updates", "2",
                   "--set", "policy_noise=0")
    assert doc["config"]["policy_noise"] == 0 and doc["config"]["policy_delay"] == 2
    return doc


@pytest.fixture(scope="module")
def ddpg_doc(tmp_path_factory) -> dict:
    """Two DDPG updates as ERL runs it (128-128 tanh actor with layer norm and 400-300 ELU critic
    with layer norm on its second layer, critic gradient clipped at norm 10, τ 0.001, batch 128),
    on rewards of std 100, which make the critic's gradient norm exceed 10 so that the clip is what
    is compared."""
    doc = run_dump(tmp_path_factory.mktemp("ddpg"), "--algo", "ddpg", "--seed", "4", "--updates", "2",
                   "--reward-std", "100")
    assert doc["config"]["critic_max_grad_norm"] == 10
    assert doc["actor_spec"]["layer_norm"] == [True, True]
    assert doc["critic_spec"]["layer_norm"] == [False, True]
    assert doc["critic_spec"]["hidden"] == "elu" and doc["actor_spec"]["hidden"] == "tanh"
    return doc


def test_td3_two_updates_match_pytorch(td3_doc):
    """TD3: the first update moves only the critics, the second the critics, then the actor and
    every target; all match PyTorch's."""
    measured, _ = check_learner(td3_doc)
    lr, tau = td3_doc["config"]["critic_lr"], td3_doc["config"]["tau"]
    assert_tight(measured, ("critics[0]", "critics[1]"))
    assert_tight(measured[1:], ("actor[0]",))
    for c in ("critics[0]", "critics[1]"):
        assert_moved(measured, c, 1, 0.5 * lr)
    for net in ("actor[0]", "target_actor[0]", "target_critics[0]", "target_critics[1]"):
        assert measured[0][net][2] == 0, f"{net} moved in the first update (policy_delay 2)"
        assert_moved(measured, net, 2, 0.5 * tau * lr if net.startswith("target") else 0.5 * lr)


def test_ddpg_two_updates_match_pytorch(ddpg_doc):
    """DDPG: every update moves the critic (clipped), the actor and the targets; all match
    PyTorch's."""
    config = ddpg_doc["config"]
    measured, ref = check_learner(ddpg_doc)
    assert all(n[0] > config["critic_max_grad_norm"] for n in ref.critic_grad_norms), ref.critic_grad_norms
    assert_tight(measured, ("critics[0]", "actor[0]"))
    for net, lr in (("critics[0]", config["critic_lr"]), ("actor[0]", config["actor_lr"])):
        assert_moved(measured, net, 1, 0.5 * lr)
    for net in ("target_actor[0]", "target_critics[0]"):
        assert_moved(measured, net, 1, 0.5 * config["tau"] * config["actor_lr"])


def test_dump_refuses_bad_input(tmp_path):
    """An unknown learner or config key is refused with exit code 2 and one line naming it."""
    for args, word in ((["--algo", "sax"], "sax"), (["--algo", "td3", "--set", "policy_nois=0"], "policy_nois")):
        r = subprocess.run([str(dump_binary()), *args, "--out", str(tmp_path / "x.json")],
                           capture_output=True, text=True)
        assert r.returncode == 2 and word in r.stderr and r.stderr.count("\n") == 1, (r.returncode, r.stderr)
