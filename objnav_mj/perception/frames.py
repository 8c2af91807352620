"""Labelled RGB-D frames from a house: pose sampling and rendering, shared by build and eval.

Poses come in two kinds, half each: `walk` poses along seeded random walks over the navigable
grid (what an exploring agent sees: walls, doorways, furniture at any distance) and `object`
poses on navigable cells 0.5-4 m from a target-category object, looking at it with some
jitter (so every target category appears often enough to learn it, at the distances the
agent's stop rule cares about).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.renderer import EgoRenderer
from objnav_mj.sim.world import World
from objnav_mj.types import TARGET_CATEGORIES

OBJECT_RING_M = (0.5, 4.0)
HEADING_JITTER_RAD = 0.35
WALK_FORWARD_PROB = 0.7


@dataclass(frozen=True)
class Pose:
    """An agent pose in world coordinates and how it was drawn."""

    x: float
    y: float
    heading: float
    kind: str  # walk | object


def _walk_poses(world: World, rng: np.random.Generator, n: int, cfg: SimConfig) -> list[Pose]:
    """Poses along random walks (forward with WALK_FORWARD_PROB, else turn), 2 walks."""
    cells = np.argwhere(world.grid.navigable)
    poses: list[Pose] = []
    walks = 2
    for w in range(walks):
        length = n // walks + (1 if w < n % walks else 0)
        xy = world.grid.cell_to_world(cells[int(rng.integers(len(cells)))])
        heading = float(rng.uniform(-math.pi, math.pi))
        while length > 0:
            if rng.random() < WALK_FORWARD_PROB:
                step = xy + cfg.forward_step * np.array([math.cos(heading), math.sin(heading)])
                if bool(world.grid.is_navigable(step)):
                    xy = step
                else:
                    heading += float(rng.choice([-1.0, 1.0])) * cfg.turn_angle
            else:
                heading += float(rng.choice([-1.0, 1.0])) * cfg.turn_angle
            poses.append(Pose(float(xy[0]), float(xy[1]), float(heading), "walk"))
            length -= 1
    return poses


def _object_poses(
    world: World,
    rng: np.random.Generator,
    n: int,
    look_weights: dict[str, float] | None = None,
) -> list[Pose]:
    """Poses looking at objects; categories drawn among those present.

    Without `look_weights` the categories are the targets, drawn uniformly (what evaluation
    uses); with it, any category with a weight may be looked at, drawn in proportion to its
    weight (a training set can look at chairs more often, or at look-alike distractors).
    """
    meta = world.scene.metadata
    weights = look_weights or dict.fromkeys(TARGET_CATEGORIES, 1.0)
    by_cat: dict[str, list] = {}
    for o in meta.objects:
        if weights.get(o.category, 0.0) > 0:
            by_cat.setdefault(o.category, []).append(o)
    cells_xy = world.grid.cell_to_world(np.argwhere(world.grid.navigable))
    cats = sorted(by_cat)
    p = np.array([weights[c] for c in cats], dtype=np.float64)
    p = p / p.sum() if cats else p
    poses: list[Pose] = []
    tries = 0
    while cats and len(poses) < n and tries < 20 * n:
        tries += 1
        if look_weights is None:
            cat = cats[int(rng.integers(len(cats)))]  # the original draw: eval poses unchanged
        else:
            cat = cats[int(rng.choice(len(cats), p=p))]
        objs = by_cat[cat]
        obj = objs[int(rng.integers(len(objs)))]
        centre = np.array(obj.position[:2])
        d = np.hypot(*(cells_xy - centre).T)
        ring = np.flatnonzero((d >= OBJECT_RING_M[0]) & (d <= OBJECT_RING_M[1]))
        if ring.size == 0:
            continue
        xy = cells_xy[ring[int(rng.integers(ring.size))]]
        look = math.atan2(centre[1] - xy[1], centre[0] - xy[0])
        heading = look + float(rng.normal(0.0, HEADING_JITTER_RAD))
        poses.append(Pose(float(xy[0]), float(xy[1]), heading, "object"))
    return poses


def sample_poses(
    world: World,
    rng: np.random.Generator,
    n: int,
    cfg: SimConfig,
    look_weights: dict[str, float] | None = None,
    object_share: float = 0.5,
) -> list[Pose]:
    """n poses: walks, and `object_share` of them looking at objects (walks fill up)."""
    objects = _object_poses(world, rng, int(n * object_share), look_weights)
    return _walk_poses(world, rng, n - len(objects), cfg) + objects


def render_pose(
    world: World, renderer: EgoRenderer, pose: Pose
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rgb, depth, semantic instance ids) at the camera's full resolution."""
    world.scene.set_agent_pose(pose.x, pose.y, pose.heading)
    rgb, depth, semantic = renderer.render(semantic=True)
    return rgb, depth, semantic
