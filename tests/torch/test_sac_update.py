"""SAC against PyTorch and against Stable-Baselines3's own SAC.train(), numerically.

`learner_update_dump --algo sac` builds our learner (algos/sac.cc) and applies updates to random
minibatches, writing the parameters, log α and the standard normal draws of each update. The same
updates are made here twice: by a PyTorch learner written after Stable-Baselines3's sac.py train()
(in float32 and float64, the bound of update_check.py), and by Stable-Baselines3 itself — its SAC
model given our initial weights, its replay buffer's sample() returning the dump's batch and
torch.distributions.Normal.rsample() returning μ + σ·ε with the dump's ε. Ours and SB3's float32
run must both lie within the bound around the float64 reference.

The policy head (core/gaussian_head.cc) is also set beside torch.distributions: the squashed
Gaussian's actions and log-densities, the diagonal Gaussian's log-density and entropy.
"""

import gymnasium as gym
import numpy as np
import pytest
import torch
import torch.nn.functional as F
from stable_baselines3 import SAC
from stable_baselines3.common.logger import configure
from stable_baselines3.common.type_aliases import ReplayBufferSamples
from torch.distributions import Normal

from update_check import (assert_moved, assert_tight, build_mlp, check_updates, dump_parameters, flatten,
                          run_dump)

LOG_STD_MIN, LOG_STD_MAX, SQUASH_EPSILON = -20.0, 2.0, 1e-6


def squashed_sample(out: torch.Tensor, eps: torch.Tensor, act_dim: int):
    """SB3's squashed Gaussian draw from an actor output [μ; log σ] (one sample a row) and noise ε:
    the action tanh(μ + σ·ε) and its log-density."""
    mean, log_std = out[:, :act_dim], out[:, act_dim:].clamp(LOG_STD_MIN, LOG_STD_MAX)
    dist = Normal(mean, log_std.exp())
    u = mean + log_std.exp() * eps
    action = torch.tanh(u)
    return action, dist.log_prob(u).sum(dim=1) - torch.log(1 - action ** 2 + SQUASH_EPSILON).sum(dim=1)


class SacReference:
    """SAC's update as Stable-Baselines3's sac.py train() makes it, on the dump's initial
    parameters: α's step on −mean(log α·(log π(ã|s) + H̄)); y = r + γ·not_done·(min_i Q'_i(s', ã')
    − α·log π(ã'|s')); one Adam over both critics on ½·Σ_i MSE(Q_i(s, a), y); the actor on
    mean(α·log π(ã|s) − min_i Q_i(s, ã)); every target ← τ·critic + (1 − τ)·target; α the value
    before its step throughout."""

    def __init__(self, doc: dict, dtype: torch.dtype):
        self.config, self.dtype, self.act_dim = doc["config"], dtype, doc["act_dim"]
        initial = doc["initial"]
        self.actor = build_mlp(doc["actor_spec"], initial["actor"], dtype)
        self.critics = [build_mlp(doc["critic_spec"], p, dtype) for p in initial["critics"]]
        self.target_critics = [build_mlp(doc["critic_spec"], p, dtype) for p in initial["target_critics"]]
        self.log_alpha = torch.tensor([initial["log_alpha"]], dtype=dtype, requires_grad=True)
        self.target_entropy = self.config["target_entropy_per_action"] * self.act_dim
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=self.config["actor_lr"])
        self.critic_opt = torch.optim.Adam([p for c in self.critics for p in c.parameters()],
                                           lr=self.config["critic_lr"])
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=self.config["alpha_lr"])
        self.updates, self.soft_updates = 0, []
        self.nets = {("actor", 0): self.actor, ("log_alpha", 0): None} | {
            ("critics", i): c for i, c in enumerate(self.critics)}
        self.gradients = {key: [] for key in self.nets}

    def tensor(self, rows) -> torch.Tensor:
        return torch.tensor(np.asarray(rows, dtype=np.float32)).to(self.dtype)

    def update(self, step: dict) -> None:
        self.updates += 1
        batch = step["batch"]
        s, a, s2 = (self.tensor(batch[k]) for k in ("obs", "action", "next_obs"))
        r, not_done = self.tensor(batch["reward"])[:, None], self.tensor(batch["not_done"])[:, None]
        eps, next_eps = (self.tensor(n) for n in step["noise"])
        action_pi, log_prob = squashed_sample(self.actor(s), eps, self.act_dim)
        log_prob = log_prob[:, None]
        alpha = torch.exp(self.log_alpha.detach())
        self.alpha_opt.zero_grad()
        (-(self.log_alpha * (log_prob + self.target_entropy).detach()).mean()).backward()
        self.gradients[("log_alpha", 0)].append((self.updates, self.log_alpha.grad.detach().double().numpy().copy()))
        self.alpha_opt.step()
        with torch.no_grad():
            next_action, next_log_prob = squashed_sample(self.actor(s2), next_eps, self.act_dim)
            next_input = torch.cat([s2, next_action], dim=1)
            q_next = torch.cat([t(next_input) for t in self.target_critics], dim=1).min(dim=1, keepdim=True).values
            y = r + not_done * self.config["gamma"] * (q_next - alpha * next_log_prob[:, None])
        self.critic_opt.zero_grad()
        (0.5 * sum(F.mse_loss(c(torch.cat([s, a], dim=1)), y) for c in self.critics)).backward()
        for i, c in enumerate(self.critics):
            self.gradients[("critics", i)].append((self.updates, flatten(c, grads=True)))
        self.critic_opt.step()
        q_pi = torch.cat([c(torch.cat([s, action_pi], dim=1)) for c in self.critics], dim=1)
        self.actor_opt.zero_grad()
        (alpha * log_prob - q_pi.min(dim=1, keepdim=True).values).mean().backward()
        self.gradients[("actor", 0)].append((self.updates, flatten(self.actor, grads=True)))
        self.actor_opt.step()
        tau = self.config["tau"]
        with torch.no_grad():
            for target, net in zip(self.target_critics, self.critics):
                for tp, p in zip(target.parameters(), net.parameters()):
                    tp.copy_(tau * p + (1.0 - tau) * tp)
        self.soft_updates.append(self.updates)

    def parameters(self) -> dict:
        out = {("actor", 0): flatten(self.actor), ("log_alpha", 0): self.log_alpha.detach().double().numpy().copy()}
        for i, (c, t) in enumerate(zip(self.critics, self.target_critics)):
            out[("critics", i)], out[("target_critics", i)] = flatten(c), flatten(t)
        return out


class BoxEnv(gym.Env):
    """An env with the dump's observation and action widths, for SB3 to build its networks on."""

    def __init__(self, obs_dim: int, act_dim: int):
        self.observation_space = gym.spaces.Box(-1.0, 1.0, (obs_dim,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (act_dim,), np.float32)

    def reset(self, *, seed=None, options=None):
        return np.zeros(self.observation_space.shape, np.float32), {}

    def step(self, action):
        return np.zeros(self.observation_space.shape, np.float32), 0.0, False, False, {}


def linears(module) -> list:
    return [m for m in module.modules() if isinstance(m, torch.nn.Linear)]


def copy_linears(source, target) -> None:
    """Copies the Linear layers of `source` into those of `target`, in order."""
    for s, t in zip(linears(source), linears(target), strict=True):
        t.weight.data.copy_(s.weight.data)
        t.bias.data.copy_(s.bias.data)


def sb3_updates(doc: dict) -> list:
    """Stable-Baselines3's SAC.train() on the dump's batches and noise, from its initial
    parameters; the parameters after each update, keyed as dump_parameters()."""
    config, act_dim = doc["config"], doc["act_dim"]
    assert config["actor_lr"] == config["critic_lr"] == config["alpha_lr"], "SB3 has one learning rate"
    model = SAC("MlpPolicy", BoxEnv(doc["obs_dim"], act_dim), learning_rate=config["actor_lr"],
                buffer_size=config["batch_size"], batch_size=config["batch_size"], tau=config["tau"],
                gamma=config["gamma"], ent_coef=f"auto_{np.exp(doc['initial']['log_alpha'])}",
                target_entropy=config["target_entropy_per_action"] * act_dim,
                policy_kwargs={"net_arch": config["actor_hidden"]}, device="cpu", seed=0)
    assert config["actor_hidden"] == config["critic_hidden"]
    model.set_logger(configure(folder=None, format_strings=[]))
    actor = build_mlp(doc["actor_spec"], doc["initial"]["actor"], torch.float32)
    with torch.no_grad():
        copy_linears(actor[:-1], model.actor.latent_pi)
        model.actor.mu.weight.copy_(actor[-1].weight[:act_dim])
        model.actor.mu.bias.copy_(actor[-1].bias[:act_dim])
        model.actor.log_std.weight.copy_(actor[-1].weight[act_dim:])
        model.actor.log_std.bias.copy_(actor[-1].bias[act_dim:])
        for i, q in enumerate(model.critic.q_networks):
            copy_linears(build_mlp(doc["critic_spec"], doc["initial"]["critics"][i], torch.float32), q)
        for i, q in enumerate(model.critic_target.q_networks):
            copy_linears(build_mlp(doc["critic_spec"], doc["initial"]["target_critics"][i], torch.float32), q)
        model.log_ent_coef.copy_(torch.tensor([doc["initial"]["log_alpha"]]))
    noise = []
    original_rsample = Normal.rsample
    Normal.rsample = lambda self, sample_shape=torch.Size(): self.loc + self.scale * noise.pop(0)
    after = []
    try:
        for step in doc["updates"]:
            b = {k: torch.tensor(np.asarray(v, dtype=np.float32)) for k, v in step["batch"].items()}
            samples = ReplayBufferSamples(b["obs"], b["action"], b["next_obs"], (1 - b["not_done"])[:, None],
                                          b["reward"][:, None], None)
            model.replay_buffer.sample = lambda batch_size, env=None, samples=samples: samples
            noise[:] = [torch.tensor(np.asarray(n, dtype=np.float32)) for n in step["noise"]]
            model.train(gradient_steps=1, batch_size=config["batch_size"])
            assert not noise, "SB3 drew other than two noise batches"
            params = {("actor", 0): sb3_actor(model, actor), ("log_alpha", 0): model.log_ent_coef.detach().double().numpy()}
            for i, (q, t) in enumerate(zip(model.critic.q_networks, model.critic_target.q_networks)):
                params[("critics", i)], params[("target_critics", i)] = sb3_flat(q, doc), sb3_flat(t, doc)
            after.append(params)
    finally:
        Normal.rsample = original_rsample
    return after


def sb3_flat(q, doc: dict) -> np.ndarray:
    """An SB3 critic's parameters in core/mlp.h's layout."""
    net = build_mlp(doc["critic_spec"], doc["initial"]["critics"][0], torch.float32)
    with torch.no_grad():
        copy_linears(q, net)
    return flatten(net)


def sb3_actor(model, actor) -> np.ndarray:
    """SB3's actor (latent_pi, then μ and log σ as one output layer) in core/mlp.h's layout."""
    with torch.no_grad():
        copy_linears(model.actor.latent_pi, actor[:-1])
        actor[-1].weight.copy_(torch.cat([model.actor.mu.weight, model.actor.log_std.weight]))
        actor[-1].bias.copy_(torch.cat([model.actor.mu.bias, model.actor.log_std.bias]))
    return flatten(actor)


@pytest.fixture(scope="module")
def sac_doc(tmp_path_factory) -> dict:
    """Two SAC updates with the paper's settings (256-256, Adam 3e-4, γ 0.99, τ 0.005, batch 256,
    target entropy −dim(A), α₀ = 1) on 17 → 6 widths."""
    doc = run_dump(tmp_path_factory.mktemp("sac"), "--algo", "sac", "--seed", "5", "--updates", "2")
    assert doc["actor_spec"]["sizes"][-1] == 2 * doc["act_dim"] and doc["actor_spec"]["output"] == "linear"
    return doc


def test_sac_two_updates_match_pytorch_and_sb3(sac_doc):
    """Every update moves α, both critics, the actor and the targets; ours and SB3's own train()
    match the float64 reference within the bound."""
    config = sac_doc["config"]
    ref32, ref64 = SacReference(sac_doc, torch.float32), SacReference(sac_doc, torch.float64)
    optimisers = {"actor": (config["actor_lr"], 1e-8), "critics": (config["critic_lr"], 1e-8),
                  "log_alpha": (config["alpha_lr"], 1e-8)}
    targets = {("target_critics", i): ("critics", i) for i in range(2)}
    measured = check_updates(sac_doc, ref32, ref64, optimisers, targets, config["tau"],
                             others={"Stable-Baselines3 float32": sb3_updates(sac_doc)})
    assert_tight(measured, ("critics[0]", "critics[1]", "actor[0]"))
    for net, lr in (("critics[0]", config["critic_lr"]), ("critics[1]", config["critic_lr"]),
                    ("actor[0]", config["actor_lr"]), ("log_alpha[0]", config["alpha_lr"])):
        assert_moved(measured, net, 1, 0.5 * lr)
    for net in ("target_critics[0]", "target_critics[1]"):
        assert_moved(measured, net, 1, 0.5 * config["tau"] * config["critic_lr"])


def test_policy_head_matches_torch_distributions(tmp_path):
    """Our squashed Gaussian's actions and log π, and the diagonal Gaussian's log-density and
    entropy, equal torch.distributions' (float64) to float32 rounding."""
    act_dim = 6
    doc = run_dump(tmp_path, "--head", "64", "--act-dim", str(act_dim))
    out, eps = (torch.tensor(doc[k], dtype=torch.float64) for k in ("out", "eps"))
    action, log_prob = squashed_sample(out, eps, act_dim)
    assert (out[:, act_dim:] < LOG_STD_MIN).any() and (out[:, act_dim:] > LOG_STD_MAX).any()
    np.testing.assert_allclose(doc["action"], action.numpy(), rtol=0, atol=1e-6)
    # log π sums dim terms |log σ| ≤ 20 (float32: 1e-6 each) and dim terms log(1 − a² + 1e-6) with
    # 1 − a² ≥ 2.4e-3 (a² rounded to 6e-8: 3e-5 each).
    np.testing.assert_allclose(doc["squashed_log_prob"], log_prob.numpy(), rtol=0, atol=act_dim * 4e-5)
    mean, x = (torch.tensor(doc[k], dtype=torch.float64) for k in ("mean", "x"))
    dist = Normal(mean, torch.tensor(doc["log_std"], dtype=torch.float64).exp())
    np.testing.assert_allclose(doc["log_prob"], dist.log_prob(x).sum(dim=1).numpy(), rtol=1e-6, atol=1e-5)
    np.testing.assert_allclose(doc["entropy"], dist.entropy().sum(dim=1)[0].item(), rtol=1e-6)
