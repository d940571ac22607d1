"""Draws the figures of an `aerl report --out DIR` report.

Usage: plot_report.py FIGURES_JSON OUT_DIR

FIGURES_JSON is the data/figures.json that `aerl report` wrote: {"figures": [...]}, each figure
with "file" (the PNG to write in OUT_DIR), "title" and "kind":

- "curves": "x_label", "y_label", "series": [{"name", "colour", "x", "mean", "lo", "hi"}] — one
  line per series in palette colour "colour" (one per variant across a report's figures), with the
  band between lo and hi shaded — and optionally "target": {"score", "source"}, a dashed line;
- "sigma": "x_label", "panels": [{"name", "x", "sigma", "upper", "lower"}] — one panel per run,
  σ, u and l on a log scale (zeros are left out);
- "steps": "x_label", "shares": [curve series as above, values in [0, 1]], "totals": [{"name",
  "rl_steps", "pop_steps", "pop_steps_saved"}] — the RL actor's share of the steps over the run,
  and bars of each variant's steps.

Every number is computed by `aerl report`; this script only draws. Exit status 0 when every
figure was written, 3 (with nothing printed, `aerl report` names the package) when matplotlib
cannot be imported, 1 on any other error.
"""

import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(3)

# PNG metadata without the library version or a date, so that the same data give the same file.
PNG_METADATA = {"Software": None}


def draw_curves(ax, series, x_label, y_label, target=None):
    """Draws mean lines with their shaded bands on `ax`, the target's line, the legend below it."""
    for s in series:
        colour = f"C{s['colour'] % 10}"
        if not s["x"]:
            ax.plot([], [], color=colour, label=f"{s['name']} (no point every seed reached)")
            continue
        ax.plot(s["x"], s["mean"], color=colour, label=s["name"], linewidth=1.6)
        ax.fill_between(s["x"], s["lo"], s["hi"], color=colour, alpha=0.2, linewidth=0)
    if target is not None:
        ax.axhline(target["score"], color="0.35", linestyle="--", linewidth=1,
                   label=f"target {target['score']:g} ({target['source']})")
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.grid(True, alpha=0.3)
    # Below the axes, so that no curve is hidden.
    ax.legend(fontsize="small", loc="upper center", bbox_to_anchor=(0.5, -0.14))


def draw_sigma(fig, panels, x_label):
    """Draws one panel per run: σ, u and l over its generations."""
    axes = fig.subplots(1, len(panels), sharey=True, squeeze=False)[0]
    for ax, p in zip(axes, panels):
        for key, name, style in (("sigma", "σ", "-"), ("upper", "u", "--"), ("lower", "l", ":")):
            # ESAC and PDERL record σ alone: their u and l are null.
            points = [(x, y) for x, y in zip(p["x"], p[key]) if y is not None and y > 0]
            if not points:
                continue
            ax.plot([x for x, _ in points], [y for _, y in points], style, label=name, drawstyle="steps-post")
        ax.set_yscale("log")
        ax.set_title(p["name"], fontsize="medium")
        ax.set_xlabel(x_label)
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("mutation strength")
    axes[0].legend(fontsize="small")


def draw_steps(fig, shares, totals, x_label):
    """Draws the RL actor's share of the steps (above) and each variant's step totals (below)."""
    left, right = fig.subplots(2, 1, height_ratios=(3, 2))
    draw_curves(left, shares, x_label, "RL actor's share of the steps so far")
    left.set_ylim(0, 1)
    names = [t["name"] for t in totals]
    rl = [t["rl_steps"] for t in totals]
    pop = [t["pop_steps"] for t in totals]
    saved = [t["pop_steps_saved"] for t in totals]
    rows = range(len(totals))
    right.barh(rows, rl, height=0.5, color="C0", label="RL actor")
    right.barh(rows, pop, height=0.5, left=rl, color="C1", label="population")
    right.barh(rows, saved, height=0.5, left=[a + b for a, b in zip(rl, pop)], color="none", edgecolor="C1",
               hatch="//", label="population, saved by early termination")
    # The variants' names above their bars rather than as tick labels, which would squeeze the axes.
    for row, name in zip(rows, names):
        right.text(0, row - 0.3, name, va="bottom", fontsize="small")
    right.set_yticks([])
    right.set_ylim(len(totals) - 0.5, -0.9)
    right.set_xlabel("environment steps (mean over seeds)")
    right.legend(fontsize="small", loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3)


def draw(figure, out_dir):
    """Draws one figure of figures.json and writes its PNG."""
    kind = figure["kind"]
    sizes = {"curves": (8, 6.5), "sigma": (12, 4.5), "steps": (9, 9.5)}
    fig = plt.figure(figsize=sizes.get(kind, (8, 5.5)), layout="constrained")
    if kind == "curves":
        draw_curves(fig.subplots(), figure["series"], figure["x_label"], figure["y_label"], figure.get("target"))
    elif kind == "sigma":
        draw_sigma(fig, figure["panels"], figure["x_label"])
    elif kind == "steps":
        draw_steps(fig, figure["shares"], figure["totals"], figure["x_label"])
    else:
        raise ValueError(f"unknown figure kind {kind!r}")
    fig.suptitle(figure["title"])
    fig.savefig(os.path.join(out_dir, figure["file"]), dpi=100, metadata=PNG_METADATA)
    plt.close(fig)


def main(argv):
    """Draws every figure of argv[1] into the directory argv[2]."""
    if len(argv) != 3:
        print("usage: plot_report.py FIGURES_JSON OUT_DIR", file=sys.stderr)
        return 1
    with open(argv[1], encoding="utf-8") as f:
        figures = json.load(f)["figures"]
    for figure in figures:
        draw(figure, argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
