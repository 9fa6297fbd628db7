"""PNG plots of a benchmark run (matplotlib with the Agg backend, imported only here).

Planning accuracy against plan length (the paper's Fig. a), single- against multi-step planning
accuracy (Fig. b) and one decision confusion matrix per planner.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from trustnav.bench.metrics import PREDICTED
from trustnav.bench.report import display_name


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_length_accuracy(path: Path, metrics: dict[str, dict[str, Any]]) -> None:
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(6.4, 4.2))
    for planner, m in metrics.items():
        points = sorted(
            (int(k), v["accuracy"]) for k, v in m["planning_accuracy_by_length"].items()
        )
        if points:
            axes.plot(
                [p[0] for p in points],
                [p[1] for p in points],
                marker="o",
                label=display_name(planner),
            )
    counts = next(iter(metrics.values()))["planning_accuracy_by_length"] if metrics else {}
    lengths = sorted(int(k) for k in counts)
    axes.set_xticks(lengths, [f"{k}\n(n={counts[str(k)]['n']})" for k in lengths])
    axes.set_xlabel("Plan length (ground-truth targets)")
    axes.set_ylabel("Planning accuracy (%)")
    axes.set_ylim(-3, 103)
    axes.set_title("Planning accuracy by plan length")
    axes.grid(alpha=0.3)
    axes.legend(fontsize="small")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def plot_single_multi(path: Path, metrics: dict[str, dict[str, Any]]) -> None:
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(6.4, 4.2))
    planners = list(metrics)
    width = 0.38
    for offset, (column, label) in enumerate(
        (("single_step", "Single-step"), ("multi_step", "Multi-step"))
    ):
        values = [metrics[p]["planning_accuracy"][column] or 0.0 for p in planners]
        xs = [i + (offset - 0.5) * width for i in range(len(planners))]
        bars = axes.bar(xs, values, width, label=label)
        axes.bar_label(bars, fmt="%.1f", fontsize="x-small")
    axes.set_xticks(range(len(planners)), [display_name(p).split(": ")[-1] for p in planners])
    axes.set_ylabel("Planning accuracy (%)")
    axes.set_ylim(0, 110)
    axes.set_title("Single-step vs multi-step planning accuracy")
    axes.legend(fontsize="small")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def plot_confusion(path: Path, planner: str, confusion: dict[str, dict[str, int]]) -> None:
    plt = _pyplot()
    expected = list(confusion)
    predicted = [p for p in PREDICTED if p != "error" or any(confusion[e][p] for e in expected)]
    grid = [[confusion[e][p] for p in predicted] for e in expected]
    figure, axes = plt.subplots(figsize=(4.8, 4.0))
    image = axes.imshow(grid, cmap="Blues")
    peak = max((v for row in grid for v in row), default=0)
    for i, row in enumerate(grid):
        for j, value in enumerate(row):
            colour = "white" if peak and value > peak / 2 else "black"
            axes.text(j, i, str(value), ha="center", va="center", color=colour)
    axes.set_xticks(range(len(predicted)), predicted)
    axes.set_yticks(range(len(expected)), expected)
    axes.set_xlabel("Predicted decision")
    axes.set_ylabel("Expected decision")
    axes.set_title(f"Decisions: {display_name(planner)}", fontsize="medium")
    figure.colorbar(image, ax=axes, fraction=0.046, pad=0.04)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def write_plots(out: Path, metrics: dict[str, dict[str, Any]]) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    length_path = out / "planning_accuracy_by_length.png"
    bars_path = out / "single_vs_multi_step.png"
    plot_length_accuracy(length_path, metrics)
    plot_single_multi(bars_path, metrics)
    written = [length_path, bars_path]
    for planner, m in metrics.items():
        path = out / f"confusion_{planner}.png"
        plot_confusion(path, planner, m["confusion"])
        written.append(path)
    return written
