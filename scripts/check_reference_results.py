"""Show that the code still reproduces the committed reference results.

    python scripts/check_reference_results.py            # report tables (seconds)
    python scripts/check_reference_results.py --runs     # also rerun results/mini_v1 (minutes)
    python scripts/check_reference_results.py --runs val_v1   # or another split's runs
    python scripts/check_reference_results.py --runs val --agents full,full_storeys \
        --max-episodes 24                                     # learned detector, a subset

Reports: `objnav-bench report` on every committed run directory under results/ must rewrite its
report/ files byte for byte, and `objnav-bench compare` every committed comparison (a directory
with summary.md and compare.csv: a split's, detectors/<agent>/, storey_presets/ ...) its
summary.md, compare.* and paired.* (`--write-comparisons` rewrites them in place instead).
Runs (--runs [SPLIT]): `objnav-bench run` with each results/SPLIT/<agent>/config.yaml (mini_v1
unless named) must give the same records (every field except the timing ones, compared
exactly; file order may differ because workers finish in any order). `--agents` names the
run directories to rerun, `--max-episodes N` reruns the first N episodes of each (in the
episode file's order) and compares those records only. Exits 1 listing every difference.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import yaml
from click.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from objnav_mj.bench.records import NONDETERMINISTIC_FIELDS  # noqa: E402
from objnav_mj.cli import main  # noqa: E402

COMPARE_FILES = ("summary.md", "compare.csv", "compare.tex")
PAIRED_FILES = ("paired.csv", "paired.tex")


def _invoke(args: list[str]) -> None:
    res = CliRunner().invoke(main, args, catch_exceptions=False)
    if res.exit_code != 0:
        raise SystemExit(f"objnav-bench {' '.join(args)} failed:\n{res.output}")


def _same_files(expected_dir: Path, actual_dir: Path, names: list[str]) -> list[str]:
    problems = []
    for name in names:
        want, got = expected_dir / name, actual_dir / name
        if not got.exists():
            problems.append(f"{got}: not written")
        elif want.read_bytes() != got.read_bytes():
            problems.append(f"{want}: differs from the regenerated {got}")
    return problems


def check_reports(results: Path, tmp: Path) -> list[str]:
    """Regenerate every committed report/ and split comparison; list the files that differ."""
    problems = []
    for report in sorted(
        p for p in results.rglob("report") if (p.parent / "episodes.jsonl").is_file()
    ):
        run_dir = report.parent
        out = tmp / run_dir.relative_to(results) / "report"
        _invoke(["report", str(run_dir), "--out", str(out)])
        names = sorted(p.name for p in report.iterdir())
        problems += _same_files(report, out, names)
    for target, title, runs in comparisons(results):
        out = tmp / target.relative_to(results) / "compare"
        _invoke(["compare", *map(str, runs), "--out", str(out), "--title", title])
        problems += _same_files(target, out, _compare_files(target))
    return problems + check_breakdowns(results)


BREAKDOWNS = {"storeys.md": "storey", "d0.md": "d0"}
"""Committed `scripts/breakdown.py` tables, by file name: what they are grouped by."""


def check_breakdowns(results: Path) -> list[str]:
    """Regenerate every committed breakdown table (storeys.md, d0.md) from the runs its first
    column names, with its split's episode file; list the tables that differ."""
    if str(ROOT / "scripts") not in sys.path:
        sys.path.insert(0, str(ROOT / "scripts"))
    from breakdown import breakdown_table

    problems = []
    for name, by in BREAKDOWNS.items():
        for table in sorted(results.rglob(name)):
            split = table.relative_to(results).parts[0]
            lines = table.read_text().splitlines()[2:]
            labels = list(dict.fromkeys(line.split("|")[1].strip() for line in lines))
            runs = [_run_dir(table.parent, label, results) for label in labels]
            episodes = ROOT / "episodes" / f"{split}.json.gz"
            if breakdown_table(runs, episodes, ROOT / "scenes", by) != table.read_text():
                problems.append(f"{table}: differs from `scripts/breakdown.py --by {by}`")
    return problems


def _compare_files(target: Path) -> list[str]:
    return [*COMPARE_FILES, *(n for n in PAIRED_FILES if (target / n).exists())]


def _run_dir(comparison: Path, label: str, results: Path) -> Path:
    """The run directory a comparison's label names: `label/` beside the comparison or in one
    of its parents up to results/ (detectors/full/ compares ../../full and ../../full_gt_noisy)."""
    for parent in (comparison, *comparison.parents):
        if (parent / label / "episodes.jsonl").is_file():
            return parent / label
        if parent == results:
            break
    raise SystemExit(f"{comparison}: no run directory {label!r} beside it or above it")


def comparisons(results: Path) -> list[tuple[Path, str, list[Path]]]:
    """(directory, title, runs in the order compared) of every committed comparison: the
    order is paired.csv's (its first run minus each `vs`), else compare.csv's rows."""
    import pandas as pd

    found = []
    for summary in sorted(results.rglob("summary.md")):
        target = summary.parent
        if target.name == "report" or not (target / "compare.csv").is_file():
            continue
        if (target / "paired.csv").is_file():
            paired = pd.read_csv(target / "paired.csv")
            labels = [str(paired["run"].iloc[0]), *map(str, paired["vs"])]
        else:
            labels = [str(x) for x in pd.read_csv(target / "compare.csv")["run"]]
        title = summary.read_text().splitlines()[0].removeprefix("# ")
        found.append((target, title, [_run_dir(target, lab, results) for lab in labels]))
    return found


def write_comparisons(results: Path) -> None:
    """Rewrite every committed comparison in place from the records (after a table change)."""
    for target, title, runs in comparisons(results):
        _invoke(["compare", *map(str, runs), "--out", str(target), "--title", title])
        print(f"rewrote {target.relative_to(results)}")


def _records(path: Path) -> dict[str, dict]:
    rows = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    return {r["episode_id"]: r for r in rows}


def compare_records(expected: Path, actual: Path, subset: bool = False) -> list[str]:
    """Differences between two episodes.jsonl, ignoring timing fields and file order;
    `subset`: `actual` reran only some of `expected`'s episodes, compare those."""
    want, got = _records(expected), _records(actual)
    if subset and set(got) <= set(want):
        want = {eid: want[eid] for eid in got}
    if set(want) != set(got):
        return [f"{actual}: episodes {sorted(set(want) ^ set(got))} differ in presence"]
    problems = []
    for eid, w in want.items():
        g = got[eid]
        order_w = [k for k in w if k not in NONDETERMINISTIC_FIELDS]
        order_g = [k for k in g if k not in NONDETERMINISTIC_FIELDS]
        if order_w != order_g:  # a timing field added since the reference is not a difference
            problems.append(f"{actual}: {eid}: field order {order_g} != {order_w}")
        for key in w:
            if key not in NONDETERMINISTIC_FIELDS and w[key] != g.get(key):
                problems.append(f"{actual}: {eid}: {key} {g.get(key)!r} != {w[key]!r}")
    return problems


def check_runs(
    results: Path,
    tmp: Path,
    workers: int,
    split: str = "mini_v1",
    agents: list[str] | None = None,
    max_episodes: int | None = None,
) -> list[str]:
    """Rerun each results/<split>/<agent> (those of `agents` only, when given; the first
    `max_episodes` episodes only, when given) from its config.yaml; list record differences."""
    split_dir = results / split
    if not split_dir.is_dir():
        raise SystemExit(f"{split_dir}: no reference results for split {split!r}")
    problems = []
    run_dirs = sorted(p for p in split_dir.iterdir() if (p / "config.yaml").is_file())
    if agents is not None:
        unknown = sorted(set(agents) - {p.name for p in run_dirs})
        if unknown:
            raise SystemExit(f"{split_dir}: no reference run {unknown[0]!r}")
        run_dirs = [p for p in run_dirs if p.name in agents]
    limit = [] if max_episodes is None else [f"max_episodes={int(max_episodes)}"]
    for run_dir in run_dirs:
        config = yaml.safe_load((run_dir / "config.yaml").read_text())["config"]
        config_file = tmp / f"{split}-{run_dir.name}.yaml"
        config_file.write_text(yaml.safe_dump(config))
        out = tmp / "runs" / split / run_dir.name
        args = ["run", "--config", str(config_file), "--out", str(out), "--no-progress"]
        _invoke([*args, "--workers", str(workers), "save_steps=false", *limit])
        problems += compare_records(
            run_dir / "episodes.jsonl", out / "episodes.jsonl", subset=max_episodes is not None
        )
    return problems


def _verdict(problems: list[str]) -> str:
    return "OK" if not problems else f"{len(problems)} difference(s)"


def main_cli() -> int:
    """Entry point; prints what differs and returns 1 if anything does."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--runs",
        nargs="?",
        const="mini_v1",
        default=None,
        metavar="SPLIT",
        help="also rerun results/SPLIT's runs (mini_v1 when no split is named)",
    )
    parser.add_argument("--workers", type=int, default=2, help="worker processes for --runs")
    parser.add_argument(
        "--agents", default=None, help="with --runs: only these run directories (comma-separated)"
    )
    parser.add_argument(
        "--max-episodes", type=int, default=None, help="with --runs: the first N episodes of each"
    )
    parser.add_argument("--results", type=Path, default=ROOT / "results")
    parser.add_argument(
        "--write-comparisons",
        action="store_true",
        help="rewrite every committed comparison from the records instead of checking it",
    )
    args = parser.parse_args()
    if args.max_episodes is not None and args.max_episodes < 1:
        parser.error(f"--max-episodes {args.max_episodes}: need at least 1")
    if args.write_comparisons:
        write_comparisons(args.results)
        return 0
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        problems = check_reports(args.results, tmp)
        print(f"reports: {_verdict(problems)}")
        if args.runs:
            agents = None if args.agents is None else [a for a in args.agents.split(",") if a]
            run_problems = check_runs(
                args.results, tmp, args.workers, args.runs, agents, args.max_episodes
            )
            print(f"{args.runs} runs: {_verdict(run_problems)}")
            problems += run_problems
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main_cli())
