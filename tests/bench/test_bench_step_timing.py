"""Step timing: every run's records say where each step's time went, and the parts add up.

A real short run on the `mini` split (full agent, learned detector, prior scorer, MuJoCo
rendering) checks the parts against the measured step; the histograms are checked against
numpy's percentiles on seeded values.
"""

from __future__ import annotations

import numpy as np
import pytest

from objnav_mj.bench.config import build_run_config
from objnav_mj.bench.records import deterministic_view, read_records
from objnav_mj.bench.runner import run_benchmark
from objnav_mj.bench.step_timing import (
    BINS_PER_DECADE,
    STEP_PARTS,
    StepTimer,
    histogram,
    merged_quantiles,
    timing_table,
)

BIN_RATIO = 10.0 ** (1.0 / BINS_PER_DECADE)


def test_merged_histograms_give_the_quantiles_within_a_bin():
    rng = np.random.default_rng(7)
    episodes = [rng.lognormal(1.0 + 0.2 * i, 0.6, size=150 + 40 * i) for i in range(4)]
    episodes[1][:20] = 0.0  # a part some steps did not have
    hists = [histogram(v) for v in episodes]
    values = np.concatenate(episodes)
    for q, got in zip((0.5, 0.95), merged_quantiles(hists, (0.5, 0.95)), strict=True):
        want = float(np.quantile(values, q, method="lower"))
        assert want / BIN_RATIO <= got <= want * BIN_RATIO
    assert sum(h["sum_ms"] for h in hists) == pytest.approx(values.sum(), rel=1e-6)
    assert merged_quantiles([histogram([0.0, 0.0, 5.0])], (0.5,)) == [0.0]


def test_unknown_part_is_refused():
    with pytest.raises(ValueError, match="unknown step timing parts"):
        StepTimer().add(1.0, {"rendering": 1.0})


def test_records_without_timings_give_no_table():
    assert timing_table([{"episode_id": "a", "step_timing": None}]) is None


def test_a_real_run_accounts_for_every_millisecond(tmp_path):
    flags = {"split": "mini", "workers": 1, "max_episodes": 1}
    config = build_run_config(None, flags, ["sim.max_steps=30"])
    assert config.agent.detector.kind == "learned" and config.vlm.backend == "prior"
    out = tmp_path / "run"
    summary = run_benchmark(config, out, progress=False)
    (record,) = read_records(out)
    timing = record["step_timing"]
    assert timing["clock"] == "perf_counter"
    assert timing["steps"] == record["num_steps"] == sum(timing["step"]["counts"])
    assert set(timing["parts"]) == set(STEP_PARTS)
    parts_ms = sum(p["sum_ms"] for p in timing["parts"].values())
    step_ms = timing["step"]["sum_ms"]
    assert abs(parts_ms - step_ms) <= 0.05 * step_ms
    for part in ("sim", "detector_network", "detector_rest", "mapping", "scorer", "policy"):
        assert timing["parts"][part]["sum_ms"] > 0, part
    own = timing["own_work"]["sum_ms"]
    budgeted = timing["parts"]["sim"]["sum_ms"] + timing["parts"]["detector_network"]["sum_ms"]
    assert own == pytest.approx(parts_ms - budgeted, abs=0.01)
    assert "step_timing" not in deterministic_view(record)
    # the report's table (Markdown and the HTML page)
    table = timing_table(summary.records)
    measured = table[table["part"] == "step (measured)"].iloc[0]
    summed = table[table["part"] == "sum of the parts"].iloc[0]
    assert summed["mean_ms"] == pytest.approx(measured["mean_ms"], rel=0.05)
    assert table["share_pct"].iloc[: len(STEP_PARTS)].sum() == pytest.approx(summed["share_pct"])
    from click.testing import CliRunner

    from objnav_mj.cli import main

    res = CliRunner().invoke(main, ["report", str(out), "--html"], catch_exceptions=False)
    assert res.exit_code == 0, res.output
    assert "## step timing" in (out / "report" / "summary.md").read_text()
    assert (out / "report" / "step_timing.csv").is_file()
    page = (out / "report" / "index.html").read_text()
    assert "Time per step" in page and "scorer exchange" in page
