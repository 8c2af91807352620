"""Bar charts for the HTML pages (matplotlib, Agg): SR / SPL by group, failure-mode shares.

Inputs are the runner's report tables (`objnav_mj.bench.report.run_tables` /
`compare_table`), so the charts show exactly the numbers in the tables next to them.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

SR_COLOUR = "#4c72b0"
SPL_COLOUR = "#dd8452"


def _figure(n_groups: int, height: float = 3.4) -> tuple[Any, Any]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt.subplots(figsize=(max(4.5, 0.9 * n_groups + 2.0), height), dpi=100,
                        layout="constrained")  # fmt: skip


def _save(fig: Any, path: Path) -> Path:  # noqa: ANN401
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


def _sr_errors(df: Any) -> np.ndarray | None:  # noqa: ANN401 - DataFrame
    """2 x N asymmetric error bars from SR_lo / SR_hi (Wilson interval), if present."""
    if "SR_lo" not in df or "SR_hi" not in df:
        return None
    sr = df["SR"].to_numpy(float)
    return np.vstack([sr - df["SR_lo"].to_numpy(float), df["SR_hi"].to_numpy(float) - sr])


def sr_spl_chart(df: Any, label_column: str, title: str, path: Path) -> Path:  # noqa: ANN401
    """Grouped bars of SR and SPL (percent) per row of a report table, SR with its 95% CI."""
    labels = [str(v).replace("_", " ") for v in df[label_column]]
    if "N" in df:
        labels = [f"{name}\nN={int(n)}" for name, n in zip(labels, df["N"], strict=True)]
    x = np.arange(len(labels))
    fig, ax = _figure(len(labels))
    w = 0.38
    ax.bar(x - w / 2, df["SR"], w, yerr=_sr_errors(df), capsize=3, color=SR_COLOUR, label="SR")
    ax.bar(x + w / 2, df["SPL"], w, color=SPL_COLOUR, label="SPL")
    ax.set_xticks(x, labels, rotation=20 if len(labels) > 4 else 0, ha="right" if len(labels) > 4
                  else "center")  # fmt: skip
    ax.set_ylim(0, 105)
    ax.set_ylabel("%")
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    return _save(fig, path)


def failure_chart(df: Any, n_episodes: int, n_success: int, path: Path) -> Path:  # noqa: ANN401
    """Horizontal bars: share of all episodes per outcome (success, then each failure mode)."""
    rows = [("success", 100.0 * n_success / max(n_episodes, 1))]
    rows += [
        (str(m), float(p))
        for m, p, c in zip(df["failure_mode"], df["pct_of_episodes"], df["count"], strict=True)
        if int(c) > 0
    ]
    fig, ax = _figure(4, height=0.45 * len(rows) + 1.4)
    y = np.arange(len(rows))
    colours = ["#55a868"] + ["#c44e52"] * (len(rows) - 1)
    ax.barh(y, [p for _, p in rows], color=colours)
    ax.set_yticks(y, [m.replace("_", " ") for m, _ in rows])
    ax.invert_yaxis()
    for k, (_, p) in enumerate(rows):
        ax.text(p + 1.0, k, f"{p:.0f}%", va="center", fontsize=8)
    ax.set_xlim(0, 110)
    ax.set_xlabel("% of episodes")
    ax.set_title(f"outcomes of {n_episodes} episodes")
    ax.grid(axis="x", alpha=0.3)
    return _save(fig, path)


def grouped_runs_chart(
    values: dict[str, dict[str, float]], title: str, ylabel: str, path: Path
) -> Path:
    """Bars per group (x) and run (colour): values[run][group]."""
    runs = list(values)
    groups = sorted({g for v in values.values() for g in v})
    x = np.arange(len(groups))
    fig, ax = _figure(len(groups) * max(1, len(runs)) // 2 + 1)
    w = 0.8 / max(len(runs), 1)
    for k, run in enumerate(runs):
        ax.bar(x - 0.4 + w * (k + 0.5), [values[run].get(g, 0.0) for g in groups], w, label=run)
    ax.set_xticks(x, [g.replace("_", " ") for g in groups], rotation=20, ha="right")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    return _save(fig, path)


def quality_curve_chart(
    curve: Any,  # noqa: ANN401 - DataFrame: x, SPL, SPL_lo, SPL_hi, one row per point
    lines: Any,  # noqa: ANN401 - DataFrame: label, SPL, one row per horizontal line
    curve_label: str,
    x_label: str,
    title: str,
    path: Path,
) -> Path:
    """SPL (with its 95% CI) against a scorer-quality dial, reference runs as horizontal lines:
    where a scorer's SPL sits between no information and a privileged ceiling."""
    fig, ax = _figure(6, height=3.6)
    x = curve["x"].to_numpy(float)
    spl = curve["SPL"].to_numpy(float)
    err = np.vstack([spl - curve["SPL_lo"].to_numpy(float), curve["SPL_hi"].to_numpy(float) - spl])
    ax.errorbar(x, spl, yerr=err, marker="o", capsize=3, color=SPL_COLOUR,
                label=curve_label)  # fmt: skip
    styles = ("--", ":", "-.", (0, (5, 1)))
    for k, (label, value) in enumerate(zip(lines["label"], lines["SPL"], strict=True)):
        ax.axhline(float(value), ls=styles[k % len(styles)], color="0.3", lw=1.2,
                   label=f"{label} ({float(value):.1f})")  # fmt: skip
    ax.set_xlabel(x_label)
    ax.set_ylabel("SPL (%)")
    ax.set_ylim(0, 105)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, path)
