"""Write the README's results table and the three tiers' table from the committed reference
runs under results/.

    python scripts/readme_tables.py            # rewrite the table in README.md, results/tiers.md
    python scripts/readme_tables.py --check    # exit 1 if either disagrees with results/

Each README row is one committed run directory, results/<split>/<run>/: its N, SR and SPL with
their 95% CIs come from report/overall.csv (which scripts/check_reference_results.py
regenerates from the run's records) and its detector from config.yaml. The table sits between
two marker comments in README.md, so that no figure in it is typed by hand.

results/tiers.md is the paper's Table 1 in shape: one row per agent and detector, one SR / SPL
column pair per tier (`val_v1` easy, `val` HM3D-like, `val_hard` MP3D-like), and the paper's
own figures (Gibson, HM3D, MP3D) as a first row for scale, not for comparison.
"""

from __future__ import annotations

import argparse
import csv
import sys
from dataclasses import dataclass
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
BEGIN = "<!-- results-table:begin (scripts/readme_tables.py writes this; do not edit) -->"
END = "<!-- results-table:end -->"


@dataclass(frozen=True)
class Row:
    """One README row: a committed run and how the table names it."""

    split: str
    run: str
    agent: str
    perceives: bool = True


# headline runs, in table order; a run missing from results/ is an error, not a gap
ROWS = (
    Row("val", "full", "full (`prior` scorer + learned frontier prior)"),
    Row("val", "frontier", "frontier (nearest frontier, no VLM)"),
    Row("val", "random", "random (random walk + detector)"),
    Row("val", "oracle", "oracle (geodesic shortest path)", perceives=False),
    Row("val", "full_storeys", "full_storeys (3-D GPS, a map per storey)"),
    Row("val", "frontier_storeys", "frontier_storeys (3-D GPS, a map per storey)"),
    Row("val", "full_gt_noisy", "full"),
    Row("val", "frontier_gt_noisy", "frontier"),
    Row("val", "random_gt_noisy", "random"),
    Row("val", "full_storeys_gt_noisy", "full_storeys"),
    Row("val", "frontier_storeys_gt_noisy", "frontier_storeys"),
    Row("val", "oracle_ranked_storeys_gt_noisy", "oracle_ranked_storeys (privileged ceiling)"),
    Row(
        "val",
        "full_storeys_oracle_gt_noisy",
        "full_storeys, `--vlm oracle`, value map alone (privileged)",
    ),
    Row("val_v1", "full", "full (`prior` scorer + learned frontier prior)"),
    Row("val_v1", "frontier", "frontier (nearest frontier, no VLM)"),
    Row("val_v1", "random", "random (random walk + detector)"),
)


@dataclass(frozen=True)
class TierRow:
    """One row of the tiers' table: an agent with one detector, its run on each tier (None:
    not run on that tier)."""

    agent: str
    detector: str
    runs: tuple[str | None, str | None, str | None]


TIERS = (("val_v1", "easy"), ("val", "HM3D-like"), ("val_hard", "MP3D-like"))
"""The tiers' splits, in column order, and what each stands for."""
PAPER_ROW = ("Gibson", "80.2", "53.0", "HM3D", "54.3", "31.1", "MP3D", "36.0", "17.7")
"""The paper's Table 1 (its agent in Habitat, LLaVA-1.6 7B): dataset, SR, SPL per column."""
TIER_ROWS = (
    TierRow("random walk + detector", "learned", (None, "random", "random")),
    TierRow("frontier (nearest frontier)", "learned", (None, "frontier", "frontier")),
    TierRow("full (`prior` scorer + frontier prior)", "learned", (None, "full", "full")),
    TierRow("random walk + detector", "gt_noisy", ("random", "random_gt_noisy", None)),
    TierRow("frontier (nearest frontier)", "gt_noisy", ("frontier", "frontier_gt_noisy", None)),
    TierRow("full (`prior` scorer + frontier prior)", "gt_noisy", ("full", "full_gt_noisy", None)),
    TierRow("oracle (geodesic shortest path)", "none", (None, "oracle", "oracle")),
)
TIERS_FILE = "tiers.md"

HEADER = (
    "| split | run | detector | N | SR (%) | SR 95% CI | SPL (%) | SPL 95% CI |",
    "| --- | --- | --- | --- | --- | --- | --- | --- |",
)


class TableError(Exception):
    """results/ lacks a run the table needs, or README.md lacks the markers."""


def _overall(run_dir: Path) -> dict[str, float]:
    path = run_dir / "report" / "overall.csv"
    if not path.is_file():
        raise TableError(f"{path}: missing (run `objnav-bench report {run_dir}`)")
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != 1:
        raise TableError(f"{path}: expected one row, found {len(rows)}")
    return {k: float(v) for k, v in rows[0].items()}


def _detector(run_dir: Path, row: Row) -> str:
    if not row.perceives:
        return "none (ground truth)"
    config = yaml.safe_load((run_dir / "config.yaml").read_text())["config"]
    return f"`{config['agent']['detector']['kind']}`"


def table(results: Path) -> str:
    """The Markdown table of every row in ROWS, figures rounded as the reports round them."""
    lines = list(HEADER)
    for row in ROWS:
        run_dir = results / row.split / row.run
        o = _overall(run_dir)
        lines.append(
            f"| `{row.split}` | {row.agent} | {_detector(run_dir, row)} | {int(o['N'])} "
            f"| {o['SR']:.1f} | {o['SR_lo']:.1f}-{o['SR_hi']:.1f} "
            f"| {o['SPL']:.1f} | {o['SPL_lo']:.1f}-{o['SPL_hi']:.1f} |"
        )
    return "\n".join(lines)


def _tier_cell(results: Path, split: str, run: str | None, detector: str) -> str:
    if run is None:
        return "- | -"
    run_dir = results / split / run
    if detector != "none":
        kind = yaml.safe_load((run_dir / "config.yaml").read_text())["config"]["agent"]
        if kind["detector"]["kind"] != detector:
            raise TableError(
                f"{run_dir}/config.yaml: detector {kind['detector']['kind']!r}, but the tiers' "
                f"table lists it under {detector!r}"
            )
    o = _overall(run_dir)
    return (
        f"{o['SR']:.1f} ({o['SR_lo']:.1f}-{o['SR_hi']:.1f}) "
        f"| {o['SPL']:.1f} ({o['SPL_lo']:.1f}-{o['SPL_hi']:.1f})"
    )


def tiers_table(results: Path) -> str:
    """results/tiers.md: the three tiers side by side, with 95% CIs, as Markdown."""
    columns = " | ".join(f"`{split}` ({what}) SR | SPL" for split, what in TIERS)
    paper = PAPER_ROW
    lines = [
        "# The three tiers (the paper's Table 1 in shape)",
        "",
        "SR and SPL in %, 95% CIs in brackets (Wilson for SR, bootstrap for SPL); offline "
        "`prior` scorer, 2-D GPS, 500 steps. `-`: not run on that tier. The first row is "
        "the paper's Table 1 (Habitat, LLaVA-1.6 7B), for scale only: other houses, another "
        "simulator, a real VLM. Written by `python scripts/readme_tables.py` from the runs' "
        "report/overall.csv.",
        "",
        f"| agent | detector | {columns} |",
        "| --- | --- |" + " --- | --- |" * len(TIERS),
        f"| paper: VLM value map ({paper[0]} / {paper[3]} / {paper[6]}) | LLaVA-1.6 "
        f"| {paper[1]} | {paper[2]} | {paper[4]} | {paper[5]} | {paper[7]} | {paper[8]} |",
    ]
    for row in TIER_ROWS:
        cells = " | ".join(
            _tier_cell(results, split, run, row.detector)
            for (split, _), run in zip(TIERS, row.runs, strict=True)
        )
        lines.append(f"| {row.agent} | `{row.detector}` | {cells} |")
    return "\n".join(lines) + "\n"


def with_table(readme: str, results: Path) -> str:
    """README text with the block between the markers replaced by the generated table."""
    if readme.count(BEGIN) != 1 or readme.count(END) != 1:
        raise TableError(f"README.md: needs exactly one {BEGIN!r} and one {END!r} line")
    head, rest = readme.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return f"{head}{BEGIN}\n{table(results)}\n{END}{tail}"


def main_cli(argv: list[str] | None = None) -> int:
    """Rewrite README.md (or, with --check, say whether it is current); 1 if it is not."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="do not write; exit 1 if out of date")
    ap.add_argument("--readme", type=Path, default=ROOT / "README.md")
    ap.add_argument("--results", type=Path, default=ROOT / "results")
    args = ap.parse_args(argv)
    tiers_path = args.results / TIERS_FILE
    try:
        text = args.readme.read_text()
        new = with_table(text, args.results)
        tiers_old = tiers_path.read_text() if tiers_path.is_file() else ""
        tiers_new = tiers_table(args.results)
    except (TableError, OSError, KeyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    written = ((args.readme, text, new), (tiers_path, tiers_old, tiers_new))
    stale = [(path, fresh) for path, old, fresh in written if fresh != old]
    if not stale:
        print(f"{args.readme}, {tiers_path}: results tables up to date")
        return 0
    if args.check:
        for path, _ in stale:
            print(f"{path}: results table differs from results/; run {Path(__file__).name}")
        return 1
    for path, new_text in stale:
        path.write_text(new_text)
        print(f"{path}: results table written")
    return 0


if __name__ == "__main__":
    sys.exit(main_cli())
