"""PPO against PyTorch and against Stable-Baselines3's own PPO.train(), numerically.

`learner_update_dump --algo ppo` builds our learner (algos/ppo_learner.cc), a random rollout of 256
transitions and trains one epoch on it in minibatches of 64 (four Adam steps), writing the
parameters before and after and the epoch's minibatch order. The same epoch is made here by a
PyTorch learner written after Stable-Baselines3's ppo.py train() (in float32 and float64, the bound
of update_check.py), and by Stable-Baselines3 itself: its PPO model given our initial weights, its
rollout buffer filled with the dump's rollout and numpy.random.permutation returning the dump's
order. Ours and SB3's float32 run must both lie within the bound around the float64 reference.
The entropy coefficient is set to 0.01 so that the entropy bonus's gradient is checked too.
"""

import numpy as np
import pytest
import torch
import torch.nn.functional as F
from stable_baselines3 import PPO
from stable_baselines3.common.logger import configure
from torch.distributions import Normal

from test_sac_update import BoxEnv, copy_linears
from update_check import assert_moved, assert_tight, build_mlp, check_updates, flatten, run_dump


class PpoReference:
    """One PPO epoch as Stable-Baselines3's ppo.py train() makes it: per minibatch, advantages
    standardised (unbiased std + 1e-8), ratio r = exp(log π − log π_old), loss −mean(min(A·r,
    A·clip(r, 1 ± ε))) + vf_coef·MSE(R, V) − ent_coef·mean(H), one Adam (ε 1e-5) over the policy
    network, the value network and log σ after their global gradient norm is clipped."""

    def __init__(self, doc: dict, dtype: torch.dtype):
        self.config, self.dtype = doc["config"], dtype
        initial = doc["initial"]
        self.actor = build_mlp(doc["actor_spec"], initial["actor"], dtype)
        self.critic = build_mlp(doc["critic_spec"], initial["critic"], dtype)
        self.log_std = torch.tensor(initial["log_std"], dtype=dtype, requires_grad=True)
        self.params = [*self.actor.parameters(), *self.critic.parameters(), self.log_std]
        self.opt = torch.optim.Adam(self.params, lr=self.config["learning_rate"], eps=self.config["adam_epsilon"])
        self.rollout = {k: torch.tensor(np.asarray(v, dtype=np.float32)).to(dtype) for k, v in doc["rollout"].items()}
        self.nets = {("actor", 0): self.actor, ("critic", 0): self.critic, ("log_std", 0): None}
        self.gradients = {key: [] for key in self.nets}
        self.soft_updates, self.steps, self.grad_norms = [], 0, []

    def update(self, step: dict) -> None:
        c, r = self.config, self.rollout
        order = np.asarray(step["order"])
        for start in range(0, len(order), c["batch_size"]):
            idx = torch.from_numpy(order[start:start + c["batch_size"]])
            obs, action = r["obs"][idx], r["action"][idx]
            dist = Normal(self.actor(obs), self.log_std.exp())
            log_prob, entropy = dist.log_prob(action).sum(dim=1), dist.entropy().sum(dim=1)
            values = self.critic(obs).flatten()
            adv = r["advantage"][idx]
            adv = (adv - adv.mean()) / (adv.std() + 1e-8)
            ratio = torch.exp(log_prob - r["log_prob"][idx])
            eps = c["clip_range"]
            policy_loss = -torch.min(adv * ratio, adv * torch.clamp(ratio, 1 - eps, 1 + eps)).mean()
            loss = policy_loss + c["ent_coef"] * -entropy.mean() + c["vf_coef"] * F.mse_loss(r["returns"][idx], values)
            self.opt.zero_grad()
            loss.backward()
            self.grad_norms.append(float(torch.nn.utils.clip_grad_norm_(self.params, c["max_grad_norm"])))
            self.steps += 1
            self.gradients[("actor", 0)].append((self.steps, flatten(self.actor, grads=True)))
            self.gradients[("critic", 0)].append((self.steps, flatten(self.critic, grads=True)))
            self.gradients[("log_std", 0)].append((self.steps, self.log_std.grad.detach().double().numpy().copy()))
            self.opt.step()

    def parameters(self) -> dict:
        return {("actor", 0): flatten(self.actor), ("critic", 0): flatten(self.critic),
                ("log_std", 0): self.log_std.detach().double().numpy().copy()}


def sb3_epoch(doc: dict) -> list:
    """Stable-Baselines3's PPO.train() on the dump's rollout and order, from its initial
    parameters; the parameters after it, keyed as dump_parameters()."""
    c, n = doc["config"], doc["config"]["n_steps"]
    assert c["n_envs"] == 1 and c["actor_hidden"] == c["critic_hidden"] and c["activation"] == "tanh"
    model = PPO("MlpPolicy", BoxEnv(doc["obs_dim"], doc["act_dim"]), learning_rate=c["learning_rate"],
                n_steps=n, batch_size=c["batch_size"], n_epochs=c["n_epochs"], gamma=c["gamma"],
                gae_lambda=c["gae_lambda"], clip_range=c["clip_range"], ent_coef=c["ent_coef"],
                vf_coef=c["vf_coef"], max_grad_norm=c["max_grad_norm"],
                policy_kwargs={"net_arch": {"pi": c["actor_hidden"], "vf": c["critic_hidden"]},
                               "activation_fn": torch.nn.Tanh, "log_std_init": c["log_std_init"]},
                device="cpu", seed=0)
    assert model.policy.optimizer.defaults["eps"] == pytest.approx(c["adam_epsilon"])
    model.set_logger(configure(folder=None, format_strings=[]))
    policy = model.policy
    actor = build_mlp(doc["actor_spec"], doc["initial"]["actor"], torch.float32)
    critic = build_mlp(doc["critic_spec"], doc["initial"]["critic"], torch.float32)
    with torch.no_grad():
        copy_linears(actor, torch.nn.Sequential(policy.mlp_extractor.policy_net, policy.action_net))
        copy_linears(critic, torch.nn.Sequential(policy.mlp_extractor.value_net, policy.value_net))
        policy.log_std.copy_(torch.tensor(doc["initial"]["log_std"]))
    buffer, r = model.rollout_buffer, doc["rollout"]
    for name, key in (("observations", "obs"), ("actions", "action")):
        getattr(buffer, name)[:] = np.asarray(r[key], dtype=np.float32)[:, None, :]
    for name, key in (("values", "value"), ("log_probs", "log_prob"), ("advantages", "advantage"),
                      ("returns", "returns")):
        getattr(buffer, name)[:] = np.asarray(r[key], dtype=np.float32)[:, None]
    buffer.full, buffer.generator_ready = True, False
    orders = [np.asarray(step["order"]) for step in doc["updates"]]
    original = np.random.permutation
    np.random.permutation = lambda size: orders.pop(0)
    try:
        model.train()
    finally:
        np.random.permutation = original
    assert not orders, "SB3 drew fewer minibatch orders than epochs"
    with torch.no_grad():
        copy_linears(torch.nn.Sequential(policy.mlp_extractor.policy_net, policy.action_net), actor)
        copy_linears(torch.nn.Sequential(policy.mlp_extractor.value_net, policy.value_net), critic)
    return [{("actor", 0): flatten(actor), ("critic", 0): flatten(critic),
             ("log_std", 0): policy.log_std.detach().double().numpy()}]


@pytest.fixture(scope="module")
def ppo_doc(tmp_path_factory) -> dict:
    """One epoch of Stable-Baselines3's defaults (64-64 tanh, orthogonal init, Adam 3e-4 ε 1e-5,
    clip 0.2, vf_coef 0.5, gradient norm 0.5) on a 256-step rollout in minibatches of 64, with
    ent_coef 0.01, on 17 → 6 widths."""
    doc = run_dump(tmp_path_factory.mktemp("ppo"), "--algo", "ppo", "--seed", "7", "--set", "n_steps=256",
                   "--set", "n_epochs=1", "--set", "ent_coef=0.01")
    assert doc["config"]["batch_size"] == 64 and 0 < doc["updates"][0]["clip_fraction"] < 1
    return doc


def test_ppo_epoch_matches_pytorch_and_sb3(ppo_doc):
    """Four minibatch steps move the policy, the value network and log σ; ours and SB3's own
    train() match the float64 reference within the bound, with the gradient-norm clip active."""
    c = ppo_doc["config"]
    ref32, ref64 = PpoReference(ppo_doc, torch.float32), PpoReference(ppo_doc, torch.float64)
    optimisers = {name: (c["learning_rate"], c["adam_epsilon"]) for name in ("actor", "critic", "log_std")}
    measured = check_updates(ppo_doc, ref32, ref64, optimisers, {}, 0.0,
                             others={"Stable-Baselines3 float32": sb3_epoch(ppo_doc)})
    assert all(norm > c["max_grad_norm"] for norm in ref64.grad_norms), ref64.grad_norms
    assert_tight(measured, ("actor[0]", "critic[0]"))
    for net in ("actor[0]", "critic[0]", "log_std[0]"):
        assert_moved(measured, net, 1, 0.5 * c["learning_rate"])
