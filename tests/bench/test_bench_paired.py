"""Paired comparison of two runs on the same episodes: differences and bootstrap intervals."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from objnav_mj.bench.commands import compare
from objnav_mj.bench.report import RunResult, paired_table, to_markdown
from objnav_mj.bench.stats import (
    bootstrap_mean_interval,
    minimum_detectable_difference,
    paired_difference,
)

RESULTS = Path(__file__).resolve().parents[2] / "results" / "mini_v1"


def _records(spl: list[float], ids: list[str] | None = None) -> list[dict]:
    ids = ids or [f"ep{k:03d}" for k in range(len(spl))]
    return [{"episode_id": e, "spl": p, "success": p > 0} for e, p in zip(ids, spl, strict=True)]


def test_paired_difference_is_seeded_and_exact_for_a_constant_shift():
    a = np.random.default_rng(0).random(50)
    assert paired_difference(a, a - 0.1) == pytest.approx((0.1, 0.1, 0.1))
    x = paired_difference(a, a[::-1])
    assert x == paired_difference(a, a[::-1])  # same numbers every time
    assert x[1] <= x[0] <= x[2]
    with pytest.raises(ValueError, match="size"):
        paired_difference(a, a[:-1])


def test_pairing_removes_episode_difficulty_from_the_interval():
    rng = np.random.default_rng(3)
    difficulty = rng.random(80)
    a = np.clip(difficulty + 0.05 + rng.normal(0, 0.02, 80), 0, 1)
    b = np.clip(difficulty + rng.normal(0, 0.02, 80), 0, 1)
    mean, lo, hi = paired_difference(a, b)
    assert lo > 0  # the paired interval sees the small, consistent lead
    a_lo, a_hi = bootstrap_mean_interval(a)
    b_lo, b_hi = bootstrap_mean_interval(b)
    assert a_lo < b_hi  # the two runs' own intervals overlap
    assert hi - lo < 0.5 * (a_hi - a_lo)


def test_paired_table_uses_the_common_episodes_only():
    first = RunResult("full", _records([1.0, 0.5, 0.0, 0.8]))
    other = RunResult("frontier", _records([0.5, 0.5, 0.9], ids=["ep000", "ep001", "ep009"]))
    table = paired_table([first, other])
    row = table.iloc[0]
    assert (row["run"], row["vs"], row["N"]) == ("full", "frontier", 2)
    assert row["SPL_diff"] == pytest.approx(100 * (0.5 + 0.0) / 2)
    assert row["SR_diff"] == pytest.approx(0.0)
    md = to_markdown(table)
    assert "SPL diff (points)" in md and "+25.0" in md and " to " in md
    with pytest.raises(ValueError, match="two runs"):
        paired_table([first])


def test_minimum_detectable_difference_follows_the_spread_and_the_count():
    rng = np.random.default_rng(3)
    a = rng.uniform(0, 1, 400)
    b = a - 0.05 + rng.normal(0, 0.2, 400)
    d = a - b
    # (1.96 + 0.84) sd / sqrt(n): the normal-approximation paired power formula
    assert minimum_detectable_difference(a, b) == pytest.approx(
        2.8016 * d.std(ddof=1) / np.sqrt(400), rel=1e-3
    )
    # four times the episodes halve it; a constant shift (no spread) detects any difference
    assert minimum_detectable_difference(a[:100], b[:100]) > 1.7 * minimum_detectable_difference(
        a, b
    )
    assert minimum_detectable_difference(a, a - 0.1) == pytest.approx(0.0, abs=1e-12)
    assert np.isnan(minimum_detectable_difference([1.0], [0.0]))
    row = paired_table([RunResult("x", _records(list(a))), RunResult("y", _records(list(b)))])
    assert row["SPL_mde80"].iloc[0] == pytest.approx(100 * minimum_detectable_difference(a, b))
    assert "SPL MDE, 80% power (points)" in to_markdown(row)


def test_compare_command_prints_and_writes_the_paired_table(tmp_path):
    result = CliRunner().invoke(
        compare,
        [str(RESULTS / "full"), str(RESULTS / "frontier"), "--out", str(tmp_path)],
    )
    assert result.exit_code == 0, result.output
    assert "paired difference, full minus each run" in result.output
    back = pd.read_csv(tmp_path / "paired.csv")
    assert list(back["vs"]) == ["frontier"] and int(back["N"].iloc[0]) == 10
    assert back["SPL_diff_lo"].iloc[0] <= back["SPL_diff"].iloc[0] <= back["SPL_diff_hi"].iloc[0]


def test_compare_of_one_run_removes_an_earlier_paired_table(tmp_path):
    """summary.md is rewritten for one run; paired.* left from a comparison of two would
    describe runs that are no longer compared."""
    runner = CliRunner()
    pair = [str(RESULTS / "full"), str(RESULTS / "frontier"), "--out", str(tmp_path)]
    assert runner.invoke(compare, pair).exit_code == 0
    assert (tmp_path / "paired.csv").is_file() and (tmp_path / "paired.tex").is_file()
    result = runner.invoke(compare, [str(RESULTS / "full"), "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert not (tmp_path / "paired.csv").exists() and not (tmp_path / "paired.tex").exists()
    assert (tmp_path / "compare.csv").is_file()
    assert "paired" not in (tmp_path / "summary.md").read_text()
