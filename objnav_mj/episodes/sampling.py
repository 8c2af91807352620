"""Episode sampling v1: start poses, balanced goal categories, reachable goals with view points.

Kept byte-identical for the v1 splits; it knows one storey only (the v2 sampler is
`sampling_v2.py`). `generate_episodes_for_dir` picks the sampler by number.
"""

from __future__ import annotations

import logging
import math
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from objnav_mj.episodes.schema import Episode, Goal, yaw_to_quaternion
from objnav_mj.seeding import stable_hash
from objnav_mj.sim.action_lattice import plan_actions
from objnav_mj.sim.collision import agent_collides
from objnav_mj.sim.config import SimConfig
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


def scene_goals(world: World, categories: list[str]) -> dict[str, list[Goal]]:
    """Category -> goals (instances with at least one view point), for categories present."""
    meta = world.scene.metadata.object_by_id()
    out: dict[str, list[Goal]] = {}
    for cat in categories:
        ids = world.instances_of(cat)
        if not ids:
            continue
        goals = []
        for iid, vps in world.view_points(ids).items():
            if len(vps) == 0:
                continue
            z = world.storey_z(world.instance_storey(iid))
            if iid in meta:
                pos = tuple(float(v) for v in meta[iid].position)
            else:
                c = world.instance_shapes[iid].centroid
                pos = (float(c.x), float(c.y), z)
            goals.append(
                Goal(
                    instance_id=iid,
                    object_category=cat,
                    position=pos,
                    view_points=[(float(x), float(y), z) for x, y in vps],
                )
            )
        if goals:
            out[cat] = goals
    return out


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


def generate_episodes_for_dir(
    scenes_dir: Path,
    per_scene: int,
    seed: int,
    config: SimConfig | None = None,
    sampling: SamplingConfig | None = None,
    scenes_root: Path | None = None,
    sampler: int = 1,
    scene_id_dir: str | None = None,
    workers: int = 1,
) -> list[Episode]:
    """Episodes for every `*.xml` in a directory; scene ids relative to `scenes_root`
    (or `<scene_id_dir>/<file>`: the renamed v1 splits keep their original ids).

    Each scene draws from `default_rng([seed, stable_hash(scene_id, "little")])`, so adding a scene
    never changes another scene's episodes. `sampler` 1 is this module, 2 `sampling_v2`;
    `workers` > 1 samples houses in parallel processes (same bytes).
    """
    scenes_dir = Path(scenes_dir)
    root = Path(scenes_root) if scenes_root is not None else scenes_dir.parent
    config = config or SimConfig()
    xmls = sorted(scenes_dir.glob("*.xml"))
    if not xmls:
        raise FileNotFoundError(f"{scenes_dir}: no scene *.xml files")
    jobs = []
    for xml in xmls:
        if scene_id_dir is not None:
            scene_id = f"{scene_id_dir}/{xml.name}"
        else:
            scene_id = xml.resolve().relative_to(root.resolve()).as_posix()
        jobs.append((xml, scene_id, per_scene, seed, config, sampling, sampler, None))
    if sampler == 2:
        jobs = _with_category_plan(jobs, per_scene, seed, sampling)
    if workers <= 1 or len(jobs) <= 1:
        per_house = [_scene_episodes(job) for job in jobs]
    else:  # houses are independent: same episodes in any order, gathered in file order
        with ProcessPoolExecutor(max_workers=workers) as pool:
            per_house = list(pool.map(_scene_episodes, jobs))
    return [ep for eps in per_house for ep in eps]


def _scene_episodes(job: tuple) -> list[Episode]:
    """One scene's episodes (a process-pool job)."""
    from objnav_mj.episodes.sampling_v2 import SamplingConfigV2, sample_scene_episodes_v2

    xml, scene_id, per_scene, seed, config, sampling, sampler, plan = job
    world = World(xml, config)
    rng = np.random.default_rng([seed, stable_hash(scene_id, byteorder="little")])
    if sampler == 1:
        return sample_scene_episodes(world, scene_id, per_scene, rng, sampling)
    v2 = sampling if isinstance(sampling, SamplingConfigV2) else SamplingConfigV2()
    planned, rarest_first, strata = plan if plan is not None else (None, None, None)
    return sample_scene_episodes_v2(
        world, scene_id, per_scene, rng, v2, planned, rarest_first, strata
    )


def _with_category_plan(
    jobs: list[tuple], per_scene: int, seed: int, sampling: SamplingConfig | None
) -> list[tuple]:
    """The v2 jobs with each house's share of one split-wide category plan (category_plan.py),
    from the instance counts in the houses' metadata, and, when the strata are weighted, of
    the split's d0 strata quotas; each plan draws from its own stream."""
    from objnav_mj.episodes.category_plan import plan_categories
    from objnav_mj.episodes.sampling_v2 import SamplingConfigV2, strata_quotas
    from objnav_mj.scenes.derive import scene_metadata

    v2 = sampling if isinstance(sampling, SamplingConfigV2) else SamplingConfigV2()
    n_cross = int(round(v2.cross_storey_share * per_scene))
    counts, reserved = [], []
    for job in jobs:
        meta = scene_metadata(job[0])
        held: dict[str, int] = {}
        storeys: dict[str, set[int]] = {}
        for obj in meta.objects:
            if obj.category in v2.categories:
                held[obj.category] = held.get(obj.category, 0) + 1
                storeys.setdefault(obj.category, set()).add(obj.storey or 0)
        counts.append(held)
        one_storey = {c for c, ks in storeys.items() if len(ks) == 1}
        reserved.append((one_storey, n_cross if len(meta.storeys or ()) > 1 else 0))
    rng = np.random.default_rng([seed, stable_hash("category_plan", byteorder="little")])
    plans = plan_categories(
        counts,
        v2.categories,
        per_scene,
        rng,
        share_bounds=v2.share_bounds,
        max_single=v2.max_single_per_house,
        max_multi=v2.max_multi_per_house,
        reserved=reserved,
    )
    totals = Counter(c for plan in plans for c in plan)
    rarest_first = sorted(v2.categories, key=lambda c: (totals[c], v2.categories.index(c)))
    strata: list[list[int] | None] = [None] * len(jobs)  # equal shares: each house cycles
    if v2.strata_weights is not None:
        strata_rng = np.random.default_rng([seed, stable_hash("strata_plan", byteorder="little")])
        strata = strata_quotas(v2, len(jobs), per_scene, strata_rng)
    return [
        (*job[:-1], (plan, rarest_first, house_strata))
        for job, plan, house_strata in zip(jobs, plans, strata, strict=True)
    ]
