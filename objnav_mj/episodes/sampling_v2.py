"""Episode sampling v2: episodes hard enough to rank agents (issue "Benchmark v2").

Per episode, in this order:

- goal category: the house's share of the split-wide category plan (category_plan.py:
  balanced categories, as many single-instance episodes as the houses allow), the cross-storey
  episodes choosing first among the categories whose instances stand on one storey; when no
  planned category left has a valid start, the house's single-instance categories, then the
  split's least planned categories first; without a
  plan, the categories used least so far in this house, a single-instance one counting one use
  fewer, ties broken by the scene's random generator.
  Given the plan, each house is sampled on its own, so houses can run in parallel;
- d0 stratum: one of `strata` (geodesic metres to the nearest goal view point; every bin is
  >= `min_geodesic` = 3 m), dealt from split-wide quotas in `strata_weights` shares (without
  weights, each house cycles over a shuffled list of them); by default none planned under
  6 m, where a random walk with the detector solves about half of its episodes on train and
  val houses, and equal shares of the five others;
- in a house with two storeys, `cross_storey_share` of its episodes start on a storey where no
  goal instance is (every goal on the other storey); the others start on a storey with one;
- a start cell on a storey's floor (not on stairs) in the stratum, collision-free under MuJoCo,
  with geodesic / euclidean >= `min_ratio` for `ratio_share` of the episodes, outside every
  room holding a goal instance, with no goal instance visible over a full 360 deg turn
  (checks.py), and from which the oracle's action-lattice planner reaches a goal.

A requirement that a house cannot meet is relaxed in the order ratio, stratum (the next
shorter strata first, then any distance >= 3 m), storey (never the 3 m minimum, the visibility
rule or the start room), and the relaxation is logged.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections import Counter
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from objnav_mj.episodes.checks import PIXEL_STRIDE, goal_visible_from_start, start_room_has_goal
from objnav_mj.episodes.goals import scene_goals
from objnav_mj.episodes.jobs import HousePlan, SceneJob
from objnav_mj.episodes.schema import Episode, Goal, yaw_to_quaternion
from objnav_mj.seeding import stable_hash
from objnav_mj.sim.action_lattice import plan_actions
from objnav_mj.sim.collision import agent_collides
from objnav_mj.sim.goal_points import GoalPoints
from objnav_mj.sim.world import World
from objnav_mj.types import TARGET_CATEGORIES

log = logging.getLogger(__name__)


DEFAULT_STRATA = ((3.0, 6.0), (6.0, 9.0), (9.0, 12.0), (12.0, 15.0), (15.0, 20.0), (20.0, 40.0))
"""d0 strata, metres of geodesic to the nearest goal view point."""
DEFAULT_STRATA_WEIGHTS = (0.0, 1.0, 1.0, 1.0, 1.0, 1.0)
"""The default strata's shares."""


class SamplingConfigV2(BaseModel):
    """The v2 rules (defaults are the issue's targets)."""

    model_config = ConfigDict(extra="forbid")

    min_geodesic: float = Field(3.0, gt=0.0)
    strata: list[tuple[float, float]] = Field(default_factory=lambda: list(DEFAULT_STRATA))
    strata_weights: list[float] | None = Field(default_factory=lambda: list(DEFAULT_STRATA_WEIGHTS))
    """Relative share of each stratum. The default (2.2.0) plans no episode under 6 m, where a
    random walk with the detector solved half of its episodes on train and val houses; 3-6 m
    stays a relaxation for houses without a longer start. None (the 2.1 splits): equal shares,
    each house cycling over the strata in a shuffled order. Given: a planned split deals exact
    split-wide quotas to its houses, and a house sampled on its own draws its strata with these
    probabilities. Custom `strata` without weights get equal shares."""
    min_ratio: float = Field(1.2, ge=1.0)
    ratio_share: float = Field(0.6, ge=0.0, le=1.0)
    cross_storey_share: float = Field(0.4, ge=0.0, le=1.0)
    categories: list[str] = Field(default_factory=lambda: list(TARGET_CATEGORIES))
    share_bounds: tuple[float, float] = (0.12, 0.22)
    """Each category's share of a planned split's episodes (uniform would be 1/6)."""
    max_single_per_house: int = Field(4, ge=1)
    """Episodes of one house whose category it holds once (planned splits). 4 (episode sampler
    2.2.0): with 3 and the category shares, the plan's best on the 220 test houses is under
    40% single-instance episodes."""
    max_multi_per_house: int = Field(2, ge=1)
    """Episodes of one house whose category it holds several times (planned splits)."""
    max_tries: int = Field(60, gt=0)
    check_plan: bool = True
    plan_heuristic_weight: float = Field(1.5, ge=1.0)
    """Weighted A* for the start's reachability check (it needs a path, not the shortest): 5-8x
    fewer expansions in two-storey houses. The frozen val and mini episodes come out byte for
    byte as with the exact search (1.0)."""
    visibility_range_m: float | None = Field(None, gt=0.0, le=1000.0)
    """How far the start's visibility rays reach; None: the sensor's depth range (`max_depth`,
    5 m), which is what the v2 splits were sampled with. The camera renders farther than its
    depth range, so a goal 8 m away down a corridor shows in the RGB and semantic images."""
    visibility_stride_px: int = Field(PIXEL_STRIDE, ge=1, le=32)
    """Angular step of the visibility rays in pixels (`checks.PIXEL_STRIDE`: the v2 splits)."""

    @model_validator(mode="after")
    def _weights_match_strata(self) -> SamplingConfigV2:
        if "strata_weights" not in self.model_fields_set and self.strata != list(DEFAULT_STRATA):
            self.strata_weights = None
        w = self.strata_weights
        if w is not None and (len(w) != len(self.strata) or min(w) < 0 or sum(w) <= 0):
            raise ValueError(
                f"strata_weights {w} must give one weight >= 0 per stratum "
                f"({len(self.strata)}), not all zero"
            )
        return self

    def stratum_shares(self) -> np.ndarray:
        """Each stratum's share of the episodes (sums to 1)."""
        w = np.ones(len(self.strata)) if self.strata_weights is None else self.strata_weights
        w = np.asarray(w, dtype=np.float64)
        return w / w.sum()


def strata_quotas(
    cfg: SamplingConfigV2, houses: int, count: int, rng: np.random.Generator
) -> list[list[int]]:
    """Each house's d0 strata (indices into `cfg.strata`): split-wide quotas from the strata
    shares (largest remainder), shuffled and dealt `count` to a house, so the split's d0
    histogram is the one asked for, whatever the house order."""
    total = houses * count
    exact = cfg.stratum_shares() * total
    quota = np.floor(exact).astype(int)
    for i in np.argsort(-(exact - quota), kind="stable")[: total - int(quota.sum())]:
        quota[i] += 1
    deck = np.repeat(np.arange(len(cfg.strata)), quota)[rng.permutation(total)]
    return [[int(i) for i in deck[h * count : (h + 1) * count]] for h in range(houses)]


def _cells_for(
    world: World, field: np.ndarray, storeys: list[int], lo: float, hi: float
) -> list[tuple[int, np.ndarray]]:
    """(storey, cells) on storey floors (stairs excluded) with the field in [lo, hi)."""
    out = []
    for k in storeys:
        g = world.grids[k]
        ok = g.navigable & np.isfinite(field[k]) & (field[k] >= lo) & (field[k] < hi)
        if g.height is not None:
            ok &= np.abs(g.height - g.floor_z) < 1e-3
        cells = np.argwhere(ok)
        if len(cells):
            out.append((k, cells))
    return out


def _pick(rng: np.random.Generator, pools: list[tuple[int, np.ndarray]]) -> tuple[int, np.ndarray]:
    sizes = np.array([len(c) for _, c in pools], dtype=np.float64)
    i = int(rng.choice(len(pools), p=sizes / sizes.sum()))
    k, cells = pools[i]
    return k, cells[int(rng.integers(len(cells)))]


def _category_order(
    goals: dict[str, list[Goal]], used: Counter, rng: np.random.Generator
) -> list[str]:
    cats = sorted(goals)
    tiebreak = {c: float(v) for c, v in zip(cats, rng.random(len(cats)), strict=True)}
    # a single-instance category counts as used one time fewer: it may serve two episodes of a
    # house before a multi-instance category serves its first
    return sorted(cats, key=lambda c: (used[c] - (len(goals[c]) == 1), tiebreak[c]))


def sample_scene_episodes_v2(
    world: World,
    scene_id: str,
    count: int,
    rng: np.random.Generator,
    sampling: SamplingConfigV2 | None = None,
    planned: list[str] | None = None,
    rarest_first: list[str] | None = None,
    planned_strata: list[int] | None = None,
) -> list[Episode]:
    """`count` v2 episodes in one scene (`planned`: this house's categories from the split's
    category plan, one per episode; `rarest_first`: the categories by their planned share of
    the split, smallest first, the order in which off-plan fallbacks are tried;
    `planned_strata`: this house's d0 strata, indices into `sampling.strata`, from the split's
    quotas)."""
    cfg = sampling or SamplingConfigV2()
    used: Counter = Counter()  # categories of this house's episodes so far
    goals = scene_goals(world, cfg.categories)
    if not goals:
        log.warning("%s: no goal category with view points; no episodes", scene_id)
        return []
    goal_storeys = {
        c: {world.instance_storey(g.instance_id) for g in gs} for c, gs in goals.items()
    }
    two_storey = world.num_storeys > 1
    n_cross = int(round(cfg.cross_storey_share * count)) if two_storey else 0
    cross_plan = [True] * n_cross + [False] * (count - n_cross)
    cross_plan = [cross_plan[i] for i in rng.permutation(count)]
    if planned_strata is not None:
        strata = [cfg.strata[i] for i in planned_strata]
    elif cfg.strata_weights is None:
        strata = [
            cfg.strata[i % len(cfg.strata)] for i in rng.permutation(max(count, len(cfg.strata)))
        ]
    else:
        strata = [
            cfg.strata[i] for i in rng.choice(len(cfg.strata), size=count, p=cfg.stratum_shares())
        ]
    n_ratio = int(math.ceil(cfg.ratio_share * count))
    ratio_plan = [i < n_ratio for i in rng.permutation(count)]
    stem = Path(scene_id).stem
    remaining = [c for c in (planned or []) if c in goals]
    episodes: list[Episode] = []
    # cross-storey slots choose first: they need a category whose instances share one storey
    for j in sorted(range(count), key=lambda i: not cross_plan[i]):
        cross = cross_plan[j]
        fallback = _category_order(goals, used, rng)
        first = sorted(set(remaining), key=fallback.index)
        rest = [c for c in fallback if c not in first]
        if rarest_first:  # off the plan: single-instance categories of this house first (the
            # plan maximised them), then the split's rarest, to keep it balanced
            rest.sort(
                key=lambda c: (
                    len(goals[c]) != 1,
                    rarest_first.index(c) if c in rarest_first else len(goals),
                )
            )
        order = first + rest
        if cross:  # a category whose instances all stand on one storey, started elsewhere
            order = [c for c in order if len(goal_storeys[c]) == 1] or order
        episode = None
        for cat in order:
            episode = _sample_one(
                world,
                scene_id,
                f"{stem}_{j:03d}",
                cat,
                goals[cat],
                goal_storeys[cat],
                cross,
                strata[j],
                ratio_plan[j],
                cfg,
                rng,
            )
            if episode is not None:
                break
        if episode is None:
            log.warning("%s: no valid v2 start for episode %d", scene_id, j)
            continue
        used[episode.object_category] += 1
        if episode.object_category in remaining:
            remaining.remove(episode.object_category)
        episodes.append(episode)
    return sorted(episodes, key=lambda e: e.episode_id)


def _sample_one(
    world: World,
    scene_id: str,
    episode_id: str,
    cat: str,
    goals: list[Goal],
    goal_storeys: set[int],
    cross: bool,
    stratum: tuple[float, float],
    want_ratio: bool,
    cfg: SamplingConfigV2,
    rng: np.random.Generator,
) -> Episode | None:
    field = world.category_field(cat)
    all_storeys = list(range(world.num_storeys))
    if world.num_storeys > 1:
        storeys = [k for k in all_storeys if (k in goal_storeys) != cross]
    else:
        storeys = all_storeys
    lo_all = cfg.min_geodesic
    # a stratum without a valid start gives way to the next shorter ones, longest first, so a
    # relaxed episode stays as long as the house allows (not a uniform draw, mostly short)
    shorter = sorted((s for s in cfg.strata if s[0] < stratum[0]), reverse=True)
    attempts = [
        (storeys, stratum, want_ratio),
        (storeys, stratum, False),
        *[(storeys, s, False) for s in shorter],
        (storeys, (lo_all, math.inf), False),
        (all_storeys, (lo_all, math.inf), False),
    ]
    vps = np.concatenate([np.asarray(g.view_points) for g in goals])
    points = GoalPoints(vps)
    ids = [g.instance_id for g in goals]
    for level, (ks, (lo, hi), need_ratio) in enumerate(attempts):
        pools = _cells_for(world, field, ks, max(lo, lo_all), hi)
        if not pools:
            continue
        for _ in range(cfg.max_tries):
            k, cell = _pick(rng, pools)
            grid = world.grids[k]
            xy = grid.cell_to_world(cell)
            z = grid.floor_z
            geo = float(field[k][cell[0], cell[1]])
            delta = vps - np.array([xy[0], xy[1], z])
            euc = float(np.sqrt((delta**2).sum(axis=1)).min())
            ratio = geo / max(euc, 1e-6)
            if need_ratio and ratio < cfg.min_ratio:
                continue
            if agent_collides(world.scene, xy[0], xy[1], 0.0, z):
                continue
            if start_room_has_goal(world, (xy[0], xy[1]), k, ids):
                continue
            if goal_visible_from_start(
                world,
                (xy[0], xy[1], z),
                ids,
                cfg.visibility_stride_px,
                cfg.visibility_range_m,
            ):
                continue
            yaw = float(rng.uniform(-math.pi, math.pi))
            if cfg.check_plan and not plan_actions(
                world, field, points, xy, yaw, world.config, z, cfg.plan_heuristic_weight
            ):
                continue
            if level:
                log.info("%s %s: relaxed to rule set %d", scene_id, episode_id, level)
            start_storey = world.storey_of(z)
            return Episode(
                episode_id=episode_id,
                scene_id=scene_id,
                start_position=(float(xy[0]), float(xy[1]), float(z)),
                start_rotation=yaw_to_quaternion(yaw),
                object_category=cat,
                goals=goals,
                info={
                    "geodesic_distance": geo,
                    "euclidean_distance": euc,
                    "geodesic_to_euclidean_ratio": ratio,
                    "start_storey": float(start_storey),
                    "cross_storey": float(start_storey not in goal_storeys),
                },
            )
    return None


class SamplingConfigV3(SamplingConfigV2):
    """Sampler 3, the hard tier's: the v2 rules with two changes.

    - The start's visibility rays reach as far as the camera renders (any distance in a
      house) at a 2-pixel step. With the v2 check (5 m, 4 pixels) 5.7% of the first
      `val_hard` episodes showed a goal pixel during a rendered turn at their start, every one
      farther than 5 m; this check finds all of them.
    - d0 from 12 m, half of the episodes from 20 m. The hard tier's houses hold several
      instances of most categories (13% single-instance episodes, v2 `val` 51%) and a goal on
      almost every storey, so with the v2 strata the nearest-frontier agent solved about as
      many episodes as on `val` (54% of the first 134); by d0 it solved 56% at 12-15 m, 50% at
      15-20 m and 21% from 20 m.
    """

    visibility_range_m: float | None = Field(100.0, gt=0.0, le=1000.0)
    visibility_stride_px: int = Field(2, ge=1, le=32)
    strata_weights: list[float] | None = Field(
        default_factory=lambda: [0.0, 0.0, 0.0, 1.0, 1.0, 2.0]
    )


def sample_house(world: World, job: SceneJob, rng: np.random.Generator) -> list[Episode]:
    """The v2 sampler (and sampler 3, with its config) on one house's job: its share of the
    split's plan when planned (v2 defaults when `job.sampling` is not a v2 config)."""
    v2 = job.sampling if isinstance(job.sampling, SamplingConfigV2) else SamplingConfigV2()
    plan = job.plan
    return sample_scene_episodes_v2(
        world,
        job.scene_id,
        job.per_scene,
        rng,
        v2,
        plan.categories if plan is not None else None,
        plan.rarest_first if plan is not None else None,
        plan.strata if plan is not None else None,
    )


def plan_houses(
    jobs: list[SceneJob], per_scene: int, seed: int, sampling: BaseModel | None
) -> list[SceneJob]:
    """The v2 jobs with each house's share of one split-wide category plan (category_plan.py),
    from the instance counts in the houses' metadata, and, when the strata are weighted, of
    the split's d0 strata quotas; each plan draws from its own stream (v2 defaults when
    `sampling` is not a v2 config)."""
    from objnav_mj.episodes.category_plan import plan_categories
    from objnav_mj.scenes.derive import scene_metadata

    v2 = sampling if isinstance(sampling, SamplingConfigV2) else SamplingConfigV2()
    n_cross = int(round(v2.cross_storey_share * per_scene))
    counts, reserved = [], []
    for job in jobs:
        meta = scene_metadata(job.xml)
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
        dataclasses.replace(job, plan=HousePlan(plan, rarest_first, house_strata))
        for job, plan, house_strata in zip(jobs, plans, strata, strict=True)
    ]
