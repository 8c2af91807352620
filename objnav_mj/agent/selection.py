"""Frontier ranking: QueryValueMap per frontier and SelectExplorationWaypoint (Algorithm 1)."""

from __future__ import annotations

import math

import cv2
import numpy as np

from objnav_mj.agent.config import ExplorationConfig
from objnav_mj.agent.frontiers import Frontier


def query_value_map(f: Frontier, values: np.ndarray, radius_cells: int) -> float:
    """QueryValueMap: the median value over the frontier's cells and a small band around them.

    The median is robust to a few cells that one glance scored very high or very low.
    """
    if radius_cells <= 0:
        return float(np.median(values[f.rows, f.cols]))
    h, w = values.shape
    r0, r1 = max(int(f.rows.min()) - radius_cells, 0), min(int(f.rows.max()) + radius_cells + 1, h)
    c0, c1 = max(int(f.cols.min()) - radius_cells, 0), min(int(f.cols.max()) + radius_cells + 1, w)
    sub = np.zeros((r1 - r0, c1 - c0), np.uint8)
    sub[f.rows - r0, f.cols - c0] = 1
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * radius_cells + 1,) * 2)
    sub = cv2.dilate(sub, k)
    vals = values[r0:r1, c0:c1][sub > 0]
    return float(np.median(vals))


def is_blacklisted(xy: tuple[float, float], blacklist: list[tuple[float, float]], r: float) -> bool:
    """Whether a point lies within `r` metres of a blacklisted point."""
    return any(math.hypot(xy[0] - b[0], xy[1] - b[1]) < r for b in blacklist)


def select_waypoint(
    frontiers: list[Frontier],
    previous_xy: tuple[float, float] | None,
    config: ExplorationConfig,
) -> Frontier | None:
    """SelectExplorationWaypoint.

    Sort by value (descending); among the frontiers within `value_tie_margin` of the best
    value, take the one with the shortest geodesic distance. Hysteresis: the frontier
    nearest the previous waypoint (within `blacklist_radius_m` + 0.5 m) is kept unless the
    proposal's value beats it by more than `hysteresis_margin`.
    """
    if not frontiers:
        return None
    ranked = sorted(frontiers, key=lambda f: (-f.value, f.distance))
    best = ranked[0].value
    ties = [f for f in ranked if f.value >= best - config.value_tie_margin]
    proposal = min(ties, key=lambda f: f.distance)
    return keep_unless_beaten(
        frontiers, proposal, previous_xy, config.hysteresis_margin, config.blacklist_radius_m
    )


def keep_unless_beaten(
    frontiers: list[Frontier],
    proposal: Frontier,
    previous_xy: tuple[float, float] | None,
    margin: float,
    blacklist_radius_m: float,
) -> Frontier:
    """Hysteresis: the frontier nearest the previous waypoint (within `blacklist_radius_m` +
    0.5 m of it) is kept unless the proposal's value beats it by more than `margin`."""
    if previous_xy is None:
        return proposal
    same = min(
        frontiers,
        key=lambda f: math.hypot(f.xy[0] - previous_xy[0], f.xy[1] - previous_xy[1]),
    )
    gap = math.hypot(same.xy[0] - previous_xy[0], same.xy[1] - previous_xy[1])
    if gap > blacklist_radius_m + 0.5:
        return proposal
    if proposal.value > same.value + margin:
        return proposal
    return same
