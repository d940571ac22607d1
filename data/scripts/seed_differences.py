"""Differences between the variants of one algorithm family in a root of runs, as Markdown: for
each env, each pair of variants (our TD3; SB3's TD3 on our env; SB3's TD3 on Gymnasium's), the
difference of the mean final evaluation over seeds and of the mean of each run's last-quarter
evaluations (those past 3/4 of the budget), each with a 95% percentile bootstrap interval
(10 000 resamples of the seeds of each side, every pair from seed 0; none while a side has fewer
than 3 seeds), and whether the interval excludes 0.

    PYTHON data/scripts/seed_differences.py results/zoo-td3 > results/zoo-td3/report/differences.md

with any Python that has NumPy (build/torch-venv/bin/python, made by `./run.sh torch`).
"""

import csv
import json
import sys
from itertools import combinations
from pathlib import Path

import numpy as np

RESAMPLES, LEVEL = 10_000, 0.95
# Two seeds resample to only three means a side, so the "95%" interval is little more than the
# seeds' own range; 3 is also the reproduction's least number of seeds a side.
MIN_SEEDS = 3


def read_runs(root: Path) -> dict:
    """{(env, variant): [(final, last quarter), ...]} of the runs under `root`."""
    runs = {}
    for config_file in sorted(root.glob("*/config.json")):
        meta = json.loads(config_file.read_text())
        rows = list(csv.DictReader((config_file.parent / "progress.csv").open()))
        budget = meta["config"]["steps"]
        late = [float(r["eval_mean"]) for r in rows if int(r["steps"]) > 0.75 * budget]
        variant = meta["algo"] + (f" on {meta['config']['env_impl']}'s env" if "env_impl" in meta["config"] else "")
        runs.setdefault((meta["env"], variant), []).append((float(rows[-1]["eval_mean"]), float(np.mean(late))))
    return runs


def interval(a: np.ndarray, b: np.ndarray, rng: np.random.Generator) -> tuple:
    """The 95% percentile bootstrap interval of mean(a) − mean(b), seeds resampled on each side."""
    diffs = (rng.choice(a, (RESAMPLES, a.size)).mean(axis=1) - rng.choice(b, (RESAMPLES, b.size)).mean(axis=1))
    return tuple(np.quantile(diffs, [(1 - LEVEL) / 2, (1 + LEVEL) / 2]))


def main() -> int:
    root = Path(sys.argv[1])
    runs = read_runs(root)
    print(f"# Differences between variants: {root}\n")
    print(f"Made by `data/scripts/seed_differences.py {root}` from the runs there; do not edit. A is "
          "better where the difference is positive.\n")
    print("| env | A | B | seeds A, B | final: mean A − mean B [95% CI] | excludes 0 | "
          "last quarter: mean A − mean B [95% CI] | excludes 0 |")
    print("|---|---|---|---|---|---|---|---|")
    for (env_a, a), (env_b, b) in combinations(sorted(runs), 2):
        if env_a != env_b:
            continue
        ra, rb = np.array(runs[(env_a, a)]), np.array(runs[(env_b, b)])
        rng = np.random.default_rng(0)  # each pair's own stream, whatever other pairs the root holds
        cells = []
        for k in (0, 1):
            difference = f"{ra[:, k].mean() - rb[:, k].mean():.1f}"
            if min(len(ra), len(rb)) < MIN_SEEDS:
                cells += [f"{difference} [needs {MIN_SEEDS} seeds a side]", "—"]
                continue
            lo, hi = interval(ra[:, k], rb[:, k], rng)
            cells += [f"{difference} [{lo:.1f}, {hi:.1f}]", "yes" if lo > 0 or hi < 0 else "no"]
        print(f"| {env_a} | {a} | {b} | {len(ra)}, {len(rb)} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
