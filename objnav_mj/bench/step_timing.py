"""Where a step's time goes: per-part timings of every step, kept in each episode's record.

The runner times each step of an episode loop with `time.perf_counter` (wall clock, ms): the
simulator (`env.step`), the agent's own parts (`Agent.last_timing`, the parts of
`objnav_mj.agent.records.AGENT_TIMING_PARTS`; an agent without that breakdown, the oracle or
a custom one, counts its whole `act` as `policy`) and the runner's own work between them
(`runner`: the next observation, the info kept, the semantic switch). The step itself is timed
around all of it, so the parts' sum can be checked against it.

A record keeps, per part, the episode's total and a histogram of its per-step values in bins a
fortieth of a decade wide (6% apart), so medians and 95th percentiles over a whole run come
from the records alone, within 3%, at about a hundred bytes a part. `timing_table` is the
report's table of them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from objnav_mj.agent.records import AGENT_TIMING_PARTS

STEP_PARTS: tuple[str, ...] = ("sim", *AGENT_TIMING_PARTS, "runner")
"""The parts of a step, in the table's order; they add up to the measured step."""

PART_LABELS: dict[str, str] = {
    "sim": "simulation (env.step)",
    "detector_network": "detector network",
    "detector_rest": "detector rest",
    "mapping": "mapping and value map",
    "scorer": "scorer exchange",
    "policy": "planner and policy",
    "runner": "runner",
}
"""How the report names each part."""

OWN_WORK_EXCLUDES: tuple[str, ...] = ("sim", "detector_network")
"""The parts left out of `own_work`, each step's agent and runner work beside the simulator and
the detector's network (which have budgets of their own): its median is a per-step figure,
which the parts' own medians cannot give (medians do not add up)."""

CLOCK = "perf_counter"
"""The clock of every figure: wall time (`time.perf_counter`), in milliseconds."""

BINS_PER_DECADE = 40
ZERO_MS = 1e-3
"""Values under a microsecond count as zero (a part the step did not have)."""


def _bin(ms: np.ndarray) -> np.ndarray:
    return np.floor(np.log10(ms) * BINS_PER_DECADE).astype(np.int64)


def histogram(values_ms: Sequence[float]) -> dict[str, Any]:
    """One part of one episode: its total, its zero count and its per-step histogram."""
    v = np.asarray(values_ms, dtype=np.float64)
    pos = v[v >= ZERO_MS]
    out: dict[str, Any] = {"sum_ms": round(float(v.sum()), 3), "zeros": int(v.size - pos.size)}
    if pos.size:
        k = _bin(pos)
        lo = int(k.min())
        out["first_bin"] = lo
        out["counts"] = np.bincount(k - lo).tolist()
    else:
        out["first_bin"], out["counts"] = 0, []
    return out


def merged_quantiles(hists: Sequence[dict[str, Any]], qs: Sequence[float]) -> list[float]:
    """Quantiles (0..1) of the per-step values behind several histograms (a bin's geometric
    centre; 0 for the zeros)."""
    zeros = sum(int(h["zeros"]) for h in hists)
    filled = [h for h in hists if h["counts"]]
    if not filled and not zeros:
        return [math.nan for _ in qs]
    lo = min((int(h["first_bin"]) for h in filled), default=0)
    hi = max((int(h["first_bin"]) + len(h["counts"]) for h in filled), default=lo)
    counts = np.zeros(hi - lo, np.int64)
    for h in filled:
        start = int(h["first_bin"]) - lo
        counts[start : start + len(h["counts"])] += np.asarray(h["counts"], np.int64)
    cum = np.cumsum(np.concatenate([[zeros], counts]))
    n = int(cum[-1])
    out = []
    for q in qs:
        rank = min(int(math.floor(q * (n - 1))), n - 1) + 1  # nearest rank, 1-based
        i = int(np.searchsorted(cum, rank))
        out.append(0.0 if i == 0 else 10.0 ** ((lo + i - 1 + 0.5) / BINS_PER_DECADE))
    return out


class StepTimer:
    """Collects one episode's step timings; `record()` is the record's `step_timing`."""

    def __init__(self) -> None:
        self.steps: list[float] = []
        self.own_work: list[float] = []
        self.parts: dict[str, list[float]] = {p: [] for p in STEP_PARTS}
        self.outside_ms = 0.0  # reset before the first step, records and step file after

    def add(self, step_ms: float, parts: dict[str, float]) -> None:
        """One step: its measured time and its parts (absent parts count 0)."""
        unknown = set(parts) - set(STEP_PARTS)
        if unknown:
            raise ValueError(f"unknown step timing parts {sorted(unknown)}; use {STEP_PARTS}")
        self.steps.append(step_ms)
        for p in STEP_PARTS:
            self.parts[p].append(parts.get(p, 0.0))
        self.own_work.append(sum(v for p, v in parts.items() if p not in OWN_WORK_EXCLUDES))

    def record(self) -> dict[str, Any]:
        """JSON-able summary: the clock, the step count, the step, each part and `own_work`."""
        return {
            "clock": CLOCK,
            "steps": len(self.steps),
            "step": histogram(self.steps),
            "parts": {p: histogram(v) for p, v in self.parts.items()},
            "own_work": histogram(self.own_work),
            "outside_steps_ms": round(self.outside_ms, 3),
        }


def agent_parts(agent: Any, act_ms: float) -> dict[str, float]:  # noqa: ANN401 - any agent
    """The agent's parts of this step: its own breakdown, else all of `act` as `policy`."""
    timing = getattr(agent, "last_timing", None)
    if isinstance(timing, dict) and timing:
        return {p: float(timing.get(p, 0.0)) for p in AGENT_TIMING_PARTS}
    return {"policy": act_ms}


def timing_table(records: Sequence[dict[str, Any]]) -> pd.DataFrame | None:
    """Median, 95th percentile and mean ms per step of each part and of the measured step,
    and each part's share of the step (mean over mean); None when no record has timings."""
    timed = [r["step_timing"] for r in records if isinstance(r.get("step_timing"), dict)]
    steps = sum(int(t["steps"]) for t in timed)
    if not timed or steps == 0:
        return None
    step_mean = sum(float(t["step"]["sum_ms"]) for t in timed) / steps
    rows = []

    def row(label: str, hists: list[dict[str, Any]] | None, total_ms: float) -> dict[str, Any]:
        med, p95 = merged_quantiles(hists, (0.5, 0.95)) if hists else (math.nan, math.nan)
        mean = total_ms / steps
        return {
            "part": label,
            "median_ms": med,
            "p95_ms": p95,
            "mean_ms": mean,
            "share_pct": 100.0 * mean / step_mean if step_mean > 0 else math.nan,
        }

    parts_total = 0.0
    for p in STEP_PARTS:
        hists = [t["parts"][p] for t in timed if p in t["parts"]]
        total = sum(float(h["sum_ms"]) for h in hists)
        parts_total += total
        rows.append(row(PART_LABELS[p], hists, total))
    rows.append(row("sum of the parts", None, parts_total))
    rows.append(row("step (measured)", [t["step"] for t in timed], step_mean * steps))
    own = [t["own_work"] for t in timed if "own_work" in t]
    if len(own) == len(timed):
        total = sum(float(h["sum_ms"]) for h in own)
        rows.append(row("all but simulation and network", own, total))
    outside = row("outside the steps (reset, records)", None, 0.0)
    outside["mean_ms"] = sum(float(t.get("outside_steps_ms", 0.0)) for t in timed) / steps
    outside["share_pct"] = math.nan
    rows.append(outside)
    return pd.DataFrame(rows)
