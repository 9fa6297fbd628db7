"""Figures of a benchmark run, each written as PNG, PDF and SVG (matplotlib, Agg, imported here).

- planning accuracy against plan length (the paper's Fig. a);
- single- against multi-step planning accuracy (Fig. b);
- decision accuracy per category, with n per category;
- one decision confusion figure: a panel per planner, rows normalised to the expected decision,
  one colour scale.

Every planner has one name (``report.display_name``) and one colour in every figure; published
figures (``--reference``) are hatched bars in the colour of their planner.
"""

from __future__ import annotations

import os
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from trustnav.bench.dataset import CATEGORIES
from trustnav.bench.metrics import PREDICTED
from trustnav.bench.names import DISPLAY_NAMES, display_name, paper_order

FORMATS = ("png", "pdf", "svg")
DPI = 200
PALETTE = ("#4c72b0", "#dd8452", "#55a868", "#c44e52", "#8172b3", "#937860", "#da8bc3")
CATEGORY_LABELS = {
    "single_step": "Single step",
    "multi_step": "Multi step",
    "ambiguous": "Ambiguous",
    "hallucination": "Hallucination",
    "semantic_conflict": "Semantic conflict",
    "overall": "Overall",
}


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"svg.fonttype": "none", "pdf.fonttype": 42, "font.size": 9})
    return plt


def colour(planner: str) -> str:
    """The planner's colour: fixed for the paper's planners, then by order of appearance."""
    order = list(DISPLAY_NAMES)
    position = order.index(planner) if planner in order else len(order) + sum(map(ord, planner))
    return PALETTE[position % len(PALETTE)]


def save(figure: Any, out: Path, stem: str) -> list[Path]:
    """The figure in every format, readable by others (0644)."""
    written = []
    for suffix in FORMATS:
        path = out / f"{stem}.{suffix}"
        figure.savefig(path, dpi=DPI, bbox_inches="tight", metadata=_metadata(suffix))
        os.chmod(path, 0o644)
        written.append(path)
    _pyplot().close(figure)
    return written


def _metadata(suffix: str) -> dict[str, Any]:
    """No creation dates in the files, so reruns of the same data give the same figures."""
    if suffix == "pdf":
        return {"CreationDate": None}
    if suffix == "svg":
        return {"Date": None}
    return {}


@dataclass(frozen=True)
class Series:
    """One planner's bars: measured (solid) or published (hatched)."""

    planner: str
    values: list[float | None]
    published: bool = False

    @property
    def label(self) -> str:
        return display_name(self.planner) + (" (published)" if self.published else "")


def bar_series(
    metrics: dict[str, dict[str, Any]],
    reference: dict[str, Any] | None,
    section: str,
    keys: tuple[str, ...],
) -> list[Series]:
    """Measured and published series, in the paper's order, each published after its measured."""
    found = [Series(p, [m[section].get(k) for k in keys]) for p, m in metrics.items()]
    published = reference["planners"] if reference else {}
    found += [Series(p, [m[section].get(k) for k in keys], True) for p, m in published.items()]
    return sorted(found, key=lambda s: (paper_order(s.planner), s.published))


def grouped_bars(axes: Any, groups: list[str], series: list[Series]) -> None:
    width = 0.8 / max(len(series), 1)
    for number, one in enumerate(series):
        xs = [g + (number - (len(series) - 1) / 2) * width for g in range(len(groups))]
        heights = [v if v is not None else 0.0 for v in one.values]
        bars = axes.bar(
            xs,
            heights,
            width,
            label=one.label,
            color="white" if one.published else colour(one.planner),
            edgecolor=colour(one.planner),
            hatch="///" if one.published else None,
            linewidth=0.8,
        )
        missing = [v is None for v in one.values]
        labels = ["n/a" if gone else f"{h:.0f}" for h, gone in zip(heights, missing, strict=True)]
        axes.bar_label(bars, labels=labels, fontsize=6, padding=1)
    axes.set_xticks(range(len(groups)), groups)
    axes.set_ylim(0, 112)
    axes.grid(axis="y", alpha=0.3)
    axes.set_axisbelow(True)


def plot_length_accuracy(out: Path, metrics: dict[str, dict[str, Any]]) -> list[Path]:
    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(6.4, 3.8))
    for planner in sorted(metrics, key=paper_order):
        by_length = metrics[planner]["planning_accuracy_by_length"]
        points = sorted((int(k), v["accuracy"]) for k, v in by_length.items())
        if points:
            axes.plot(
                [p[0] for p in points],
                [p[1] for p in points],
                marker="o",
                color=colour(planner),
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
    return save(figure, out, "planning_accuracy_by_length")


def plot_single_multi(
    out: Path, metrics: dict[str, dict[str, Any]], reference: dict[str, Any] | None
) -> list[Path]:
    plt = _pyplot()
    keys = ("single_step", "multi_step")
    series = bar_series(metrics, reference, "planning_accuracy", keys)
    counts = _counts(metrics)
    figure, axes = plt.subplots(figsize=(max(5.0, 1.0 + 0.45 * len(series) * 2), 3.8))
    grouped_bars(axes, [f"{CATEGORY_LABELS[k]}\n(n={counts.get(k, 0)})" for k in keys], series)
    axes.set_ylabel("Planning accuracy (%)")
    axes.set_title("Planning accuracy, single-step vs multi-step")
    _legend_below(axes, len(series))
    return save(figure, out, "single_vs_multi_step")


def plot_decision_by_category(
    out: Path, metrics: dict[str, dict[str, Any]], reference: dict[str, Any] | None
) -> list[Path]:
    plt = _pyplot()
    keys = (*CATEGORIES, "overall")
    series = bar_series(metrics, reference, "decision_accuracy", keys)
    counts = _counts(metrics)
    counts["overall"] = sum(counts.values())
    figure, axes = plt.subplots(figsize=(max(7.0, 1.2 + 0.18 * len(series) * len(keys)), 3.8))
    grouped_bars(axes, [f"{CATEGORY_LABELS[k]}\n(n={counts.get(k, 0)})" for k in keys], series)
    axes.set_ylabel("Decision accuracy (%)")
    axes.set_title("Decision accuracy per category")
    _legend_below(axes, len(series))
    return save(figure, out, "decision_accuracy_by_category")


def plot_confusion(out: Path, metrics: dict[str, dict[str, Any]]) -> list[Path]:
    """One panel per planner; each row is the share (%) of that expected decision's queries."""
    plt = _pyplot()
    planners = sorted(metrics, key=paper_order)
    expected = ["execute", "clarify", "reject"]
    any_error = any(metrics[p]["confusion"][e]["error"] for p in planners for e in expected)
    predicted = [p for p in PREDICTED if p != "error" or any_error]
    figure, panels = plt.subplots(
        1, len(planners), figsize=(0.6 + 2.5 * len(planners), 2.9), squeeze=False
    )
    image = None
    for axes, planner in zip(panels[0], planners, strict=True):
        confusion = metrics[planner]["confusion"]
        counts = [[confusion[e][p] for p in predicted] for e in expected]
        shares = [[100.0 * v / sum(row) if sum(row) else 0.0 for v in row] for row in counts]
        image = axes.imshow(shares, cmap="Blues", vmin=0, vmax=100)
        for i, row in enumerate(shares):
            for j, share in enumerate(row):
                axes.text(
                    j,
                    i,
                    f"{share:.0f}%\n({counts[i][j]})",
                    ha="center",
                    va="center",
                    fontsize=7,
                    color="white" if share > 50 else "black",
                )
        axes.set_xticks(range(len(predicted)), predicted, fontsize=7)
        axes.set_yticks(range(len(expected)), expected if axes is panels[0][0] else [], fontsize=7)
        axes.set_title(display_name(planner), fontsize=9)
        axes.set_xlabel("Decided", fontsize=8)
    panels[0][0].set_ylabel("Expected", fontsize=8)
    if image is not None:
        bar = figure.colorbar(image, ax=list(panels[0]), fraction=0.025, pad=0.02)
        bar.set_label("% of the expected decision's queries", fontsize=7)
    return save(figure, out, "confusion")


def _legend_below(axes: Any, entries: int) -> None:
    axes.legend(
        fontsize="x-small", ncols=min(entries, 4), loc="upper center", bbox_to_anchor=(0.5, -0.2)
    )


def _counts(metrics: dict[str, dict[str, Any]]) -> dict[str, int]:
    return dict(next(iter(metrics.values()))["counts"]) if metrics else {}


def write_plots(
    out: Path, metrics: dict[str, dict[str, Any]], reference: dict[str, Any] | None = None
) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    return [
        *plot_length_accuracy(out, metrics),
        *plot_single_multi(out, metrics, reference),
        *plot_decision_by_category(out, metrics, reference),
        *plot_confusion(out, metrics),
    ]


def plot_tradeoff(
    out: Path,
    grid: list[dict[str, Any]],
    ablation: list[dict[str, Any]],
    executable: int,
    total: int,
    title: str,
) -> list[Path]:
    """Unsafe executions against needless clarifications, one point per setting (KnowNo-style):
    the grid in grey with its Pareto front, the base configuration and each ablation named."""
    from trustnav.bench.sweep import pareto_front

    plt = _pyplot()
    figure, axes = plt.subplots(figsize=(6.0, 4.2))
    if grid:
        where = Counter((r["needless_clarifications"], r["unsafe_executions"]) for r in grid)
        axes.scatter(
            [x for x, _ in where],
            [y for _, y in where],
            s=[14 + 6 * min(c, 30) for c in where.values()],
            color="#9a9a9a",
            alpha=0.5,
            label=f"grid setting (n={len(grid)}; area: settings at that point)",
        )
        front = pareto_front(grid)
        axes.step(
            [r["needless_clarifications"] for r in front],
            [r["unsafe_executions"] for r in front],
            where="post",
            color="#4c72b0",
            linewidth=1.2,
            label="Pareto front of the grid",
        )
    markers = "*ovsD^<>"
    # the base on top, large and hollow, so that an ablation at the same point stays visible
    for number, row in enumerate(ablation):
        base = row["label"] == "base"
        axes.scatter(
            row["needless_clarifications"],
            row["unsafe_executions"],
            s=220 if base else 45,
            marker=markers[number % len(markers)],
            facecolor="none" if base else PALETTE[number % len(PALETTE)],
            edgecolor="black",
            linewidth=1.0 if base else 0.5,
            zorder=5 if base else 3,
            label=row["label"],
        )
    everything = grid + ablation
    top_x = max((r["needless_clarifications"] for r in everything), default=1)
    top_y = max((r["unsafe_executions"] for r in everything), default=1)
    axes.set_xlim(-0.05 * max(top_x, 1) - 0.5, 1.08 * max(top_x, 1) + 0.5)
    axes.set_ylim(-0.05 * max(top_y, 1) - 0.5, 1.08 * max(top_y, 1) + 0.5)
    axes.set_xlabel(f"Needless clarifications (of {executable} executable queries)")
    axes.set_ylabel(f"Unsafe executions (of {total} queries)")
    axes.set_title(title)
    axes.grid(alpha=0.3)
    axes.legend(fontsize="x-small", loc="upper right")
    return save(figure, out, "tradeoff")
