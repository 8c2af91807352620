"""Where a paired SPL difference comes from: the episodes both runs solve, and those only one does.

A paired SPL difference A - B (the mean over episodes of A's SPL minus B's) is the sum of three
parts, each that mean over all episodes with the other episodes counted as 0: the episodes both
runs solve (A's paths shorter or longer than B's), those only A solves (A's SPL there) and those
only B solves (minus B's SPL there). A ranking change that finds the goal by shorter paths shows
in the first part; one that finds goals the other misses, in the second. Each part has a paired
bootstrap interval over the episodes, as in `objnav-bench compare`. For the episodes both solve
the table also gives each run's median steps and mean path over geodesic.

    python scripts/paired_sources.py results/val/full_storeys results/val/frontier_storeys \
        [--out FILE.md]
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

import numpy as np
import pandas as pd

from objnav_mj.bench.records import read_records, records_by_id
from objnav_mj.bench.stats import paired_difference

PARTS = ("both solve", "only A solves", "only B solves")


def paired_sources(run_a: Path, run_b: Path) -> pd.DataFrame:
    """One row per part and one for the whole difference (points of SPL, with 95% CIs)."""
    a, b = records_by_id(read_records(run_a)), records_by_id(read_records(run_b))
    if a.keys() != b.keys():
        only = sorted(a.keys() ^ b.keys())
        raise SystemExit(f"{run_a} and {run_b} hold different episodes (e.g. {only[0]})")
    ids = sorted(a)
    spl_a = np.array([100.0 * float(a[i]["spl"]) for i in ids])
    spl_b = np.array([100.0 * float(b[i]["spl"]) for i in ids])
    won_a = np.array([bool(a[i]["success"]) for i in ids])
    won_b = np.array([bool(b[i]["success"]) for i in ids])
    masks = {
        PARTS[0]: won_a & won_b,
        PARTS[1]: won_a & ~won_b,
        PARTS[2]: ~won_a & won_b,
    }
    rows = []
    for part, mask in masks.items():
        diff, lo, hi = paired_difference(np.where(mask, spl_a, 0.0), np.where(mask, spl_b, 0.0))
        row = {"part": part, "episodes": int(mask.sum()), "SPL diff (points)": f"{diff:+.1f}"}
        row["95% CI"] = f"{lo:+.1f} to {hi:+.1f}"
        sel = [i for i, m in zip(ids, mask, strict=True) if m]
        both = part == PARTS[0] and sel
        row["median steps A / B"] = (
            f"{statistics.median(a[i]['num_steps'] for i in sel):.0f} / "
            f"{statistics.median(b[i]['num_steps'] for i in sel):.0f}"
            if both
            else ""
        )
        row["path / geodesic A / B"] = (
            f"{_detour(a, sel):.2f} / {_detour(b, sel):.2f}" if both else ""
        )
        rows.append(row)
    diff, lo, hi = paired_difference(spl_a, spl_b)
    rows.append(
        {
            "part": "all (the paired difference)",
            "episodes": len(ids),
            "SPL diff (points)": f"{diff:+.1f}",
            "95% CI": f"{lo:+.1f} to {hi:+.1f}",
            "median steps A / B": "",
            "path / geodesic A / B": "",
        }
    )
    return pd.DataFrame(rows)


def _detour(records: dict[str, dict], ids: list[str]) -> float:
    """Mean path length over the start's geodesic distance to the goal."""
    return statistics.mean(
        float(records[i]["path_length"]) / max(float(records[i]["geodesic_distance"]), 1e-9)
        for i in ids
    )


def paired_sources_table(run_a: Path, run_b: Path) -> str:
    """The table as `--out` writes it: a title naming A and B, then the Markdown table."""
    title = f"A = {run_a.name}, B = {run_b.name}\n\n"
    table = paired_sources(run_a, run_b).to_markdown(index=False, disable_numparse=True)
    return title + table + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_a", type=Path, help="run directory A (episodes.jsonl)")
    parser.add_argument("run_b", type=Path, help="run directory B, on the same episodes")
    parser.add_argument("--out", type=Path, default=None, help="also write the table here")
    args = parser.parse_args()
    table = paired_sources_table(args.run_a, args.run_b)
    print(table, end="")
    if args.out is not None:
        args.out.write_text(table)


if __name__ == "__main__":
    main()
