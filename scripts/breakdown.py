"""SR and SPL of runs split by where the goal is (`--by storey`: one-storey houses; in houses
of two or three storeys, the goal on the start storey or on another) or by how far it is
(`--by d0`: the split-stats d0 bins).

The episode records do not carry the episode's facts, so this joins each run's records with
the episode file's `info` (`cross_storey`, `geodesic_distance`) and the house's storey count
from the scene metadata (the project's loader: sidecar, or derived from the MJCF); 95%
intervals as in the reports (Wilson for SR, bootstrap for SPL).

    python scripts/breakdown.py results/val/full results/val/frontier \
        --episodes episodes/val.json.gz [--by storey|d0] [--out results/val/storeys.md]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd

from objnav_mj.bench.stats import bootstrap_mean_interval, wilson_interval
from objnav_mj.episodes.schema import load_episodes
from objnav_mj.episodes.splits import resolve_scene_path
from objnav_mj.episodes.stats import d0_stratum_label, d0_stratum_labels
from objnav_mj.scenes.derive import scene_metadata

GROUPS = ("one-storey house", "multi-storey, same storey", "multi-storey, other storey")


def _group(info: dict[str, float], multi_storey: bool) -> str:
    if not multi_storey:
        return GROUPS[0]
    return GROUPS[2] if info.get("cross_storey", 0.0) else GROUPS[1]


def breakdown(
    run_dirs: list[Path], episodes_path: Path, scenes_root: Path, by: str = "storey"
) -> pd.DataFrame:
    """One row per run and group: N, SR with its interval, SPL with its interval (percent)."""
    episodes = {e.episode_id: e for e in load_episodes(episodes_path)}
    if by == "storey":
        storeys: dict[str, bool] = {}
        for ep in episodes.values():
            if ep.scene_id not in storeys:
                meta = scene_metadata(resolve_scene_path(scenes_root, ep.scene_id))
                storeys[ep.scene_id] = len(meta.storeys or ()) > 1
        groups, column = list(GROUPS), "goal"
        group_of = {k: _group(e.info, storeys[e.scene_id]) for k, e in episodes.items()}
    elif by == "d0":
        groups, column = list(d0_stratum_labels()), "d0 (m)"
        group_of = {
            k: d0_stratum_label(float(e.info["geodesic_distance"])) for k, e in episodes.items()
        }
    else:
        raise ValueError(f"--by {by!r}: use storey or d0")
    rows = []
    for run in run_dirs:
        lines = (run / "episodes.jsonl").read_text().splitlines()
        records = [json.loads(line) for line in lines if line.strip()]
        for group in groups:
            sel = [r for r in records if group_of.get(r["episode_id"]) == group]
            if not sel:
                continue
            wins = sum(bool(r["success"]) for r in sel)
            lo, hi = wilson_interval(wins, len(sel))
            spl = [100.0 * r["spl"] for r in sel]
            slo, shi = bootstrap_mean_interval(spl)
            rows.append(
                {
                    "run": run.name,
                    column: group,
                    "N": len(sel),
                    "SR (%)": f"{100.0 * wins / len(sel):.1f}",
                    "SR 95% CI": f"{100 * lo:.1f}-{100 * hi:.1f}",
                    "SPL (%)": f"{sum(spl) / len(spl):.1f}",
                    "SPL 95% CI": f"{slo:.1f}-{shi:.1f}",
                }
            )
    return pd.DataFrame(rows)


def breakdown_table(
    run_dirs: list[Path], episodes_path: Path, scenes_root: Path, by: str = "storey"
) -> str:
    """The breakdown as the Markdown file `--out` writes (and results/ commits)."""
    return breakdown(run_dirs, episodes_path, scenes_root, by).to_markdown(index=False) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path, help="run directories (episodes.jsonl)")
    parser.add_argument("--episodes", type=Path, required=True, help="the runs' episode file")
    parser.add_argument("--scenes-root", type=Path, default=Path("scenes"))
    parser.add_argument("--by", choices=["storey", "d0"], default="storey")
    parser.add_argument("--out", type=Path, default=None, help="also write the table here")
    args = parser.parse_args()
    table = breakdown_table(args.runs, args.episodes, args.scenes_root, args.by)
    print(table, end="")
    if args.out is not None:
        args.out.write_text(table)


if __name__ == "__main__":
    main()
