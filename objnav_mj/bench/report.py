"""Summary tables of one run and side-by-side comparisons of several (pandas).

`run_tables(records)` gives overall / per category / per goal room type / per failure mode / VLM
cost tables, and where the records have step timings the time per step of each part
(`step_timing.timing_table`); `compare_table(runs)` gives the paper's Table 2/3 layout (SR and
SPL in percent) with N and 95% intervals (Wilson for SR, fixed-seed bootstrap for SPL);
`paired_table(runs)` gives the first run's SPL and SR minus each other run's on the episodes
both ran, with a paired bootstrap 95% interval. Writers emit Markdown (best value in bold), CSV
(plain numbers) and LaTeX (booktabs, best in bold).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from objnav_mj.bench.failures import PAPER_MODES, FailureMode
from objnav_mj.bench.record_model import GROUPINGS, SUMMARY_COLUMNS, SummaryColumn
from objnav_mj.bench.stats import (
    bootstrap_mean_interval,
    minimum_detectable_difference,
    paired_difference,
    wilson_interval,
)
from objnav_mj.bench.step_timing import timing_table


def records_frame(records: Sequence[dict[str, Any]]) -> pd.DataFrame:
    """Records as a DataFrame sorted by episode_id (completion order does not matter)."""
    df = pd.DataFrame(list(records))
    if df.empty:
        return df
    return df.sort_values("episode_id").reset_index(drop=True)


def _aggregate(values: pd.Series, how: SummaryColumn) -> dict[str, float]:
    """One summary column (and its interval columns) over a set of episodes."""
    name = how.column
    if how.aggregate == "rate_wilson":
        n, k = len(values), int(values.sum())
        lo, hi = wilson_interval(k, n)
        return {name: 100.0 * k / n, f"{name}_lo": 100.0 * lo, f"{name}_hi": 100.0 * hi}
    if how.aggregate == "mean_bootstrap_pct":
        lo, hi = bootstrap_mean_interval(values.to_numpy(float))
        mean = 100.0 * float(values.mean())
        return {name: mean, f"{name}_lo": 100.0 * lo, f"{name}_hi": 100.0 * hi}
    if how.aggregate == "mean_pct":
        return {name: 100.0 * float(values.mean())}
    return {name: float(pd.to_numeric(values, errors="coerce").mean())}


def _summary_row(df: pd.DataFrame, comparison: bool = False) -> dict[str, Any]:
    """N and every summary column of record_model.py (only comparison ones if asked)."""
    row: dict[str, Any] = {"N": len(df)}
    for record_field, how in SUMMARY_COLUMNS:
        if how.in_comparison or not comparison:
            row.update(_aggregate(df[record_field], how))
    return row


def _grouped(df: pd.DataFrame, column: str, label: str) -> pd.DataFrame:
    rows = []
    for value, sub in df.groupby(column, sort=True, dropna=False):
        rows.append({label: value, **_summary_row(sub)})
    return pd.DataFrame(rows)


def failure_table(df: pd.DataFrame) -> pd.DataFrame:
    """Count of each failure mode, as a share of failures and of all episodes."""
    failed = df[~df["success"].astype(bool)]
    counts = failed["failure_mode"].fillna("untagged").value_counts()
    order = [m.value for m in FailureMode] + ["untagged"]
    rows = []
    for mode in order:
        c = int(counts.get(mode, 0))
        if c == 0 and mode == "untagged":
            continue
        rows.append(
            {
                "failure_mode": mode,
                "paper_mode": mode in {m.value for m in PAPER_MODES},
                "count": c,
                "pct_of_failures": 100.0 * c / max(len(failed), 1),
                "pct_of_episodes": 100.0 * c / max(len(df), 1),
            }
        )
    return pd.DataFrame(rows)


def vlm_cost_table(df: pd.DataFrame) -> pd.DataFrame:
    """VLM calls, latency and tokens per episode (and latency per call)."""
    calls = float(df["vlm_calls"].sum())
    return pd.DataFrame(
        [
            {
                "episodes": len(df),
                "calls_per_episode": float(df["vlm_calls"].mean()),
                "latency_s_per_episode": float(df["vlm_latency_s"].mean()),
                "latency_s_per_call": float(df["vlm_latency_s"].sum()) / calls if calls else 0.0,
                "tokens_per_episode": float(df["vlm_tokens"].mean()),
                "parse_failures_per_episode": float(df["parse_failures"].mean()),
                "parse_failure_rate": float(df["parse_failures"].sum()) / calls if calls else 0.0,
                "wall_s_per_episode": float(df["wall_time_s"].mean()),
            }
        ]
    )


def run_tables(records: Sequence[dict[str, Any]]) -> dict[str, pd.DataFrame]:
    """The report's tables, keyed by file stem."""
    df = records_frame(records)
    if df.empty:
        raise ValueError("the run has no finished episodes yet")
    tables = {
        "overall": pd.DataFrame([_summary_row(df)]),
        **{stem: _grouped(df, column, label) for stem, column, label in GROUPINGS},
        "failure_modes": failure_table(df),
        "vlm_cost": vlm_cost_table(df),
    }
    timing = timing_table(records)  # runs recorded before step timings have none
    if timing is not None:
        tables["step_timing"] = timing
    return tables


@dataclass
class RunResult:
    """One run's label and records, for comparison tables; `privileged`: its agent read
    ground truth (a ceiling, not an agent)."""

    label: str
    records: list[dict[str, Any]]
    privileged: bool = False


KIND_COLUMN = "kind"
"""Column saying `agent` or `privileged`, present only in tables with a privileged run."""
PRIVILEGED = "privileged"


def _kind(run: RunResult) -> str:
    return PRIVILEGED if run.privileged else "agent"


def compare_table(runs: Sequence[RunResult]) -> pd.DataFrame:
    """One row per run: N, SR and SPL in percent with their 95% intervals. With privileged
    runs among them, agents come first, then the privileged ones, and a `kind` column says
    which is which (best values are marked among the agents only)."""
    marked = any(r.privileged for r in runs)
    rows = []
    for run in sorted(runs, key=lambda r: r.privileged):  # stable: agents first
        head: dict[str, Any] = {"run": run.label}
        if marked:
            head[KIND_COLUMN] = _kind(run)
        df = records_frame(run.records)
        if df.empty:
            rows.append({**head, "N": 0})
            continue
        rows.append({**head, **_summary_row(df, comparison=True)})
    return pd.DataFrame(rows)


MDE_COLUMN = "SPL_mde80"
"""Paired table column: the smallest SPL difference (points) its episodes detect at 80% power."""


def paired_table(runs: Sequence[RunResult]) -> pd.DataFrame:
    """One row per run after the first: the first run's SPL and SR minus that run's, in
    points, over the episodes both ran, with paired bootstrap 95% intervals, and the smallest
    SPL difference those episodes could detect at 80% power (`MDE_COLUMN`)."""
    if len(runs) < 2:
        raise ValueError("a paired comparison needs at least two runs")
    first = runs[0]
    base = {r["episode_id"]: r for r in first.records}
    rows = []
    for run in runs[1:]:
        other = {r["episode_id"]: r for r in run.records}
        common = sorted(set(base) & set(other))
        row: dict[str, Any] = {"run": first.label, "vs": run.label}
        if any(r.privileged for r in runs):
            row[KIND_COLUMN] = f"{_kind(first)} - {_kind(run)}"
        row["N"] = len(common)
        for metric, column in (("spl", "SPL_diff"), ("success", "SR_diff")):
            a = [float(base[e][metric]) for e in common]
            b = [float(other[e][metric]) for e in common]
            mean, lo, hi = paired_difference(a, b)
            row.update({column: 100 * mean, f"{column}_lo": 100 * lo, f"{column}_hi": 100 * hi})
            if metric == "spl":
                row[MDE_COLUMN] = 100 * minimum_detectable_difference(a, b)
        rows.append(row)
    return pd.DataFrame(rows)


# --- writers ---------------------------------------------------------------------------------

BEST_COLUMNS = ("SR", "SPL")


def _fmt(value: Any, digits: int = 1) -> str:  # noqa: ANN401
    if value is None:
        return "-"
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if isinstance(value, float | np.floating):
        return "-" if not np.isfinite(value) else f"{value:.{digits}f}"
    return str(value)


DIFF_SUFFIX = "_diff"


def _signed(value: Any) -> str:  # noqa: ANN401
    """A difference with its sign, one decimal ('-' when undefined)."""
    v = float(value)
    return "-" if not np.isfinite(v) else f"{v:+.1f}"


@dataclass(frozen=True)
class DisplayColumn:
    """One shown column of a table: its header, its cells as text, which cells are best."""

    name: str
    cells: list[str]
    best: list[bool]
    text: bool  # holds labels (left-aligned), not numbers


def display_columns(df: pd.DataFrame, mark_best: bool) -> list[DisplayColumn]:
    """A table's cells as text, the one formatting every writer shares (Markdown, LaTeX, HTML):
    X_lo / X_hi merged into an 'X 95% CI' column, small costs and fractions with three decimals,
    differences signed, and (with `mark_best`, for more than one row) the best SR / SPL marked."""
    best: dict[str, float] = {}
    eligible = (
        (df[KIND_COLUMN] != PRIVILEGED).to_numpy() if KIND_COLUMN in df else np.ones(len(df), bool)
    )  # a privileged ceiling is never "the best agent"
    if mark_best and eligible.sum() > 1:
        for col in BEST_COLUMNS:
            if col in df:
                best[col] = float(pd.to_numeric(df[col][eligible], errors="coerce").max())
    out = []
    for col in df.columns:
        if col.endswith("_lo") or col.endswith("_hi"):
            continue
        precise = col.endswith(("_s", "_ms", "_rate")) or "per_" in col  # costs, fractions
        signed = col.endswith(DIFF_SUFFIX)  # a difference: +1.4, interval -2.9 to +6.8
        values = list(df[col])
        marks = [
            col in best and bool(ok) and bool(np.isclose(float(v), best[col]))
            for v, ok in zip(values, eligible, strict=True)
        ]
        text = [isinstance(v, str) for v in values]
        cells = [_signed(v) if signed else _fmt(v, 3 if precise else 1) for v in values]
        out.append(DisplayColumn(col, cells, marks, any(text)))
        if f"{col}_lo" in df:
            cells = [
                f"{_signed(lo)} to {_signed(hi)}" if signed else f"{_fmt(lo)}-{_fmt(hi)}"
                for lo, hi in zip(df[f"{col}_lo"], df[f"{col}_hi"], strict=True)
            ]
            out.append(DisplayColumn(f"{col} 95% CI", cells, [False] * len(cells), False))
    return out


def _display_frame(df: pd.DataFrame, bold: str | None) -> pd.DataFrame:
    """Strings for Markdown/LaTeX: intervals merged into 'lo-hi', best values in bold."""
    out = pd.DataFrame(index=df.index)
    for col in display_columns(df, mark_best=bold is not None):
        out[col.name] = [
            bold.format(c) if (b and bold is not None) else c
            for c, b in zip(col.cells, col.best, strict=True)
        ]
    return out


UNITS = {
    "SR": "SR (%)",
    "SPL": "SPL (%)",
    "SoftSPL": "SoftSPL (%)",
    "SPL_diff": "SPL diff (points)",
    "SPL_diff 95% CI": "SPL diff 95% CI",
    "SR_diff": "SR diff (points)",
    "SR_diff 95% CI": "SR diff 95% CI",
    "SPL_mde80": "SPL MDE, 80% power (points)",
}
"""Column headers with units, as the paper's tables."""


def rename_percent(df: pd.DataFrame) -> pd.DataFrame:
    """Column headers with units, as the paper's tables."""
    return df.rename(columns=lambda c: UNITS.get(c, c))


def to_markdown(df: pd.DataFrame, bold: bool = False) -> str:
    """Markdown table; with `bold`, the best SR/SPL of the rows in bold."""
    return rename_percent(_display_frame(df, "**{}**" if bold else None)).to_markdown(
        index=False, disable_numparse=True
    )


def _latex_escape(text: str) -> str:
    for a, b in (
        ("\\", r"\textbackslash{}"),
        ("_", r"\_"),
        ("%", r"\%"),
        ("&", r"\&"),
        ("#", r"\#"),
    ):
        text = text.replace(a, b)
    return text


def to_latex(df: pd.DataFrame, caption: str = "", bold: bool = False) -> str:
    """booktabs LaTeX table; with `bold`, the best SR/SPL of the rows in bold."""
    disp = _display_frame(df, "@@BOLD@@{}@@END@@" if bold else None)
    disp = disp.map(_latex_escape)
    disp.columns = [_latex_escape(c) for c in rename_percent(disp).columns]
    tex = disp.to_latex(index=False, caption=caption or None, escape=False)
    return tex.replace("@@BOLD@@", r"\textbf{").replace("@@END@@", "}")


def write_tables(
    tables: dict[str, pd.DataFrame], out_dir: Path, title: str, bold: bool = False
) -> Path:
    """Each table as <stem>.csv and <stem>.tex, all of them in one summary.md."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    parts = [f"# {title}", ""]
    for stem, df in tables.items():
        df.to_csv(out_dir / f"{stem}.csv", index=False, float_format="%.4f")
        (out_dir / f"{stem}.tex").write_text(
            to_latex(df, caption=f"{title}: {stem}", bold=bold) + "\n"
        )
        parts += [f"## {stem.replace('_', ' ')}", "", to_markdown(df, bold=bold), ""]
    md = out_dir / "summary.md"
    md.write_text("\n".join(parts))
    return md
