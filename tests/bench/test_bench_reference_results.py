"""The committed reference tables are what `objnav-bench report` / `compare` write today."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from tests.testkit import load_script

ROOT = Path(__file__).resolve().parents[2]


def _script(name: str = "check_reference_results"):  # noqa: ANN202 - a module object
    """One of scripts/*.py (check_reference_results unless named), loaded as a module."""
    return load_script(name)


@pytest.mark.slow
def test_committed_reports_are_reproduced(tmp_path):
    assert _script().check_reports(ROOT / "results", tmp_path) == []


def test_a_changed_table_is_caught(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(ROOT / "results" / "mini_v1", results / "mini_v1")
    table = results / "mini_v1" / "full" / "report" / "overall.csv"
    table.write_text(table.read_text().replace("100.0", "99.0", 1))
    problems = _script().check_reports(results, tmp_path / "out")
    assert problems == [
        f"{table}: differs from the regenerated {tmp_path}/out/mini_v1/full/report/overall.csv"
    ]


def test_record_comparison_ignores_timing_only(tmp_path):
    rec = {"episode_id": "e", "success": True, "spl": 0.5, "wall_time_s": 1.0}
    (tmp_path / "a.jsonl").write_text(json.dumps(rec) + "\n")
    (tmp_path / "b.jsonl").write_text(json.dumps(rec | {"wall_time_s": 9.0}) + "\n")
    (tmp_path / "c.jsonl").write_text(json.dumps(rec | {"spl": 0.5000001}) + "\n")
    check = _script().compare_records
    assert check(tmp_path / "a.jsonl", tmp_path / "b.jsonl") == []
    assert len(check(tmp_path / "a.jsonl", tmp_path / "c.jsonl")) == 1


def test_rerunning_a_split_without_results_names_it(tmp_path):
    (tmp_path / "results").mkdir()
    with pytest.raises(SystemExit, match="no reference results for split 'val_v9'"):
        _script().check_runs(tmp_path / "results", tmp_path / "out", workers=1, split="val_v9")


def test_a_subset_rerun_compares_its_own_episodes(tmp_path):
    recs = [{"episode_id": e, "success": True, "spl": 0.5} for e in ("a", "b", "c")]
    (tmp_path / "ref.jsonl").write_text("".join(json.dumps(r) + "\n" for r in recs))
    (tmp_path / "two.jsonl").write_text("".join(json.dumps(r) + "\n" for r in recs[:2]))
    changed = [recs[0], recs[1] | {"spl": 0.25}]
    (tmp_path / "bad.jsonl").write_text("".join(json.dumps(r) + "\n" for r in changed))
    check = _script().compare_records
    assert check(tmp_path / "ref.jsonl", tmp_path / "two.jsonl", subset=True) == []
    assert len(check(tmp_path / "ref.jsonl", tmp_path / "two.jsonl")) == 1  # not a subset run
    assert check(tmp_path / "ref.jsonl", tmp_path / "bad.jsonl", subset=True) == [
        f"{tmp_path / 'bad.jsonl'}: b: spl 0.25 != 0.5"
    ]


def test_rerunning_an_unknown_agent_names_it(tmp_path):
    with pytest.raises(SystemExit, match="no reference run 'nope'"):
        _script().check_runs(ROOT / "results", tmp_path, workers=1, agents=["full", "nope"])


@pytest.mark.slow
def test_first_episodes_of_one_run_are_reproduced(tmp_path):
    problems = _script().check_runs(
        ROOT / "results", tmp_path, workers=1, agents=["frontier"], max_episodes=1
    )
    assert problems == []


def test_a_stale_breakdown_table_is_caught(tmp_path):
    """A committed storeys.md / d0.md must be what scripts/breakdown.py writes from its runs."""
    results = tmp_path / "results"
    shutil.copytree(ROOT / "results" / "mini_v1", results / "mini_v1")
    script = _script()
    runs = [results / "mini_v1" / "full", results / "mini_v1" / "frontier"]
    episodes = ROOT / "episodes" / "mini_v1.json.gz"
    table = results / "mini_v1" / "d0.md"
    written = _script("breakdown").breakdown_table(runs, episodes, ROOT / "scenes", "d0")
    table.write_text(written)
    assert script.check_breakdowns(results) == []
    first = written.splitlines()[2].split("|")[4]  # the first row's SR
    table.write_text(written.replace(first, " 12.3 ", 1))
    assert script.check_breakdowns(results) == [
        f"{table}: differs from `scripts/breakdown.py --by d0`"
    ]
