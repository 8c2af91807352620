"""Episode sampler v1: start poses, balanced goal categories, reachable goals with view points.

Kept byte-identical for the v1 splits; it knows one storey only (the v2 sampler is
`sampling_v2.py`; `sampling.py` registers both and samples a directory).
"""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from objnav_mj.episodes.goals import scene_goals
from objnav_mj.episodes.jobs import SceneJob
from objnav_mj.episodes.schema import Episode, yaw_to_quaternion
from objnav_mj.sim.action_lattice import plan_actions
from objnav_mj.sim.collision import agent_collides
from objnav_mj.sim.goal_points import GoalPoints
from objnav_mj.sim.world import World
from objnav_mj.types import TARGET_CATEGORIES

log = logging.getLogger(__name__)


class SamplingConfig(BaseModel):
    """What makes a valid episode start."""

    model_config = ConfigDict(extra="forbid")

    min_geodesic: float = Field(1.0, ge=0.0)
    max_geodesic: float = Field(30.0, gt=0.0)
    min_ratio: float = Field(1.0, ge=1.0, description="minimum geodesic / euclidean ratio")
    categories: list[str] = Field(default_factory=lambda: list(TARGET_CATEGORIES))
    max_tries: int = Field(100, gt=0)


def sample_scene_episodes(
    world: World,
    scene_id: str,
    count: int,
    rng: np.random.Generator,
    sampling: SamplingConfig | None = None,
) -> list[Episode]:
    """`count` episodes in one scene, goal categories cycled over a shuffled present set."""
    sampling = sampling or SamplingConfig()
    goals = scene_goals(world, sampling.categories)
    grid = world.grid
    z = float(world.scene.metadata.floor_z)
    candidates: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for cat in goals:
        field = world.category_field(cat)[0]
        ok = grid.navigable & np.isfinite(field)
        ok &= (field >= sampling.min_geodesic) & (field <= sampling.max_geodesic)
        cells = np.argwhere(ok)
        if len(cells):
            candidates[cat] = (cells, field)
    cats = sorted(candidates)
    if not cats:
        log.warning("%s: no category has a reachable goal in range; no episodes", scene_id)
        return []
    order = [cats[i] for i in rng.permutation(len(cats))]
    stem = Path(scene_id).stem
    episodes = []
    for j in range(count):
        cat = order[j % len(order)]
        cells, field = candidates[cat]
        vps = np.concatenate([np.asarray(g.view_points)[:, :2] for g in goals[cat]])
        vp_points = GoalPoints(np.concatenate([np.asarray(g.view_points) for g in goals[cat]]))
        for _ in range(sampling.max_tries):
            cell = cells[int(rng.integers(len(cells)))]
            xy = grid.cell_to_world(cell)
            geo = float(field[cell[0], cell[1]])
            euc = float(np.sqrt(((vps - xy) ** 2).sum(axis=1)).min())
            ratio = geo / max(euc, 1e-6)
            if ratio < sampling.min_ratio or agent_collides(world.scene, xy[0], xy[1], 0.0):
                continue
            yaw = float(rng.uniform(-math.pi, math.pi))
            if not plan_actions(world, field[None], vp_points, xy, yaw, world.config, z):
                continue  # reachable on the grid but not with the discrete actions
            episodes.append(
                Episode(
                    episode_id=f"{stem}_{j:03d}",
                    scene_id=scene_id,
                    start_position=(float(xy[0]), float(xy[1]), z),
                    start_rotation=yaw_to_quaternion(yaw),
                    object_category=cat,
                    goals=goals[cat],
                    info={
                        "geodesic_distance": geo,
                        "euclidean_distance": euc,
                        "geodesic_to_euclidean_ratio": ratio,
                    },
                )
            )
            break
        else:
            log.warning(
                "%s: no valid start for %s after %d tries", scene_id, cat, sampling.max_tries
            )
    return episodes


def sample_house(world: World, job: SceneJob, rng: np.random.Generator) -> list[Episode]:
    """The v1 sampler on one house's job (its `sampling` config, v1 defaults when None)."""
    return sample_scene_episodes(world, job.scene_id, job.per_scene, rng, job.sampling)
