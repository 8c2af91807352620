"""The README's results table is generated from results/ (scripts/readme_tables.py): it agrees
with the committed runs, a figure edited by hand fails the check, and the table follows the
run reports it is made from."""

from __future__ import annotations

import csv
import importlib.util
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "readme_tables.py"


def _module():
    spec = importlib.util.spec_from_file_location("readme_tables", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclass looks its module up by name
    spec.loader.exec_module(module)
    return module


def _table_block(text: str, m) -> str:
    return text.split(m.BEGIN, 1)[1].split(m.END, 1)[0]


def _copy_reports(m, dest: Path) -> None:
    """The files the tables read, for every row: report/overall.csv and config.yaml."""
    runs = {(row.split, row.run) for row in m.ROWS}
    for row in m.TIER_ROWS:
        runs |= {(s, r) for (s, _), r in zip(m.TIERS, row.runs, strict=True) if r is not None}
    for split, run in runs:
        src = ROOT / "results" / split / run
        (dest / split / run / "report").mkdir(parents=True, exist_ok=True)
        shutil.copy(src / "config.yaml", dest / split / run / "config.yaml")
        shutil.copy(src / "report" / "overall.csv", dest / split / run / "report")
    shutil.copy(ROOT / "results" / m.TIERS_FILE, dest / m.TIERS_FILE)


def test_readme_table_agrees_with_results(capsys):
    m = _module()
    assert m.main_cli(["--check"]) == 0, capsys.readouterr().out
    block = _table_block((ROOT / "README.md").read_text(), m)
    assert block.count("\n| `") == len(m.ROWS)  # one line per run, none typed in between


def test_a_figure_edited_by_hand_fails_the_check(tmp_path, capsys):
    m = _module()
    text = (ROOT / "README.md").read_text()
    head, block = text.split(m.BEGIN, 1)
    row = next(line for line in block.splitlines() if line.startswith("| `val` | full"))
    sr = row.split(" | ")[4]
    edited = row.replace(f" | {sr} | ", f" | {float(sr) + 0.1:.1f} | ", 1)
    readme = tmp_path / "README.md"
    readme.write_text(head + m.BEGIN + block.replace(row, edited, 1))
    assert m.main_cli(["--check", "--readme", str(readme)]) == 1
    assert "differs from results/" in capsys.readouterr().out
    assert m.main_cli(["--readme", str(readme)]) == 0  # rewriting restores the figure
    assert readme.read_text() == text


def test_table_follows_the_run_reports(tmp_path):
    m = _module()
    results = tmp_path / "results"
    _copy_reports(m, results)
    overall = results / "val" / "frontier" / "report" / "overall.csv"
    with overall.open(newline="") as f:
        row = next(csv.DictReader(f))
    row["SPL"] = "12.3456"
    with overall.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(row))
        writer.writeheader()
        writer.writerow(row)
    line = next(x for x in m.table(results).splitlines() if x.startswith("| `val` | frontier ("))
    assert " | 12.3 | " in line and "`learned`" in line


def test_a_missing_run_is_a_one_line_error(tmp_path, capsys):
    m = _module()
    results = tmp_path / "results"
    _copy_reports(m, results)
    shutil.rmtree(results / "val" / "oracle")
    assert m.main_cli(["--check", "--results", str(results)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "oracle" in err and "overall.csv" in err


def test_tiers_table_has_every_tier_and_follows_the_reports(tmp_path):
    """results/tiers.md: the paper's row, then one row per agent and detector with a cell per
    tier; a changed report changes its cell."""
    m = _module()
    committed = (ROOT / "results" / m.TIERS_FILE).read_text()
    assert committed == m.tiers_table(ROOT / "results")
    rows = [line for line in committed.splitlines() if line.startswith("| ") and "---" not in line]
    assert len(rows) == 2 + len(m.TIER_ROWS)  # header, paper, agents
    assert all(f"`{split}`" in rows[0] for split, _ in m.TIERS)
    assert rows[1].count(" | ") == 1 + 2 * len(m.TIERS)
    results = tmp_path / "results"
    _copy_reports(m, results)
    overall = results / "val_hard" / "frontier" / "report" / "overall.csv"
    with overall.open(newline="") as f:
        row = next(csv.DictReader(f))
    row["SR"] = "33.3333"
    with overall.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(row))
        writer.writeheader()
        writer.writerow(row)
    line = next(x for x in m.tiers_table(results).splitlines() if "frontier" in x)
    assert line.split(" | ")[6].startswith("33.3 (")  # the val_hard SR cell
    assert m.main_cli(["--check", "--results", str(results)]) == 1  # tiers.md is now stale


def test_tiers_table_refuses_a_run_under_the_wrong_detector(tmp_path, capsys):
    m = _module()
    results = tmp_path / "results"
    _copy_reports(m, results)
    config = results / "val" / "full_gt_noisy" / "config.yaml"
    config.write_text(config.read_text().replace("kind: gt_noisy", "kind: learned"))
    assert m.main_cli(["--check", "--results", str(results)]) == 2
    err = capsys.readouterr().err
    assert "full_gt_noisy/config.yaml" in err and "'gt_noisy'" in err
