"""Low-level control on the agent's own navigable map (replaces the paper's VER policy).

A fixed-size planning window around the agent is pooled to `plan_cell_m` cells; scikit-image's
MCP_Geometric (Dijkstra on the grid) gives geodesic distances from the agent to every cell and
a traceback path to the chosen waypoint, which `next_action` turns into discrete actions.
The window's size is fixed, so planning cost does not grow with the explored area.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from skimage.graph import MCP_Geometric

from objnav_mj.agent.config import PlannerConfig
from objnav_mj.agent.frontiers import Frontier, choose_waypoint, frontier_mask, group_frontiers
from objnav_mj.agent.mapping import ObstacleMap
from objnav_mj.constants import wrap_angle
from objnav_mj.types import Action


@dataclass
class PlanGrid:
    """One planning snapshot: pooled grids of a window and the distance field from the agent."""

    r0: int  # fine-grid row of the window's first row
    c0: int
    factor: int  # fine cells per planning cell
    cell_m: float
    origin_xy: tuple[float, float]  # agent-frame metres of the window's lower corner
    navigable: np.ndarray  # bool, planning cells
    unknown: np.ndarray  # bool
    dist: np.ndarray  # metres from the agent; inf where unreachable
    start: tuple[int, int]
    mcp: MCP_Geometric

    def to_cell(self, x: float, y: float) -> tuple[int, int]:
        """Agent-frame metres -> planning cell (row, col)."""
        return (
            int(math.floor((y - self.origin_xy[1]) / self.cell_m)),
            int(math.floor((x - self.origin_xy[0]) / self.cell_m)),
        )

    def to_cells(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Vectorised to_cell (not clipped)."""
        return (
            np.floor((np.asarray(y) - self.origin_xy[1]) / self.cell_m).astype(np.int64),
            np.floor((np.asarray(x) - self.origin_xy[0]) / self.cell_m).astype(np.int64),
        )

    def to_xy(self, rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Planning cells -> agent-frame metres of their centres."""
        x = self.origin_xy[0] + (np.asarray(cols, dtype=np.float64) + 0.5) * self.cell_m
        y = self.origin_xy[1] + (np.asarray(rows, dtype=np.float64) + 0.5) * self.cell_m
        return x, y

    def inside(self, r: int, c: int) -> bool:
        """Whether (r, c) is a cell of this window."""
        return 0 <= r < self.navigable.shape[0] and 0 <= c < self.navigable.shape[1]

    def path_to(self, cell: tuple[int, int]) -> np.ndarray:
        """(N, 2) agent-frame xy of the geodesic path from the agent to `cell` (inclusive)."""
        pts = np.asarray(self.mcp.traceback(cell), dtype=np.int64)
        x, y = self.to_xy(pts[:, 0], pts[:, 1])
        return np.stack([x, y], axis=1)


def build_plan_grid(omap: ObstacleMap, gps: np.ndarray, config: PlannerConfig) -> PlanGrid:
    """Pool the navigable map around the agent and run Dijkstra from the agent's cell."""
    frame = omap.frame
    f = max(int(round(config.plan_cell_m * frame.cells_per_metre)), 1)
    half = int(config.plan_window_m * frame.cells_per_metre / (2 * f)) * f
    ar, ac = frame.to_cell(gps[0], gps[1])
    ar, ac = int(ar), int(ac)
    n = frame.size
    r0 = min(max(ar - half, 0), max(n - 2 * half, 0))
    c0 = min(max(ac - half, 0), max(n - 2 * half, 0))
    size = min(2 * half, n) // f * f
    # crop to what has been seen (plus a margin): unknown cells are never navigable, so
    # this changes no result and keeps early steps cheap; the fixed window bounds the cost
    br0, br1, bc0, bc1 = omap.explored_bounds(margin=2 * f)
    r1, c1 = r0 + size, c0 + size
    r0 = r0 + max((br0 - r0) // f, 0) * f
    c0 = c0 + max((bc0 - c0) // f, 0) * f
    r1 = r1 - max((r1 - br1) // f, 0) * f
    c1 = c1 - max((c1 - bc1) // f, 0) * f
    nav_f = omap.navigable(r0, r1, c0, c1)
    unk_f = omap.explored[r0:r1, c0:c1] == 0
    nav = pooled_all(nav_f, f)
    unknown = pooled_any(unk_f, f)
    sr, sc = (ar - r0) // f, (ac - c0) // f
    # the agent's own cell and its neighbours are always usable (it stands there)
    nav[max(sr - 1, 0) : sr + 2, max(sc - 1, 0) : sc + 2] = True
    clearance = cv2.distanceTransform(nav.astype(np.uint8), cv2.DIST_L2, 3)
    cost = np.where(nav, 1.0 + 2.0 * np.clip(1.0 - clearance / 3.0, 0.0, 1.0), np.inf)
    mcp = MCP_Geometric(cost, fully_connected=True)
    cum, _ = mcp.find_costs([(sr, sc)])
    cell_m = f / frame.cells_per_metre
    dist = np.where(np.isfinite(cum), cum * cell_m, np.inf)
    ox = frame.origin_xy[0] + c0 / frame.cells_per_metre
    oy = frame.origin_xy[1] + r0 / frame.cells_per_metre
    return PlanGrid(
        r0=r0,
        c0=c0,
        factor=f,
        cell_m=cell_m,
        origin_xy=(ox, oy),
        navigable=nav,
        unknown=unknown,
        dist=dist,
        start=(sr, sc),
        mcp=mcp,
    )


def find_frontiers(
    grid: PlanGrid, min_cells_fine: int, stairs: np.ndarray | None = None
) -> list[Frontier]:
    """Frontiers of the window, each with a reachable waypoint and its geodesic distance.

    `stairs`: planning cells of stairs to a storey not visited yet; each connected flight is
    one more frontier whose waypoint is its farthest reachable cell (walking there climbs) and
    whose distance is that of its nearest cell.
    """
    mask = frontier_mask(grid.navigable, grid.unknown)
    min_cells = max(int(math.ceil(min_cells_fine / grid.factor)), 1)
    reachable = np.isfinite(grid.dist)
    out = []
    for f in group_frontiers(mask, min_cells):
        _place(grid, f, choose_waypoint(f, reachable), out)
    if stairs is not None:
        for f in group_frontiers((stairs & grid.navigable).astype(np.uint8), min_cells):
            f.stairs = True
            _place(grid, f, farthest_cell(f, grid.dist), out)
            if out and out[-1] is f:  # ranked by how far the flight is, not its far end
                f.distance = float(np.min(grid.dist[f.rows, f.cols]))
    return out


def _place(grid: PlanGrid, f: Frontier, wp: tuple[int, int] | None, out: list[Frontier]) -> None:
    """Give a frontier its waypoint, position and distance; keep it when reachable."""
    if wp is None:
        return
    f.waypoint = wp
    x, y = grid.to_xy(np.array(wp[0]), np.array(wp[1]))
    f.xy = (float(x), float(y))
    f.distance = float(grid.dist[wp])
    out.append(f)


def farthest_cell(f: Frontier, dist: np.ndarray) -> tuple[int, int] | None:
    """The frontier's reachable cell farthest from the agent (the top of a seen flight)."""
    d = dist[f.rows, f.cols]
    ok = np.isfinite(d)
    if not ok.any():
        return None
    i = int(np.argmax(np.where(ok, d, -np.inf)))
    return int(f.rows[i]), int(f.cols[i])


def _blocks(window: np.ndarray, factor: int) -> list[np.ndarray]:
    """The factor x factor strided views whose element (i, j) is a cell of block (i, j):
    pooling with them is a few whole-array operations instead of a reduction over two inner
    axes of a reshape, which numpy runs an order of magnitude slower."""
    return [window[i::factor, j::factor] for i in range(factor) for j in range(factor)]


def pooled_all(window: np.ndarray, factor: int) -> np.ndarray:
    """A fine boolean window (a planning window's cells) pooled: True where every cell is."""
    blocks = _blocks(window, factor)
    out = blocks[0].astype(bool)
    for b in blocks[1:]:
        np.logical_and(out, b, out=out)
    return out


def pooled_any(window: np.ndarray, factor: int) -> np.ndarray:
    """A fine boolean window (a planning window's cells) pooled: True where any cell is."""
    blocks = _blocks(window, factor)
    out = blocks[0].astype(bool)
    for b in blocks[1:]:
        np.logical_or(out, b, out=out)
    return out


def pooled_values(grid: PlanGrid, value: np.ndarray) -> np.ndarray:
    """The fine value map averaged onto the planning window's cells."""
    f = grid.factor
    mr, mc = grid.navigable.shape
    sub = value[grid.r0 : grid.r0 + mr * f, grid.c0 : grid.c0 + mc * f]
    if f == 2:  # the default 0.1 m cells: numpy's own summation order, bit for bit
        a, b, c, d = _blocks(sub, 2)
        return ((a + b) + (c + d)) / 4
    return sub.reshape(mr, f, mc, f).mean(axis=(1, 3))


def next_action(
    path: np.ndarray, gps: np.ndarray, heading: float, config: PlannerConfig
) -> tuple[Action, int]:
    """Pure pursuit on a path: turn towards the look-ahead point, else step forward.

    Returns the action and the index of the path point nearest the agent.
    """
    d = np.hypot(path[:, 0] - gps[0], path[:, 1] - gps[1])
    i = int(np.argmin(d))
    ahead = np.flatnonzero((np.arange(path.shape[0]) > i) & (d >= config.lookahead_m))
    j = int(ahead[0]) if ahead.size else path.shape[0] - 1
    tx, ty = path[j]
    if math.hypot(tx - gps[0], ty - gps[1]) < 1e-6:
        return Action.MOVE_FORWARD, i
    err = float(wrap_angle(math.atan2(ty - gps[1], tx - gps[0]) - heading))
    if abs(err) > math.radians(config.turn_threshold_deg):
        return (Action.TURN_LEFT if err > 0 else Action.TURN_RIGHT), i
    return Action.MOVE_FORWARD, i


def turn_towards(target_xy: tuple[float, float], gps: np.ndarray, heading: float) -> Action:
    """The turn that reduces the bearing error to a point."""
    err = float(wrap_angle(math.atan2(target_xy[1] - gps[1], target_xy[0] - gps[0]) - heading))
    return Action.TURN_LEFT if err > 0 else Action.TURN_RIGHT


def bearing_error(target_xy: tuple[float, float], gps: np.ndarray, heading: float) -> float:
    """Signed angle (radians) from the heading to the direction of a point."""
    return float(wrap_angle(math.atan2(target_xy[1] - gps[1], target_xy[0] - gps[0]) - heading))
