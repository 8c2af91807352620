"""A* over the agent's own action lattice (position, feet height, heading index): the shortest
sequence of discrete actions from a pose to a goal, as the env would execute it.

MOVE_FORWARD lands where the env would put it (`SurfaceMap.surface_at`) and must be navigable
on that storey's grid (conservative with respect to MuJoCo's collision test); turns change the
heading index; the goal's geodesic field is the heuristic. The oracle agent follows these plans
and the episode samplers use them to check that a start can reach its goal.
"""

from __future__ import annotations

import heapq
import math
from typing import Any

import numpy as np

from objnav_mj.types import Action

_TURN_COST = 0.01  # metres-equivalent per turn: shortest path first, fewest turns second
_MAX_EXPANSIONS = 300_000


def plan_actions(
    world: Any,
    field: np.ndarray,
    goals: Any,
    position: np.ndarray,
    heading: float,
    cfg: Any,
    z: float | None = None,
    heuristic_weight: float = 1.0,
) -> list[tuple[Action, tuple[float, float, float], float]]:
    """A* over (position, feet height, heading index) from a pose to any pose within the
    success distance of a goal view point (`goals.distance(xy, z)`); returns
    [(action, (x, y, z) after, heading after), ...] ([] if none).

    `heuristic_weight` > 1 is weighted A*: a path at most that many times the shortest, found
    with far fewer expansions (the lattice of 0.25 m steps at 12 headings reaches nearly every
    grid cell, so the exact search expands a wide band around the path). The oracle keeps 1;
    a check that only needs some path (the episode sampler) may inflate it."""
    grid = world.grid
    surfaces = world.surfaces
    rows, cols = grid.shape
    x0, y0 = grid.origin
    cs = grid.cell_size
    n_head = int(round(2 * math.pi / cfg.turn_angle))
    step = cfg.forward_step
    h0 = float(heading)
    dirs = [
        (math.cos(h0 + k * cfg.turn_angle) * step, math.sin(h0 + k * cfg.turn_angle) * step)
        for k in range(n_head)
    ]
    succ = cfg.success_distance - 1e-6

    def cell(x: float, y: float) -> tuple[int, int]:
        return int(math.floor((y - y0) / cs)), int(math.floor((x - x0) / cs))

    def storey_grid(x: float, y: float, z: float) -> tuple[np.ndarray, np.ndarray, int]:
        if world.num_storeys == 1:
            return grid.navigable, field[0], 0
        k = world.storeys.storeys_at(np.array([x, y]), z)[0]
        return world.grids[k].navigable, field[k], k

    def free(x: float, y: float, z: float) -> bool:
        r, c = cell(x, y)
        nav = storey_grid(x, y, z)[0]
        return 0 <= r < rows and 0 <= c < cols and bool(nav[r, c])

    def heuristic(x: float, y: float, z: float) -> float:
        r, c = cell(x, y)
        nav, values, _ = storey_grid(x, y, z)
        if 0 <= r < rows and 0 <= c < cols and nav[r, c]:
            return float(values[r, c])
        return world.geodesic(field, np.array([x, y]), z)

    def level(z: float) -> int:
        return int(round(z * 100.0))

    sx, sy = float(position[0]), float(position[1])
    sz = float(world.storey_z(0) if z is None else z)
    h = heuristic(sx, sy, sz) * heuristic_weight
    if not math.isfinite(h):
        return []
    counter = 0
    frontier = [(h, counter, 0.0, (sx, sy, sz, 0))]
    start_key = (level(sz), *cell(sx, sy), 0)
    parent: dict[tuple, tuple | None] = {start_key: None}
    pose_of: dict[tuple, tuple] = {start_key: (sx, sy, sz, 0, None)}
    best_g: dict[tuple, float] = {start_key: 0.0}
    expansions = 0
    while frontier and expansions < _MAX_EXPANSIONS:
        _, _, g, (x, y, zz, k) = heapq.heappop(frontier)
        key = (level(zz), *cell(x, y), k)
        if g > best_g.get(key, math.inf) + 1e-12:
            continue
        expansions += 1
        if heuristic(x, y, zz) < 0.5 and goals.distance([x, y], zz) <= succ:
            return _unwind(key, parent, pose_of, h0, cfg.turn_angle)
        moves = [
            (Action.TURN_LEFT, x, y, zz, (k + 1) % n_head, _TURN_COST),
            (Action.TURN_RIGHT, x, y, zz, (k - 1) % n_head, _TURN_COST),
        ]
        dx, dy = dirs[k]
        nx, ny = x + dx, y + dy
        mz = surfaces.surface_at(x + dx / 2, y + dy / 2, zz)  # as the env: both from zz
        nz = surfaces.surface_at(nx, ny, zz)
        if None not in (mz, nz) and free(nx, ny, nz) and free(x + dx / 2, y + dy / 2, mz):
            cost = step if nz == zz else math.hypot(step, nz - zz)
            moves.append((Action.MOVE_FORWARD, nx, ny, nz, k, cost))
        for action, mx, my, mzz, mk, cost in moves:
            mkey = (level(mzz), *cell(mx, my), mk)
            ng = g + cost
            if ng + 1e-12 < best_g.get(mkey, math.inf):
                hm = heuristic(mx, my, mzz)
                if not math.isfinite(hm):
                    continue
                best_g[mkey] = ng
                parent[mkey] = key
                pose_of[mkey] = (mx, my, mzz, mk, action)
                counter += 1
                heapq.heappush(
                    frontier, (ng + heuristic_weight * hm, counter, ng, (mx, my, mzz, mk))
                )
    return []


def _unwind(
    key: tuple, parent: dict, pose_of: dict, h0: float, turn: float
) -> list[tuple[Action, tuple[float, float, float], float]]:
    out = []
    while parent[key] is not None:
        x, y, z, k, action = pose_of[key]
        out.append((action, (x, y, z), h0 + k * turn))
        key = parent[key]
    return out[::-1]
