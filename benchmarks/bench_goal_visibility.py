"""Rendered goal visibility at the start: the share of a split's episodes in which any pixel of
a goal object shows while the agent turns a full circle at its start pose.

    python benchmarks/bench_goal_visibility.py SPLIT [--limit N] [--json OUT]

Each episode is reset at its start pose and turned left in the simulator's turn steps until
it has faced every direction; a frame shows the goal when its full-resolution semantic image
holds a pixel of one of the episode's goal instances (an instance of the category that is not
a goal, e.g. one without a view point, does not count). Unlike the samplers' ray check
(episodes/checks.py: rays at a 4-pixel step, 5 m depth range), this is what the camera
renders, at any distance.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np


def rendered_visibility(split: str, limit: int | None = None) -> dict[str, object]:
    """Episodes, how many show a goal pixel during the turn, and which."""
    from objnav_mj.episodes.schema import load_episodes
    from objnav_mj.paths import episodes_file
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.env import ObjectNavEnv
    from objnav_mj.types import Action

    episodes = load_episodes(episodes_file(split))[: limit or None]
    config = SimConfig(semantic=True)
    env = ObjectNavEnv(config, episodes=episodes, split=split)
    turns = math.ceil(360.0 / config.turn_angle_deg)
    seen: list[str] = []
    try:
        for ep in episodes:
            goals = [g.instance_id for g in ep.goals]
            obs, _ = env.reset(options={"episode": ep})
            visible = bool(np.isin(obs["semantic"], goals).any())
            for _ in range(turns - 1):
                if visible:
                    break
                obs, _, _, _, _ = env.step(int(Action.TURN_LEFT))
                visible = bool(np.isin(obs["semantic"], goals).any())
            if visible:
                seen.append(ep.episode_id)
    finally:
        env.close()
    return {
        "split": split,
        "episodes": len(episodes),
        "goal_visible": len(seen),
        "share": len(seen) / max(1, len(episodes)),
        "episode_ids": seen,
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("split")
    ap.add_argument("--limit", type=int, default=None, help="first N episodes only")
    ap.add_argument("--json", type=Path, default=None, help="write the figures here too")
    args = ap.parse_args()
    t0 = time.perf_counter()
    out = rendered_visibility(args.split, args.limit)
    print(
        f"split {out['split']}: {out['goal_visible']} of {out['episodes']} episodes "
        f"({100.0 * out['share']:.1f}%) show a goal pixel during a full turn at the start "
        f"({time.perf_counter() - t0:.0f} s)"
    )
    if args.json is not None:
        args.json.write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
