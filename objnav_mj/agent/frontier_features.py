"""Features of the frontiers at one selection: what the agent's own maps and memory say about each.

One function for training and use (`frontier_features`), so a model trained on `train` houses
reads exactly what the agent computes at run time. Per frontier:

- how far: the planned path (metres, and beyond the nearest frontier's), the straight line and
  the detour (path over line), the straight line from the episode's start;
- where it leads: its distance from the centre of the known part of the planning window, how
  much going there leads away from that centre (the cosine between the way to it and the way
  out of the known part), the nearest other frontier;
- what it opens onto: its size, whether it is a flight to an unvisited storey, the unknown and
  obstacle shares of boxes around it on the planning grid, whether the agent faces it;
- what was seen near it: per category of the vocabulary, the nearness (exp(-d / 3 m)) of the
  nearest sighting on this storey (`Sightings`), and whether the category was seen anywhere;
- the episode: the target one-hot, the storey, how many storeys were visited, the explored
  area, the number of frontiers and the step.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import cv2
import numpy as np

from objnav_mj.agent.frontiers import Frontier
from objnav_mj.agent.geometry import cells_of
from objnav_mj.agent.planner import PlanGrid
from objnav_mj.agent.sightings import Sightings
from objnav_mj.constants import TARGET_CATEGORIES

NEAR_M = 3.0  # nearness scale of a sighting
BOX_M = (1.5, 4.0)  # half sides of the boxes whose unknown / obstacle shares are features
DIST_NORM = 10.0
STEP_NORM = 500.0
AREA_NORM = 100.0
BASE = (
    "path",
    "path_beyond_nearest",
    "log_path",
    "line",
    "detour",
    "from_start",
    "from_known_centre",
    "away_from_known",
    "nearest_other_frontier",
    "size",
    "stairs",
    "facing",
    *(f"unknown_{b}" for b in BOX_M),
    *(f"obstacle_{b}" for b in BOX_M),
    "storey",
    "storeys_visited",
    "explored_area",
    "frontiers",
    "step",
)


@dataclass(frozen=True)
class FrontierFeatureSpec:
    """The sighting vocabulary a model was trained with (its card lists it)."""

    categories: tuple[str, ...]

    @cached_property
    def names(self) -> tuple[str, ...]:
        """One name per feature, in vector order."""
        near = [f"near_{c}" for c in self.categories]
        seen = [f"seen_{c}" for c in self.categories]
        return (*BASE, *near, *seen, *(f"goal_{t}" for t in TARGET_CATEGORIES))

    @property
    def size(self) -> int:
        """Length of a feature vector."""
        return len(self.names)


@dataclass(frozen=True)
class SelectionView:
    """The agent's state at one frontier selection, as the features read it."""

    target: str
    gps: np.ndarray
    heading: float
    storey: int
    storeys_visited: int
    step: int
    sightings: Sightings


def _box_shares(grid: PlanGrid, integral: np.ndarray, xy: np.ndarray, half_m: float) -> np.ndarray:
    """Share of a layer's cells (given as its `cv2.integral`) in the box of half side `half_m`
    around each point (cells outside the window count as unknown-free)."""
    h, w = integral.shape[0] - 1, integral.shape[1] - 1
    k = max(int(round(half_m / grid.cell_m)), 1)
    rows, cols = grid.to_cells(xy[:, 0], xy[:, 1])
    r0, r1 = np.clip(rows - k, 0, h), np.clip(rows + k + 1, 0, h)
    c0, c1 = np.clip(cols - k, 0, w), np.clip(cols + k + 1, 0, w)
    total = integral[r1, c1] - integral[r0, c1] - integral[r1, c0] + integral[r0, c0]
    return total / float((2 * k + 1) ** 2)


def frontier_features(
    frontiers: list[Frontier], grid: PlanGrid, view: SelectionView, spec: FrontierFeatureSpec
) -> np.ndarray:
    """(N, spec.size) float32 features of the frontiers (in the order given)."""
    n = len(frontiers)
    if n == 0:
        return np.zeros((0, spec.size), np.float32)
    xy = np.array([f.xy for f in frontiers], np.float64)
    path = np.array([f.distance for f in frontiers], np.float64)
    rel = xy - view.gps[None, :2]
    line = np.hypot(rel[:, 0], rel[:, 1])
    bearing = np.arctan2(rel[:, 1], rel[:, 0]) - view.heading
    unknown = cv2.integral(grid.unknown.astype(np.uint8))
    obstacle = cv2.integral((~grid.navigable & ~grid.unknown).astype(np.uint8))
    boxes = [_box_shares(grid, unknown, xy, b) for b in BOX_M]
    boxes += [_box_shares(grid, obstacle, xy, b) for b in BOX_M]
    known_r, known_c = cells_of(~grid.unknown)
    area = known_r.size * grid.cell_m**2
    if known_r.size:
        kx, ky = grid.to_xy(known_r.mean(), known_c.mean())
        centre = np.array([float(kx), float(ky)])
    else:
        centre = np.asarray(view.gps[:2], np.float64)
    from_centre = xy - centre[None, :]
    out_dir = view.gps[:2] - centre
    out_norm = float(np.hypot(*out_dir))
    away = (rel @ (out_dir / out_norm)) / np.maximum(line, 1e-6) if out_norm > 1e-6 else np.zeros(n)
    gaps = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(gaps, np.inf)
    nearest_other = np.minimum(gaps.min(axis=1), DIST_NORM) if n > 1 else np.full(n, DIST_NORM)
    base = np.column_stack(
        [
            path / DIST_NORM,
            (path - path.min()) / DIST_NORM,
            np.log1p(path),
            line / DIST_NORM,
            path / np.maximum(line, 0.5),
            np.hypot(xy[:, 0], xy[:, 1]) / DIST_NORM,
            np.hypot(from_centre[:, 0], from_centre[:, 1]) / DIST_NORM,
            away,
            nearest_other / DIST_NORM,
            np.array([f.size for f in frontiers]) * grid.cell_m,
            np.array([f.stairs for f in frontiers], np.float64),
            np.cos(bearing),
            *boxes,
            np.full(n, float(view.storey)),
            np.full(n, float(view.storeys_visited)),
            np.full(n, area / AREA_NORM),
            np.full(n, n / 10.0),
            np.full(n, min(1.0, view.step / STEP_NORM)),
        ]
    )
    sight = view.sightings
    if sight.categories == spec.categories:
        near = np.exp(-sight.nearest(view.storey, xy) / NEAR_M)
        seen = np.broadcast_to(sight.seen_anywhere().astype(np.float64), (n, len(spec.categories)))
    else:  # the agent's vocabulary is not the model's: map by name
        near = np.zeros((n, len(spec.categories)))
        seen = np.zeros((n, len(spec.categories)))
        mine = np.exp(-sight.nearest(view.storey, xy) / NEAR_M)
        anywhere = sight.seen_anywhere()
        for j, c in enumerate(spec.categories):
            k = sight.index.get(c)
            if k is not None:
                near[:, j], seen[:, j] = mine[:, k], float(anywhere[k])
    goal = np.broadcast_to(
        np.array([t == view.target for t in TARGET_CATEGORIES], np.float64),
        (n, len(TARGET_CATEGORIES)),
    )
    out = np.concatenate([base, near, seen, goal], axis=1).astype(np.float32)
    assert out.shape[1] == spec.size
    return out
