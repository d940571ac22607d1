"""A learner's updates per second of ours (bench_nn's BM_Td3Update or BM_SacUpdate) beside
Stable-Baselines3's train step of the same algorithm and, for TD3, the same update in plain
PyTorch, all on the CPU, measured in one run: each round times ours (each build given) at each
thread count, then PyTorch at each (TD3), then SB3 at each, one after another, and the ratios (ours ÷ peer at the same thread count) are taken within a round, so that
a change of the machine's load between rounds cancels. Rates are per wall second; per CPU second
too for one thread, which a loaded machine disturbs less. Writes one JSON document (rounds, medians, ratios, load averages, builds,
versions) and prints a Markdown table.

Run through `./run.sh peers` (which makes the venv and passes --bench-nn, --machine and --out)."""

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import stable_baselines3
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
import sb3_sac  # noqa: E402
import sb3_td3  # noqa: E402
import torch_td3  # noqa: E402

# Per algorithm: our benchmark, SB3's model, whether the plain-PyTorch peer exists, what is timed.
ALGORITHMS = {
    "td3": {"benchmark": "BM_Td3Update", "sb3": sb3_td3, "torch": True,
            "what": "TD3 updates/s: bench_nn BM_Td3Update (ours) beside PyTorch and SB3 on the CPU, "
                    "obs 17, act 6, 256-256 actor and twin critics, batch 256, Adam 3e-4, delay 2, smoothing 0.2/0.5"},
    "sac": {"benchmark": "BM_SacUpdate", "sb3": sb3_sac, "torch": False,
            "what": "SAC updates/s: bench_nn BM_SacUpdate (ours) beside SB3's SAC.train on the CPU, "
                    "obs 17, act 6, 256-256 actor and twin critics, batch 256, Adam 3e-4, learned temperature"},
}


ROOT = Path(__file__).resolve().parents[2]


def shown(text: str) -> str:
    """`text` with the source tree's absolute path removed, so that paths in the JSON read as
    relative to the tree."""
    return text.replace(f"{ROOT}/", "")


def time_updates(update, min_time: float, warmup: int = 10) -> dict:
    """Calls `update()` `warmup` times, then until `min_time` seconds have passed; returns the
    updates, wall and process CPU seconds, and updates per wall second."""
    for _ in range(warmup):
        update()
    n, wall0, cpu0 = 0, time.perf_counter(), time.process_time()
    while True:
        update()
        n += 1
        wall = time.perf_counter() - wall0
        if wall >= min_time:
            break
    cpu = time.process_time() - cpu0
    return {"updates": n, "wall_s": wall, "cpu_s": cpu, "updates_per_s": n / wall}


def ours(bench_nn: Path, benchmark: str, threads: int, min_time: float) -> dict:
    """`benchmark`/threads:`threads` of `bench_nn`, run with --benchmark_format=json: updates per
    wall second (and per CPU second) and the benchmark's own context."""
    name = f"{benchmark}/threads:{threads}/real_time"
    r = subprocess.run([str(bench_nn), f"--benchmark_filter=^{name}$", "--benchmark_format=json",
                        f"--benchmark_min_time={min_time}"], check=True, capture_output=True, text=True)
    doc = json.loads(r.stdout)
    runs = [b for b in doc["benchmarks"] if b["name"] == name]
    if len(runs) != 1:
        raise SystemExit(f"learner_peers: {bench_nn} has no benchmark {name}")
    run = runs[0]
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[run["time_unit"]]
    return {"updates": run["iterations"], "updates_per_s": 1.0 / (run["real_time"] * scale),
            "updates_per_cpu_s": 1.0 / (run["cpu_time"] * scale),
            "context": doc["context"] | {"executable": shown(doc["context"]["executable"])}}


def build_flags(bench_nn: Path) -> dict:
    """The AERL_* options of the CMake build `bench_nn` belongs to (from its CMakeCache.txt)."""
    cache = bench_nn.resolve().parent.parent / "CMakeCache.txt"
    flags = {}
    if cache.is_file():
        for line in cache.read_text().splitlines():
            if line.startswith(("AERL_", "CMAKE_BUILD_TYPE:")):
                key, value = line.split("=", 1)
                flags[key.split(":")[0]] = value
    return flags


def build_label(flags: dict) -> str:
    """"native" for an AERL_NATIVE=1 build (-march=native), else "default"."""
    return "native" if flags.get("AERL_NATIVE", "OFF").upper() in ("ON", "1", "TRUE") else "default"


def measure_round(algo: dict, builds: dict, threads: list, min_time: float) -> dict:
    """One round: ours (each build), PyTorch (TD3) and SB3, each at every thread count, with the
    load average before."""
    row = {"load_average": list(os.getloadavg()),
           "ours": {label: {str(n): ours(path, algo["benchmark"], n, min_time) for n in threads}
                    for label, path in builds.items()},
           "sb3": {}}
    if algo["torch"]:
        row["torch"] = {}
        for n in threads:
            torch.set_num_threads(n)
            learner = torch_td3.TorchTd3(seed=0)
            row["torch"][str(n)] = time_updates(learner.update, min_time)
    for n in threads:
        torch.set_num_threads(n)
        model = algo["sb3"].make_model(seed=0)
        # One train call of 8 gradient steps per timed call: SB3's per-call overhead (learning-rate
        # update, logging) is spread as in training with gradient_steps > 1.
        steps = 8
        timed = time_updates(lambda: model.train(gradient_steps=steps, batch_size=sb3_td3.BATCH), min_time, warmup=2)
        timed["updates"] *= steps
        timed["updates_per_s"] *= steps
        row["sb3"][str(n)] = timed
    return row


def summarise(rounds: list, builds: dict, threads: list) -> dict:
    """Medians over rounds of each rate and of each within-round ratio ours ÷ peer."""
    med, ratios = {}, {}
    peers = [p for p in ("torch", "sb3") if p in rounds[0]]
    for label in builds:
        for n in threads:
            med[f"ours_{label}_{n}t"] = statistics.median(r["ours"][label][str(n)]["updates_per_s"] for r in rounds)
    for peer in peers:
        for n in threads:
            key = f"{peer}_{n}t"
            med[key] = statistics.median(r[peer][str(n)]["updates_per_s"] for r in rounds)
            for label in builds:
                per_round = [r["ours"][label][str(n)]["updates_per_s"] / r[peer][str(n)]["updates_per_s"]
                             for r in rounds]
                ratios[f"ours_{label}_{n}t/{key}"] = {"median": statistics.median(per_round), "min": min(per_round),
                                                      "max": max(per_round)}
    # Per CPU second: steadier than wall time on a loaded machine for one thread, meaningless for
    # several (their CPU time counts waiting threads that spin).
    cpu_ratios = {}
    for label in builds:
        for peer in peers:
            if "1" in rounds[0][peer]:
                per_round = [r["ours"][label]["1"]["updates_per_cpu_s"] / (r[peer]["1"]["updates"] / r[peer]["1"]["cpu_s"])
                             for r in rounds]
                cpu_ratios[f"ours_{label}_1t/{peer}_1t"] = statistics.median(per_round)
    return {"median_updates_per_s": med, "ratios": ratios, "cpu_time_ratios_1_thread": cpu_ratios}


def main() -> int:
    """Parses the arguments, measures, writes the JSON and prints the table."""
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench-nn", type=Path, required=True, action="append",
                        help="a built bench_nn program; repeat for several builds (default and AERL_NATIVE=1)")
    parser.add_argument("--algo", choices=sorted(ALGORITHMS), default="td3",
                        help="the learner whose update is timed (default td3)")
    parser.add_argument("--out", type=Path, required=True, help="JSON file to write (peers.json, peers-sac.json)")
    parser.add_argument("--machine", default=platform.node(), help="machine name recorded in the JSON")
    parser.add_argument("--rounds", type=int, default=3, help="rounds of measurements (default 3)")
    parser.add_argument("--min-time", type=float, default=3.0, help="seconds per measurement (default 3)")
    parser.add_argument("--threads", type=int, nargs="+", default=[2, 1],
                        help="thread counts of every implementation (ours: BM_<Algo>Update/threads:N; "
                             "PyTorch: torch.set_num_threads), default 2 1")
    args = parser.parse_args()
    builds, flags = {}, {}
    for path in args.bench_nn:
        if not path.is_file() or not os.access(path, os.X_OK):
            parser.error(f"--bench-nn {path}: not an executable file")
        label = build_label(build_flags(path))
        if label in builds:
            parser.error(f"--bench-nn {path}: a second {label} build (also {builds[label]})")
        builds[label], flags[label] = path, {"bench_nn": shown(str(path.resolve())), **build_flags(path)}
    if args.rounds < 1 or args.min_time <= 0 or any(n < 1 for n in args.threads):
        parser.error("--rounds and --threads must be ≥ 1, --min-time > 0")

    algo = ALGORITHMS[args.algo]
    started = datetime.now(timezone.utc)
    rounds = []
    for i in range(args.rounds):
        rounds.append(measure_round(algo, builds, args.threads, args.min_time))
        r = rounds[-1]
        ourselves = "  ".join(f"ours {label} {n}t {r['ours'][label][str(n)]['updates_per_s']:.1f}"
                              for label in builds for n in args.threads)
        peers = "  ".join(f"{p} {n}t {r[p][str(n)]['updates_per_s']:.1f}" for p in ("torch", "sb3") if p in r
                          for n in args.threads)
        print(f"round {i + 1}/{args.rounds} (load {r['load_average'][0]:.2f}): {ourselves}  {peers} updates/s",
              file=sys.stderr)
    summary = summarise(rounds, builds, args.threads)
    doc = {
        "what": algo["what"],
        "machine": args.machine,
        "started": started.isoformat(timespec="seconds"),
        "load_average_end": list(os.getloadavg()),
        "command": shown(" ".join([Path(sys.argv[0]).name, *sys.argv[1:]])),
        "builds": flags,
        "versions": {"python": platform.python_version(), "torch": torch.__version__,
                     "stable_baselines3": stable_baselines3.__version__, "numpy": np.__version__},
        "torch_cpu": {"capability": torch.backends.cpu.get_cpu_capability(),
                      "blas": "mkl" if torch.backends.mkl.is_available() else "other",
                      "interop_threads": torch.get_num_interop_threads()},
        "min_time_s": args.min_time,
        "threads": args.threads,
        **summary,
        "rounds": rounds,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_suffix(".partial")
    tmp.write_text(json.dumps(doc, indent=1) + "\n")
    tmp.replace(args.out)

    med = summary["median_updates_per_s"]
    heads = "".join(f" ours ({label} build, same threads) ÷ it |" for label in builds)
    print(f"| implementation | updates/s (median of {args.rounds}) |{heads} (median [min, max] of rounds)")
    print("|---|---|" + "---|" * len(builds))
    for label in builds:
        for n in args.threads:
            print(f"| ours, {label} build (bench_nn {algo['benchmark']}), {n} thread{'s' if n > 1 else ''} | "
                  f"{med[f'ours_{label}_{n}t']:.1f} |" + " |" * len(builds))
    for peer, name in (("torch", "PyTorch"), ("sb3", f"SB3 {args.algo.upper()}.train")):
        if peer not in rounds[0]:
            continue
        for n in args.threads:
            cells = ""
            for label in builds:
                ratio = summary["ratios"][f"ours_{label}_{n}t/{peer}_{n}t"]
                cells += f" {ratio['median']:.2f} [{ratio['min']:.2f}, {ratio['max']:.2f}] |"
            print(f"| {name}, {n} thread{'s' if n > 1 else ''} | {med[f'{peer}_{n}t']:.1f} |{cells}")
    if summary["cpu_time_ratios_1_thread"]:
        print("per CPU second, one thread: " + ", ".join(f"{k} {v:.2f}" for k, v in summary["cpu_time_ratios_1_thread"].items()))
    loads = [r["load_average"][0] for r in rounds]
    print(f"load average (1 min) at the rounds' starts: {', '.join(f'{x:.2f}' for x in loads)}; JSON: {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
