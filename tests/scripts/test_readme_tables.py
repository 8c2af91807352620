"""The results table in README.md and results/tiers.md is generated from results/
(scripts/readme_tables.py): both agree with the committed runs, a figure edited by hand fails
the check, and the table follows the run reports and configs it is made from."""

from __future__ import annotations

import csv
import shutil
from pathlib import Path

from tests.testkit import load_script

ROOT = Path(__file__).resolve().parents[2]


def _table_block(text: str, m) -> str:
    return text.split(m.BEGIN, 1)[1].split(m.END, 1)[0]


def _copy_reports(m, dest: Path) -> None:
    """The files the table reads, for every cell: report/overall.csv and config.yaml."""
    for row in m.ROWS:
        for (split, _), run in zip(m.TIERS, row.runs, strict=True):
            if run is None:
                continue
            src, out = ROOT / "results" / split / run, dest / split / run
            (out / "report").mkdir(parents=True, exist_ok=True)
            shutil.copy(src / "config.yaml", out / "config.yaml")
            shutil.copy(src / "report" / "overall.csv", out / "report")
    shutil.copy(ROOT / "results" / m.TIERS_FILE, dest / m.TIERS_FILE)


def _set_figure(overall: Path, key: str, value: str) -> None:
    with overall.open(newline="") as f:
        row = next(csv.DictReader(f))
    row[key] = value
    with overall.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(row))
        writer.writeheader()
        writer.writerow(row)


def test_readme_and_tiers_file_agree_with_results(capsys):
    m = load_script("readme_tables")
    assert m.main_cli(["--check"]) == 0, capsys.readouterr().out
    block = _table_block((ROOT / "README.md").read_text(), m)
    rows = [line for line in block.splitlines() if line.startswith("| ") and "---" not in line]
    assert len(rows) == 2 + len(m.ROWS)  # header, the paper's row, one per agent: none by hand
    assert all(f"`{split}`" in rows[0] for split, _ in m.TIERS)
    assert all(line.count(" | ") == 1 + 2 * len(m.TIERS) for line in rows)
    tiers = (ROOT / "results" / m.TIERS_FILE).read_text()
    assert m.table(ROOT / "results") in tiers and m.table(ROOT / "results") in block


def test_a_figure_edited_by_hand_fails_the_check(tmp_path, capsys):
    m = load_script("readme_tables")
    text = (ROOT / "README.md").read_text()
    head, block = text.split(m.BEGIN, 1)
    row = next(line for line in block.splitlines() if line.startswith(f"| {m.FRONTIER} |"))
    sr = row.split(" | ")[4].split(" ")[0]  # the val SR cell, '52.3 (46.7-57.9)'
    edited = row.replace(f" | {sr} (", f" | {float(sr) + 0.1:.1f} (", 1)
    assert edited != row
    readme = tmp_path / "README.md"
    readme.write_text(head + m.BEGIN + block.replace(row, edited, 1))
    assert m.main_cli(["--check", "--readme", str(readme)]) == 1
    assert "differs from results/" in capsys.readouterr().out
    assert m.main_cli(["--readme", str(readme)]) == 0  # rewriting restores the figure
    assert readme.read_text() == text


def test_table_follows_the_run_reports(tmp_path):
    m = load_script("readme_tables")
    results = tmp_path / "results"
    _copy_reports(m, results)
    _set_figure(results / "val" / "frontier" / "report" / "overall.csv", "SPL", "12.3456")
    _set_figure(results / "val_hard" / "frontier" / "report" / "overall.csv", "SR", "33.3333")
    line = next(x for x in m.table(results).splitlines() if x.startswith(f"| {m.FRONTIER} |"))
    cells = line.split(" | ")
    assert cells[1] == "`learned`" and cells[5].startswith("12.3 (")
    assert cells[6].startswith("33.3 (")  # the val_hard SR
    assert m.main_cli(["--check", "--results", str(results)]) == 1  # tiers.md is now stale


def test_a_missing_run_is_a_one_line_error(tmp_path, capsys):
    m = load_script("readme_tables")
    results = tmp_path / "results"
    _copy_reports(m, results)
    shutil.rmtree(results / "val" / "oracle")
    assert m.main_cli(["--check", "--results", str(results)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "oracle" in err and "overall.csv" in err


def test_a_run_under_the_wrong_detector_is_refused(tmp_path, capsys):
    m = load_script("readme_tables")
    results = tmp_path / "results"
    _copy_reports(m, results)
    config = results / "val" / "full_gt_noisy" / "config.yaml"
    config.write_text(config.read_text().replace("kind: gt_noisy", "kind: learned"))
    assert m.main_cli(["--check", "--results", str(results)]) == 2
    err = capsys.readouterr().err
    assert "full_gt_noisy/config.yaml" in err and "'gt_noisy'" in err
