"""What remains of a sweep file's grid and what it costs, as Markdown: for each (label, env), the
runs not yet finished under the sweep's root, their steps left (a run with a progress.csv resumes
from its last row) and one core's time for them at the wall-clock per step of committed runs of
the same algorithm, env, overrides and preset set (the median of their last rows' wall_s ÷ steps,
over every run under the results directory, finished or not). Machines differ widely in speed,
so each row names the BLAS kernels (config.json's compute.kernels) of the runs it used, and
--kernels prices from one kind only (e.g. the kind this machine's runs report).

    python3 data/scripts/sweep_cost.py data/sweeps/table1-classic-long.yml [--kernels Haswell]

with any Python that has PyYAML (Debian's python3-yaml); run from the project root.
"""

import argparse
import csv
import json
import statistics
from pathlib import Path

import yaml


def jobs(sweep: dict) -> list:
    """[(label, algo, overrides, env, seed, steps), ...] of the sweep's grid."""
    seeds = sweep["seeds"]
    seeds = range(seeds) if isinstance(seeds, int) else seeds
    shared = sweep.get("set", [])
    out = []
    for env in sweep["envs"]:
        steps = sweep["steps"] if isinstance(sweep["steps"], int) else sweep["steps"][env]
        for entry in sweep["algos"]:
            entry = {"name": entry, "algo": entry} if isinstance(entry, str) else entry
            overrides = shared + entry.get("set", [])
            for seed in seeds:
                out.append((entry["name"], entry["algo"], overrides, env, seed, steps))
    return out


def last_row(run: Path):
    """The last row of a run's progress.csv, or None."""
    progress = run / "progress.csv"
    if not progress.exists():
        return None
    rows = list(csv.DictReader(progress.open()))
    return rows[-1] if rows else None


def rates(results: Path, kernels) -> dict:
    """{(algo, env, overrides, presets): [(seconds per step, kernels), ...]} of the runs under
    `results`, only those of BLAS kernels `kernels` unless it is None."""
    out = {}
    for config_file in results.glob("*/*/config.json"):
        meta = json.loads(config_file.read_text())
        row = last_row(config_file.parent)
        kind = meta.get("compute", {}).get("kernels")
        if row is None or int(row["steps"]) == 0 or kernels not in (None, kind):
            continue
        overrides = tuple(meta.get("overrides", []))
        key = (meta["algo"], meta["env"], overrides, meta.get("presets", "presets"))
        out.setdefault(key, []).append((float(row["wall_s"]) / int(row["steps"]), kind))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep", type=Path, help="sweep file (data/sweeps/*.yml)")
    parser.add_argument("--results", type=Path, default=Path("results"), help="committed runs")
    parser.add_argument("--kernels", help="price only from runs of these BLAS kernels")
    args = parser.parse_args()
    sweep = yaml.safe_load(args.sweep.read_text())
    presets = sweep.get("presets", "presets")
    measured = rates(args.results, args.kernels)
    groups = {}
    for label, algo, overrides, env, seed, steps in jobs(sweep):
        run = Path(sweep["root"]) / f"{label}-{env}-s{seed}"
        state = run / "state.json"
        if state.exists() and json.loads(state.read_text()).get("state") == "finished":
            continue
        row = last_row(run)
        left = steps - (int(row["steps"]) if row else 0)
        rates_of_job = measured.get((algo, env, tuple(overrides), presets), [])
        group = groups.setdefault((label, env), {"runs": 0, "steps": 0, "rates": rates_of_job})
        group["runs"] += 1
        group["steps"] += left

    print(f"What remains of `{args.sweep}`, one core a run:\n")
    print("| label | env | runs left | steps left | per step: median [range] (runs; kernels) | core-hours |")
    print("|---|---|---:|---:|---|---:|")
    total, unmeasured = 0.0, []
    for (label, env), g in groups.items():
        if g["rates"]:
            per_step = [r for r, _ in g["rates"]]
            rate = statistics.median(per_step)
            hours = g["steps"] * rate / 3600
            total += hours
            kinds = ", ".join(sorted({str(k) for _, k in g["rates"]}))
            spread = f"{min(per_step) * 1e3:.2f}–{max(per_step) * 1e3:.2f}"
            cost = f"{rate * 1e3:.2f} ms [{spread}] ({len(per_step)}; {kinds})", f"{hours:.1f}"
        else:
            unmeasured.append(f"{label} on {env}")
            cost = "not measured", ""
        print(f"| {label} | {env} | {g['runs']} | {g['steps']} | {cost[0]} | {cost[1]} |")
    print(f"\nMeasured part: {total:.1f} core-hours.")
    if unmeasured:
        print(f"No committed run to price: {', '.join(unmeasured)}.")


if __name__ == "__main__":
    main()
