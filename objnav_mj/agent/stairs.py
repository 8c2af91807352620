"""Stairs from depth: which depth points are steps the agent can climb, not obstacles.

Per image column (one azimuth), the highest point in each `stair_bin_m` bin of horizontal
distance gives the column's surface profile, starting at the agent's own standing height.
Walking the profile outwards, the surface stays walkable while every change between
neighbouring bins is at most `stair_max_rise_m` (Habitat's max climb): a riser is one such
jump, a wall or a sofa front a bigger one, and the profile stops being walkable there. A column
whose walkable part climbs (or descends) at least `stair_min_steps` rises of
`stair_min_rise_m` or more has a staircase: its walkable points above the floor band are
stairs up, those below it stairs down. A single low object (one rise, then a fall or an
edge) is not a regular rise pattern and stays an obstacle. Everything is vectorised over
columns: the cost is a few array passes per frame. Heights are relative to the current
storey's floor, so "up" marks a staircase to the storey above, "down" one to the storey below.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from objnav_mj.agent.config import AgentConfig


@dataclass
class StepPoints:
    """Per strided depth point: True where the point lies on climbable stairs."""

    up: np.ndarray  # bool (rows, cols): stairs rising from the agent's level
    down: np.ndarray  # bool (rows, cols): stairs falling from the agent's level


def classify_steps(
    horizontal: np.ndarray,
    height: np.ndarray,
    valid: np.ndarray,
    standing: float,
    config: AgentConfig,
    on_stairs: bool = False,
) -> StepPoints:
    """Stairs among the strided depth points.

    `horizontal`: horizontal distance of each point from the camera (m); `height`: its height
    above the current storey's floor (m); `valid`: points with depth; `standing`: the height of
    the surface the agent stands on above that floor (0 on the floor, a tread's height on
    stairs); `on_stairs`: the agent stands on a flight already mapped, so the treads hidden
    near its feet may also rise. All arrays have the strided image's shape (rows, cols).
    """
    cfg = config
    rows, cols = height.shape
    nbins = int(np.ceil(cfg.mapping.explore_range_m / cfg.storeys.stair_bin_m)) + 1
    use = (
        valid
        & (height <= standing + cfg.storeys.stair_max_height_m)
        & (horizontal < cfg.mapping.explore_range_m)
    )
    # the used points only, in row-major order: flat index, column, distance bin and height
    flat = np.flatnonzero(use)
    col = flat % cols
    b = np.minimum((horizontal[use] / cfg.storeys.stair_bin_m).astype(np.int64), nbins - 1)
    h = height[use]
    # bins x columns: the walks outwards run down axis 0, one vector operation per bin
    profile = _bin_max((b + 1) * cols + col, h, (nbins + 1) * cols).reshape(nbins + 1, cols)
    profile[0] = standing  # the agent's own cell
    seen = np.isfinite(profile)
    # forward-fill empty bins with the last seen height (no evidence of a change there)
    last = np.maximum.accumulate(np.where(seen, np.arange(nbins + 1)[:, None], 0), axis=0)
    filled = profile[last, np.arange(cols)]
    jump = np.diff(filled, axis=0)  # (nbins, cols): change entering bin k
    # the camera cannot see the floor near its feet: steps going down may hide in a gap of
    # unseen bins, so a fall after a gap may be one rise per `stair_min_run_m` of gap
    max_fall = _max_fall(nbins, cfg)[np.arange(1, nbins + 1)[:, None] - last[:-1]]
    max_rise = max_fall if on_stairs else cfg.storeys.stair_max_rise_m
    ok = (jump <= max_rise) & (jump >= -max_fall)
    walkable = np.logical_and.accumulate(ok, axis=0)
    rises = np.count_nonzero(walkable & (jump >= cfg.storeys.stair_min_rise_m), axis=0)
    falls = np.count_nonzero(walkable & (jump <= -cfg.storeys.stair_min_rise_m), axis=0)
    staircase = (rises >= cfg.storeys.stair_min_steps) | (falls >= cfg.storeys.stair_min_steps)
    up = np.zeros((rows, cols), bool)
    down = np.zeros((rows, cols), bool)
    if not staircase.any():  # most frames: no column has a flight, nothing to mark
        return StepPoints(up=up, down=down)
    # a point is on the staircase when its bin is walkable and it is not far below the
    # bin's surface (the riser face up to the tread, not something under an overhang); only
    # the points of a staircase's columns can be
    level = filled[1:]  # the surface height of each bin
    pick = staircase[col]
    flat, col, b, h = flat[pick], col[pick], b[pick], h[pick]
    on = walkable[b, col] & (h >= level[b, col] - cfg.storeys.stair_max_rise_m)
    # from half a rise off the floor: the whole first riser is part of the flight (its foot
    # seen at a glance would otherwise stay an obstacle across the entry)
    floor = cfg.storeys.stair_min_rise_m / 2.0
    up.reshape(-1)[flat[on & (h > floor)]] = True
    down.reshape(-1)[flat[on & (h < -floor)]] = True
    return StepPoints(up=up, down=down)


def _max_fall(nbins: int, config: AgentConfig) -> np.ndarray:
    """The largest fall allowed after a gap of g bins since the last seen one, indexed by g
    (0..nbins): one rise per `stair_min_run_m` of gap, at least one."""
    sc = config.storeys
    gap_m = np.arange(nbins + 1) * sc.stair_bin_m
    return sc.stair_max_rise_m * np.maximum(1.0, np.floor(gap_m / sc.stair_min_run_m))


MM_PER_M = 1000.0
HEIGHT_LIMIT_MM = 1 << 19  # heights are clipped to +-524 m
NO_POINT = np.iinfo(np.int64).min  # a cell no point fell in


def _bin_max(cells: np.ndarray, heights: np.ndarray, size: int) -> np.ndarray:
    """The highest height (to the millimetre) per cell index 0..size-1, -inf where no point:
    `np.maximum.at` on integer millimetres (numpy's fast path; on floats, or as a sort of
    the points, several times slower)."""
    mm = np.clip(np.round(heights * MM_PER_M), -HEIGHT_LIMIT_MM, HEIGHT_LIMIT_MM - 1)
    top = np.full(size, NO_POINT, np.int64)
    np.maximum.at(top, cells, mm.astype(np.int64))
    return np.where(top > NO_POINT, top / MM_PER_M, -np.inf)


def floor_drops(
    horizontal: np.ndarray, height: np.ndarray, valid: np.ndarray, config: AgentConfig
) -> np.ndarray:
    """Per image column, the horizontal distance where the floor ends in a drop (NaN: none).

    A steep flight down is invisible from its top: its slope matches the camera's lowest ray,
    so the rays past the top nosing reach nothing within the depth range. What the camera does
    see is the floor ending without anything standing on its edge: in a column, the run of
    floor points (within `drop_floor_tol_m` of the agent's floor) from the bottom row out is
    followed by out-of-range pixels or by points below the floor (the slab's edge, the
    stairwell's walls seen through the hole), nearer than `drop_max_m`. A wall, a sofa or a
    doorway would be seen beyond the floor instead, and an open floor ends at the depth range,
    not before it. Only meaningful while the agent stands on a floor (heights from it).
    """
    cfg = config
    rows, cols = height.shape
    floor = valid & (np.abs(height) <= cfg.storeys.drop_floor_tol_m)
    # the floor run from the bottom row up (the floor at the camera's feet outwards); its
    # first non-floor pixel must be a hole, and the one after it too
    run = np.argmax(~floor[::-1, :], axis=0)  # floor pixels at the bottom of each column
    run = np.where(floor.all(axis=0), rows, run)
    top = rows - run  # row of the farthest floor pixel of the run
    ci = np.arange(cols)
    r1 = np.clip(top - 1, 0, rows - 1)
    r2 = np.clip(top - 2, 0, rows - 1)
    # past the edge: out of range, or something below the floor (the slab's edge, the
    # stairwell's walls seen through the hole): neither a floor going on nor a thing on it
    below = -cfg.storeys.drop_floor_tol_m
    hole1 = ~valid[r1, ci] | (height[r1, ci] < below)
    hole2 = ~valid[r2, ci] | (height[r2, ci] < below)
    edge = horizontal[np.clip(top, 0, rows - 1), ci]
    drop = (run >= 1) & (top >= 2) & hole1 & hole2 & (edge < cfg.storeys.drop_max_m)
    return _enough_columns(drop, edge, cfg)


def _enough_columns(hit: np.ndarray, distance: np.ndarray, config: AgentConfig) -> np.ndarray:
    """`distance` where `hit`, NaN elsewhere; all NaN when fewer than `drop_min_columns`
    columns hit (one frame's evidence for a drop or a hole)."""
    if int(hit.sum()) < config.storeys.drop_min_columns:
        return np.full(hit.shape, np.nan)
    return np.where(hit, distance, np.nan)


def floor_holes(
    horizontal: np.ndarray,
    height: np.ndarray,
    valid: np.ndarray,
    camera_height: float,
    config: AgentConfig,
) -> np.ndarray:
    """Per image column, the nearest horizontal distance where a ray passed through the
    floor's plane without meeting floor (NaN: none).

    `floor_drops` needs the floor's end in view, which the camera's lowest ray reaches only
    from `camera_height / tan(vfov / 2)` away (1.4 m): walking up to a stairwell, or turning
    at its edge, the bottom rows already see the treads or the storey below through the hole,
    and the drop rule alone would map the stairwell as free floor. A point more than
    `hole_min_depth_m` below the agent's floor proves a hole where its ray crossed the floor's
    height: `horizontal * camera_height / (camera_height - height)`, at or past the real edge.
    Heights are from the agent's floor (only meaningful while it stands on one).
    """
    cfg = config
    deep = valid & (height < -cfg.storeys.hole_min_depth_m)
    if not deep.any():
        return np.full(height.shape[1], np.nan)
    cross = np.full(height.shape, np.inf)
    cross[deep] = horizontal[deep] * camera_height / (camera_height - height[deep])
    nearest = cross.min(axis=0)
    return _enough_columns(np.isfinite(nearest) & (nearest < cfg.storeys.drop_max_m), nearest, cfg)
