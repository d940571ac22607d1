"""What the learners' checks against PyTorch share: running learner_update_dump, torch.nn networks
of our MlpSpec and parameter layout, and the tolerance of a float32 update against its float64
reference (test_learner_updates.py explains how it is derived)."""

import itertools
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
import torch
from torch import nn

UNIT_ROUNDOFF = 2.0 ** -24
ROUNDINGS = 8               # roundings of a parameter itself allowed
GRADIENT_ERROR_FACTOR = 4   # ours' gradient error relative to PyTorch float32's, at most
LOOSE = 1e-2                # a bound above this share of its parameter's move is loose
ACTIVATIONS = {"relu": nn.ReLU, "tanh": nn.Tanh, "elu": nn.ELU}


def dump_binary() -> Path:
    """The learner_update_dump program under test (ctest passes it in AERL_LEARNER_UPDATE_DUMP)."""
    path = os.environ.get("AERL_LEARNER_UPDATE_DUMP")
    if not path or not Path(path).is_file():
        pytest.fail("AERL_LEARNER_UPDATE_DUMP does not name the built learner_update_dump program; run "
                    "these tests through `./run.sh torch` or ctest")
    return Path(path)


def run_dump(tmp_path: Path, *args: str) -> dict:
    """Runs learner_update_dump with `args` and returns its JSON document."""
    out = tmp_path / "updates.json"
    subprocess.run([str(dump_binary()), *args, "--out", str(out)], check=True, capture_output=True, text=True)
    return json.loads(out.read_text())


def build_mlp(spec: dict, flat, dtype: torch.dtype) -> nn.Sequential:
    """A torch.nn network of our MlpSpec `spec` holding the parameters `flat` in core/mlp.h's layout
    (per layer W out×in column-major, b, then a hidden layer's layer-norm gain and shift)."""
    flat = np.asarray(flat, dtype=np.float32)
    sizes, modules, offset = spec["sizes"], [], 0

    def take(count):
        nonlocal offset
        chunk = torch.from_numpy(flat[offset:offset + count].copy()).to(dtype)
        offset += count
        return chunk

    for layer, (n_in, n_out) in enumerate(zip(sizes[:-1], sizes[1:])):
        linear = nn.Linear(n_in, n_out, dtype=dtype)
        with torch.no_grad():
            # Column-major out×in is row-major in×out.
            linear.weight.copy_(take(n_in * n_out).reshape(n_in, n_out).T)
            linear.bias.copy_(take(n_out))
        modules.append(linear)
        if layer + 2 < len(sizes):
            if spec["layer_norm"] and spec["layer_norm"][layer]:
                norm = nn.LayerNorm(n_out, dtype=dtype)
                with torch.no_grad():
                    norm.weight.copy_(take(n_out))
                    norm.bias.copy_(take(n_out))
                modules.append(norm)
            modules.append(ACTIVATIONS[spec["hidden"]]())
        elif spec["output"] == "tanh":
            modules.append(nn.Tanh())
    assert offset == flat.size, f"{flat.size} parameters for a network of {offset}"
    return nn.Sequential(*modules)


def flatten(net: nn.Sequential, grads: bool = False) -> np.ndarray:
    """The parameters (or, with `grads`, their gradients) of a network made by build_mlp, back in
    core/mlp.h's layout, as float64."""
    parts = []
    for module in net:
        if isinstance(module, (nn.Linear, nn.LayerNorm)):
            w, b = (module.weight.grad, module.bias.grad) if grads else (module.weight, module.bias)
            parts += [w.detach().T.reshape(-1) if isinstance(module, nn.Linear) else w.detach(), b.detach()]
    return torch.cat(parts).double().numpy()


def tensor_index(net: nn.Sequential) -> np.ndarray:
    """For each entry of the layout of flatten(net), the index of the parameter tensor it is in."""
    sizes = [p.numel() for p in net.parameters()]
    return np.repeat(np.arange(len(sizes)), sizes)


def dump_parameters(params: dict) -> dict:
    """A dump's parameter object keyed as a reference learner's parameters(): (name, i) for the
    i-th network of a list, (name, 0) for a single one, as float64 arrays (log α as one value)."""
    out = {}
    for name, value in params.items():
        many = name in ("critics", "target_critics")
        for i, p in enumerate(value if many else [value]):
            out[(name, i)] = np.atleast_1d(np.asarray(p, dtype=np.float64))
    return out


def adam_steps(p0: np.ndarray, grads: list, lr: float, eps: float = 1e-8) -> list:
    """The steps Adam (β 0.9, 0.999 and ε `eps`, in float64) takes from p0 on the gradients `grads`."""
    beta1, beta2 = 0.9, 0.999
    m, v, steps = np.zeros_like(p0), np.zeros_like(p0), []
    for t, g in enumerate(grads, start=1):
        m = beta1 * m + (1 - beta1) * g
        v = beta2 * v + (1 - beta2) * g * g
        steps.append(lr / (1 - beta1 ** t) * m / (np.sqrt(v) / np.sqrt(1 - beta2 ** t) + eps))
    return steps


def adam_sensitivity(p0: np.ndarray, grads: list, errors: list, lr: float, eps: float = 1e-8) -> np.ndarray:
    """How far, per parameter, the Adam path from p0 moves when each step's gradient is off by up
    to `errors` (per parameter): the largest change over a grid of offsets in [−error, +error]."""
    exact = sum(adam_steps(p0, grads, lr, eps))
    worst = np.zeros_like(p0)
    for offsets in itertools.product(np.linspace(-1.0, 1.0, 5), repeat=len(grads)):
        moved = sum(adam_steps(p0, [g + o * e for g, o, e in zip(grads, offsets, errors)], lr, eps))
        worst = np.maximum(worst, np.abs(moved - exact))
    return worst


def check_updates(doc: dict, ref32, ref64, optimisers: dict, targets: dict, tau: float, others: dict = None):
    """Repeats the dump's updates with the reference learners `ref32` (float32) and `ref64`
    (float64), and asserts every network's parameters after each update within the module's
    tolerance, for the float32 reference (which validates the bound), ours, and every run of
    `others` (a name → a list of parameter dicts, one an update, keyed as dump_parameters()).

    A reference learner has update(step) (the dump's update entry), parameters(), `gradients`
    (key → [(update, gradient)], the gradient each optimiser step used), `nets` (key → its
    torch network, or None for a single value) and `soft_updates` (the updates that moved the
    targets). `optimisers` maps each trained key's name to (learning rate, Adam ε); `targets`
    maps a target network's key to its network's.
    Returns, per update and network "name[i]", (max |ours − float64|, the share of its parameters
    whose bound exceeds LOOSE of their move, max |ours − initial|)."""
    initial = dump_parameters(doc["initial"])
    bound = {key: np.zeros_like(p) for key, p in initial.items()}
    measured = []
    for k, step in enumerate(doc["updates"], start=1):
        ref32.update(step)
        ref64.update(step)
        ours, p32, p64 = dump_parameters(step["after"]), ref32.parameters(), ref64.parameters()
        for key, net in ref64.nets.items():
            if not ref64.gradients[key]:
                continue
            index = tensor_index(net) if net is not None else np.zeros(initial[key].size, dtype=int)
            grads, errors = [], []
            for (_, g32), (_, g64) in zip(ref32.gradients[key], ref64.gradients[key]):
                tensor_error = np.array([np.max(np.abs(g32 - g64)[index == t]) for t in range(index.max() + 1)])
                grads.append(g64)
                errors.append(GRADIENT_ERROR_FACTOR * tensor_error[index])
            lr, eps = optimisers[key[0]]
            bound[key] = adam_sensitivity(initial[key], grads, errors, lr, eps)
        if k in ref64.soft_updates:
            for key, source in targets.items():
                bound[key] = tau * bound[source] + (1 - tau) * bound[key]
        runs = [("the float32 reference", p32), ("ours", ours)]
        runs += [(who, params[k - 1]) for who, params in (others or {}).items()]
        row = {}
        for key in ours:
            rounding = ROUNDINGS * UNIT_ROUNDOFF * (np.abs(p64[key]) + np.abs(p64[key] - initial[key]))
            allowed = rounding + bound[key]
            label = f"update {k}, {key[0]}[{key[1]}]"
            for who, params in runs:
                value = params[key]
                diff = np.abs(value - p64[key])
                worst = int(np.argmax(diff - allowed))
                assert np.all(diff <= allowed), (
                    f"{label}, {who}: parameter {worst} is {value[worst]!r}, exact (float64) {p64[key][worst]!r}; "
                    f"|Δ| {diff[worst]:.3g} > bound {allowed[worst]:.3g}; {int(np.sum(diff > allowed))} of "
                    f"{diff.size} outside (ours {ours[key][worst]!r}, float32 reference {p32[key][worst]!r})")
            moved = np.abs(p64[key] - initial[key])
            row[f"{key[0]}[{key[1]}]"] = (float(np.max(np.abs(ours[key] - p64[key]))),
                                          float(np.mean(allowed > LOOSE * moved)),
                                          float(np.max(np.abs(ours[key] - initial[key]))))
        measured.append(row)
    return measured


def assert_moved(measured: list, network: str, update: int, at_least: float) -> None:
    """Asserts that ours' `network` moved by at least `at_least` by update `update` (1-based), so
    that the comparison could see a wrong step."""
    moved = measured[update - 1][network][2]
    assert moved >= at_least, f"{network} moved only {moved:.3g} by update {update}"


def assert_tight(measured: list, networks: tuple) -> None:
    """Asserts that for all but 5% of each trained network's parameters the bound is below 1% of
    their move: the bound is wide only where float32 cannot decide the step (a gradient within
    rounding of 0, whose Adam step has an undetermined sign)."""
    for row in measured:
        for net in networks:
            assert row[net][1] < 0.05, f"{net}: {row[net][1]:.1%} of the bounds are loose"
