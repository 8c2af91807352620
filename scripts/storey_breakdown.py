"""SR and SPL of runs split by where the goal is: one-storey houses, same storey, other storey.

The episode records do not carry the episode's storey facts, so this joins each run's records
with the episode file's `info` (`cross_storey`, `start_storey`) and the house's storey count
from the scene metadata (the project's loader: sidecar, or derived from the MJCF); 95%
intervals as in the reports (Wilson for SR, bootstrap for SPL).

    python scripts/storey_breakdown.py results/val/full results/val/frontier \
        --episodes episodes/val.json.gz [--out results/val/storeys.md]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd

from objnav_mj.bench.stats import bootstrap_mean_interval, wilson_interval
from objnav_mj.episodes.schema import load_episodes
from objnav_mj.episodes.splits import resolve_scene_path
from objnav_mj.scenes.derive import scene_metadata

GROUPS = ("one-storey house", "two-storey, same storey", "two-storey, other storey")


def _group(info: dict[str, float], two_storey: bool) -> str:
    if not two_storey:
        return GROUPS[0]
    return GROUPS[2] if info.get("cross_storey", 0.0) else GROUPS[1]


def breakdown(run_dirs: list[Path], episodes_path: Path, scenes_root: Path) -> pd.DataFrame:
    """One row per run and group: N, SR with its interval, SPL with its interval (percent)."""
    episodes = {e.episode_id: e for e in load_episodes(episodes_path)}
    storeys: dict[str, bool] = {}
    for ep in episodes.values():
        if ep.scene_id not in storeys:
            meta = scene_metadata(resolve_scene_path(scenes_root, ep.scene_id))
            storeys[ep.scene_id] = len(meta.storeys or ()) > 1
    rows = []
    for run in run_dirs:
        lines = (run / "episodes.jsonl").read_text().splitlines()
        records = [json.loads(line) for line in lines if line.strip()]
        for group in GROUPS:
            sel = [
                r
                for r in records
                if r["episode_id"] in episodes
                and _group(episodes[r["episode_id"]].info, storeys[r["scene_id"]]) == group
            ]
            if not sel:
                continue
            wins = sum(bool(r["success"]) for r in sel)
            lo, hi = wilson_interval(wins, len(sel))
            spl = [100.0 * r["spl"] for r in sel]
            slo, shi = bootstrap_mean_interval(spl)
            rows.append(
                {
                    "run": run.name,
                    "goal": group,
                    "N": len(sel),
                    "SR (%)": f"{100.0 * wins / len(sel):.1f}",
                    "SR 95% CI": f"{100 * lo:.1f}-{100 * hi:.1f}",
                    "SPL (%)": f"{sum(spl) / len(spl):.1f}",
                    "SPL 95% CI": f"{slo:.1f}-{shi:.1f}",
                }
            )
    return pd.DataFrame(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path, help="run directories (episodes.jsonl)")
    parser.add_argument("--episodes", type=Path, required=True, help="the runs' episode file")
    parser.add_argument("--scenes-root", type=Path, default=Path("scenes"))
    parser.add_argument("--out", type=Path, default=None, help="also write the table here")
    args = parser.parse_args()
    table = breakdown(args.runs, args.episodes, args.scenes_root).to_markdown(index=False)
    print(table)
    if args.out is not None:
        args.out.write_text(table + "\n")


if __name__ == "__main__":
    main()
