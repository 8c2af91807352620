"""scripts/paired_sources.py splits a paired SPL difference into the episodes both runs solve
and those only one of them solves; the parts add up to the whole."""

from pathlib import Path

import pytest

from objnav_mj.bench.records import RecordWriter
from tests.bench.record_kit import full_record
from tests.testkit import load_script


def _run(path: Path, outcomes: list[tuple[bool, float, int, float]]) -> Path:
    """A run directory whose episode i has (success, spl, steps, path length) outcomes[i]."""
    path.mkdir()
    with RecordWriter(path) as writer:
        for i, (won, spl, steps, length) in enumerate(outcomes):
            writer.append(
                full_record(
                    f"ep_{i}",
                    success=won,
                    spl=spl,
                    num_steps=steps,
                    path_length=length,
                    geodesic_distance=5.0,
                )
            )
    return path


def test_parts_follow_the_outcomes_and_add_up(tmp_path):
    # ep_0, ep_1 both solve (A shorter); ep_2 only A; ep_3 only B; ep_4 neither
    a = _run(
        tmp_path / "a",
        [(True, 0.8, 40, 6.0), (True, 0.6, 60, 8.0), (True, 0.5, 80, 10.0), (False, 0.0, 500, 0.0)]
        + [(False, 0.0, 500, 0.0)],
    )
    b = _run(
        tmp_path / "b",
        [(True, 0.4, 90, 12.0), (True, 0.5, 70, 10.0), (False, 0.0, 500, 0.0), (True, 0.3, 99, 9.0)]
        + [(False, 0.0, 500, 0.0)],
    )
    rows = {
        r["part"]: r for r in load_script("paired_sources").paired_sources(a, b).to_dict("records")
    }
    assert rows["both solve"]["episodes"] == 2
    assert rows["both solve"]["SPL diff (points)"] == "+10.0"  # (40 + 10) / 5 episodes
    assert rows["both solve"]["median steps A / B"] == "50 / 80"
    assert rows["both solve"]["path / geodesic A / B"] == "1.40 / 2.20"
    assert rows["only A solves"]["SPL diff (points)"] == "+10.0"  # 50 / 5
    assert rows["only B solves"]["SPL diff (points)"] == "-6.0"  # -30 / 5
    assert rows["all (the paired difference)"]["SPL diff (points)"] == "+14.0"
    assert rows["only B solves"]["median steps A / B"] == ""


def test_runs_on_different_episodes_are_refused(tmp_path):
    a = _run(tmp_path / "a", [(True, 0.5, 10, 5.0)])
    b = _run(tmp_path / "b", [(True, 0.5, 10, 5.0), (True, 0.5, 10, 5.0)])
    with pytest.raises(SystemExit, match="different episodes"):
        load_script("paired_sources").paired_sources(a, b)
