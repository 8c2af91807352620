"""Write the results table, in the shape of the paper's Table 1, into README.md and
results/tiers.md from the committed reference runs under results/.

    python scripts/readme_tables.py            # rewrite both
    python scripts/readme_tables.py --check    # exit 1 if either disagrees with results/

One row per agent and detector, one SR / SPL column pair per tier (`val_v1` easy, `val`
HM3D-like, `val_hard` MP3D-like), and the paper's own figures (Gibson, HM3D, MP3D) as a first
row for scale, not for comparison. Each cell is one committed run directory,
results/<split>/<run>/: its SR and SPL with their 95% CIs come from report/overall.csv (which
scripts/check_reference_results.py regenerates from the run's records), and its config.yaml
must name the row's detector. In README.md the table sits between two marker comments, so no
figure in it is typed by hand.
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
    """One row: an agent with one detector, and its committed run on each tier (None: not run on
    that tier); a run named here but missing from results/ is an error, not a gap."""

    agent: str
    detector: str  # the runs' agent.detector.kind, checked against their config.yaml; "none"
    runs: tuple[str | None, str | None, str | None]


TIERS = (("val_v1", "easy"), ("val", "HM3D-like"), ("val_hard", "MP3D-like"))
"""The tiers' splits, in column order, and what each stands for."""
PAPER_ROW = (("Gibson", "80.2", "53.0"), ("HM3D", "54.3", "31.1"), ("MP3D", "36.0", "17.7"))
"""The paper's Table 1 (its agent in Habitat, LLaVA-1.6 7B): (dataset, SR, SPL) per tier."""
FULL = "full (`prior` scorer + frontier prior)"
FRONTIER = "frontier (nearest frontier, no VLM)"
RANDOM = "random (random walk + detector)"
ORACLE_RANKED = "oracle_ranked_storeys (privileged ceiling)"
VALUE_MAP_ORACLE = "full_storeys, `--vlm oracle`, value map alone (privileged)"
PRIOR_ORACLE = "full_storeys, `--vlm oracle`, frontier prior + value map (privileged)"
ROWS = (
    Row(FULL, "learned", (None, "full", "full")),
    Row(FRONTIER, "learned", (None, "frontier", "frontier")),
    Row(RANDOM, "learned", (None, "random", "random")),
    Row("oracle (geodesic shortest path)", "none", (None, "oracle", "oracle")),
    Row(
        "full_storeys (3-D GPS, a map per storey)",
        "learned",
        (None, "full_storeys", "full_storeys"),
    ),
    Row(
        "frontier_storeys (3-D GPS, a map per storey)",
        "learned",
        (None, "frontier_storeys", "frontier_storeys"),
    ),
    Row(ORACLE_RANKED, "learned", (None, "oracle_ranked_storeys", None)),
    Row(VALUE_MAP_ORACLE, "learned", (None, "full_storeys_oracle", None)),
    Row(PRIOR_ORACLE, "learned", (None, "full_storeys_oracle_prior", None)),
    Row(FULL, "gt_noisy", ("full", "full_gt_noisy", "full_gt_noisy")),
    Row(FRONTIER, "gt_noisy", ("frontier", "frontier_gt_noisy", "frontier_gt_noisy")),
    Row(RANDOM, "gt_noisy", ("random", "random_gt_noisy", "random_gt_noisy")),
    Row("full_storeys", "gt_noisy", (None, "full_storeys_gt_noisy", None)),
    Row("frontier_storeys", "gt_noisy", (None, "frontier_storeys_gt_noisy", None)),
    Row(ORACLE_RANKED, "gt_noisy", (None, "oracle_ranked_storeys_gt_noisy", None)),
    Row(VALUE_MAP_ORACLE, "gt_noisy", (None, "full_storeys_oracle_gt_noisy", None)),
    Row(PRIOR_ORACLE, "gt_noisy", (None, "full_storeys_oracle_prior_gt_noisy", None)),
)
TIERS_FILE = "tiers.md"
TIERS_INTRO = (
    "# The three tiers (the paper's Table 1 in shape)",
    "",
    "SR and SPL in %, 95% CIs in parentheses (Wilson for SR, bootstrap for SPL); offline `prior`",
    "scorer, 2-D GPS unless named, 500 steps; `-`: not run on that tier. The first row is the",
    "paper's Table 1 (its agent in Habitat with LLaVA-1.6 7B on Gibson, HM3D and MP3D), for scale",
    "only: other houses, another simulator, a real VLM. Written by `python",
    "scripts/readme_tables.py` from each run's report/overall.csv; the README holds the same",
    "table.",
    "",
)


class TableError(Exception):
    """results/ lacks a run the table needs, a run's detector is not its row's, or README.md
    lacks the markers."""


def _overall(run_dir: Path) -> dict[str, float]:
    path = run_dir / "report" / "overall.csv"
    if not path.is_file():
        raise TableError(f"{path}: missing (run `objnav-bench report {run_dir}`)")
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != 1:
        raise TableError(f"{path}: expected one row, found {len(rows)}")
    return {k: float(v) for k, v in rows[0].items()}


def _cell(results: Path, split: str, run: str | None, detector: str) -> str:
    """'SR (lo-hi) | SPL (lo-hi)' of one run, rounded as the reports round them."""
    if run is None:
        return "- | -"
    run_dir = results / split / run
    if detector != "none":
        config = yaml.safe_load((run_dir / "config.yaml").read_text())["config"]
        kind = config["agent"]["detector"]["kind"]
        if kind != detector:
            raise TableError(
                f"{run_dir}/config.yaml: detector {kind!r}, but the table lists it under "
                f"{detector!r}"
            )
    o = _overall(run_dir)
    return (
        f"{o['SR']:.1f} ({o['SR_lo']:.1f}-{o['SR_hi']:.1f}) "
        f"| {o['SPL']:.1f} ({o['SPL_lo']:.1f}-{o['SPL_hi']:.1f})"
    )


def table(results: Path) -> str:
    """The Markdown table: the paper's row, then every row of ROWS with a cell pair per tier."""
    columns = " | ".join(f"`{split}` ({what}) SR | SPL" for split, what in TIERS)
    lines = [
        f"| agent | detector | {columns} |",
        "| --- | --- |" + " --- | --- |" * len(TIERS),
        f"| paper's agent ({' / '.join(d for d, _, _ in PAPER_ROW)}) | LLaVA-1.6 7B | "
        + " | ".join(f"{sr} | {spl}" for _, sr, spl in PAPER_ROW)
        + " |",
    ]
    for row in ROWS:
        cells = " | ".join(
            _cell(results, split, run, row.detector)
            for (split, _), run in zip(TIERS, row.runs, strict=True)
        )
        lines.append(f"| {row.agent} | `{row.detector}` | {cells} |")
    return "\n".join(lines)


def tiers_file(results: Path) -> str:
    """results/tiers.md: a heading and what the figures are, then the table."""
    return "\n".join(TIERS_INTRO) + "\n" + table(results) + "\n"


def with_table(readme: str, results: Path) -> str:
    """README text with the block between the markers replaced by the generated table."""
    if readme.count(BEGIN) != 1 or readme.count(END) != 1:
        raise TableError(f"README.md: needs exactly one {BEGIN!r} and one {END!r} line")
    head, rest = readme.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return f"{head}{BEGIN}\n{table(results)}\n{END}{tail}"


def main_cli(argv: list[str] | None = None) -> int:
    """Rewrite README.md and results/tiers.md (or, with --check, say whether they are
    current); 1 if one is not, 2 on an error."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="do not write; exit 1 if out of date")
    ap.add_argument("--readme", type=Path, default=ROOT / "README.md")
    ap.add_argument("--results", type=Path, default=ROOT / "results")
    args = ap.parse_args(argv)
    tiers_path = args.results / TIERS_FILE
    try:
        readme_old = args.readme.read_text()
        tiers_old = tiers_path.read_text() if tiers_path.is_file() else ""
        written = (
            (args.readme, readme_old, with_table(readme_old, args.results)),
            (tiers_path, tiers_old, tiers_file(args.results)),
        )
    except (TableError, OSError, KeyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    stale = [(path, fresh) for path, old, fresh in written if fresh != old]
    if not stale:
        print(f"{args.readme}, {tiers_path}: results tables up to date")
        return 0
    if args.check:
        for path, _ in stale:
            print(f"{path}: results table differs from results/; run {Path(__file__).name}")
        return 1
    for path, fresh in stale:
        path.write_text(fresh)
        print(f"{path}: results table written")
    return 0


if __name__ == "__main__":
    sys.exit(main_cli())
