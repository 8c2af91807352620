"""Obstacle map and explored area from depth, updated in a local window around the agent.

The grid is pre-allocated (`map_size_m`, centred on the start) so a step touches only the
window its depth image can reach: the per-step cost depends on the observation, not on the
map or on how much of it is explored. See docs/agent.md, Map.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.geometry import GridFrame, camera_points, pixel_rays, to_agent_frame
from objnav_mj.agent.side_flights import top_edges
from objnav_mj.agent.stairs import classify_steps, floor_drops, floor_holes
from objnav_mj.types import CameraIntrinsics


@dataclass
class FovPatch:
    """Cells seen this step: `mask` (bool) covers rows r0.. and cols c0.. of the grid."""

    r0: int
    c0: int
    mask: np.ndarray
    agent_xy: tuple[float, float]
    heading: float


def disk(radius_cells: int) -> np.ndarray:
    """A filled disk structuring element of the given radius (cells)."""
    r = max(int(radius_cells), 0)
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))


STAIRS_UP = 1
STAIRS_DOWN = 2


class ObstacleMap:
    """Obstacle, explored, inflated (non-navigable) and stairs layers of one storey's grid."""

    def __init__(self, config: AgentConfig) -> None:
        self.config = config
        self.frame = GridFrame.centred(config.mapping.map_size_m, config.mapping.cells_per_metre)
        n = self.frame.size
        self.obstacle = np.zeros((n, n), np.uint8)
        self.explored = np.zeros((n, n), np.uint8)
        self.inflated = np.zeros((n, n), np.uint8)
        self.stairs = np.zeros((n, n), np.uint8)  # STAIRS_UP / STAIRS_DOWN where seen
        self.has_stairs = False
        # highest balustrade-like top edge per cell (side_flights.py); made on first use
        self.edge_top: np.ndarray | None = None
        self.stair_close_cells = max(
            int(round(config.storeys.stair_close_m * config.mapping.cells_per_metre)), 1
        )
        self.inflate_cells = int(
            math.ceil(config.embodiment.agent_radius * config.mapping.cells_per_metre)
        )
        self._kernel = disk(self.inflate_cells)
        self.bounds = [n, -1, n, -1]  # rmin, rmax, cmin, cmax of touched cells

    # ------------------------------------------------------------------ update
    def update(
        self,
        depth: np.ndarray,
        intr: CameraIntrinsics,
        camera_height: float,
        gps: np.ndarray,
        heading: float,
        standing: float = 0.0,
        drops: bool = False,
    ) -> FovPatch:
        """Add one depth frame taken at (gps, heading); return the cells it saw.

        `standing`: how high the agent's feet are above this storey's floor (0 on the floor,
        a tread's height on stairs, negative on the stairs below it); heights are taken from
        the storey's floor, the obstacle band from the agent's feet. `drops`: look for the
        floor ending in a drop (stairs down) and keep the top edges a flight seen from the
        side shows (only with storeys known: a 3-D GPS).
        """
        cfg = self.config
        stride = cfg.mapping.depth_stride
        fwd, left, up, valid = camera_points(depth, intr, stride)
        height = up + camera_height + standing
        # the agent's body band, never below this storey's floor (on the stairs under it, the
        # floor ahead is where it is going, not an obstacle)
        lo = max(standing, 0.0) + cfg.mapping.obstacle_min_height
        hi = standing + cfg.mapping.obstacle_max_height
        band = valid & (height >= lo) & (height <= hi)
        left_slope, _, _ = pixel_rays(intr, stride)
        scale = np.sqrt(1.0 + left_slope.astype(np.float64) ** 2)
        horizontal = fwd * scale[None, :]  # horizontal distance of each point from the camera
        below = valid & (height < standing - cfg.mapping.obstacle_min_height)
        if cfg.storeys.stairs_from_depth and (bool(band.any()) or bool(below.any())):
            r, c = self.frame.to_cell(gps[0], gps[1])
            on_flight = self.has_stairs and bool(self.stairs[int(r), int(c)])
            steps = classify_steps(horizontal, height, valid, standing, cfg, on_flight)
            on_stairs = steps.up | steps.down
            if on_stairs.any():
                band &= ~on_stairs
                self._mark_stairs(fwd, left, gps, heading, steps.up, STAIRS_UP)
                self._mark_stairs(fwd, left, gps, heading, steps.down, STAIRS_DOWN)
        edges = None
        if (
            drops
            and cfg.storeys.stairs_from_depth
            and abs(standing) <= cfg.storeys.drop_floor_tol_m
        ):
            floor_height = height - standing  # heights from the floor the agent stands on
            edges = floor_drops(horizontal, floor_height, valid, cfg)
            if np.isfinite(edges).any():
                self._mark_drops(edges, left_slope, gps, heading, cfg.storeys.drop_mark_m)
            if cfg.storeys.floor_holes:
                # a crossing can lie anywhere over the hole, up to its far side: only its own
                # cell is stairs down (a strip past it could cover the stairwell's far rail)
                holes = floor_holes(horizontal, floor_height, valid, camera_height, cfg)
                if np.isfinite(holes).any():
                    self._mark_drops(holes, left_slope, gps, heading, 0.0)
                    edges = np.fmin(edges, holes)
            if not np.isfinite(edges).any():
                edges = None
        if drops and cfg.storeys.side_flights and abs(standing) <= cfg.storeys.drop_floor_tol_m:
            self._mark_top_edges(fwd, left, horizontal, valid, height, gps, heading)
        # obstacles
        x, y = to_agent_frame(fwd[band], left[band], gps, heading)
        rows, cols = self.frame.to_cell(x, y)
        keep = self.frame.inside(rows, cols)
        if self.has_stairs:
            # cells once seen as stairs stay walkable: a glance from the side sees treads as
            # blocks, not steps
            keep[keep] = self.stairs[rows[keep], cols[keep]] == 0
        kept = rows[keep], cols[keep]
        self.obstacle[kept] = 1
        self.explored[kept] = 1
        # free range per image column: up to the first obstacle-band point, with occlusion
        hrange = np.where(band, fwd, np.inf).min(axis=0) * scale
        col_range = np.where(np.isfinite(hrange), hrange, cfg.mapping.explore_range_m)
        col_range = np.minimum(col_range, cfg.mapping.explore_range_m)
        # a column with nothing valid, or whose lowest pixel is invalid, has something nearer
        # than min_depth in front of it (the floor is always in range at the bottom row)
        blind = ~valid.any(axis=0) | ~valid[-1, :]
        col_range = np.where(blind, 0.0, col_range)
        if edges is not None:  # past a drop edge is the stairwell, not free floor
            col_range = np.where(np.isfinite(edges), np.minimum(col_range, edges), col_range)
        az = heading + np.arctan(left_slope.astype(np.float64))
        ex = gps[0] + col_range * np.cos(az)
        ey = gps[1] + col_range * np.sin(az)
        # local window around the agent, big enough for every back-projected point
        reach = intr.max_depth / math.cos(min(intr.hfov / 2.0, 1.4)) + 0.2
        half = int(math.ceil(reach * self.frame.cells_per_metre)) + self.inflate_cells + 2
        ar, ac = self.frame.to_cell(gps[0], gps[1])
        ar, ac = int(ar), int(ac)
        r0, c0 = ar - half, ac - half
        r1, c1 = ar + half + 1, ac + half + 1
        r0c, c0c = max(r0, 0), max(c0, 0)
        r1c, c1c = min(r1, self.frame.size), min(c1, self.frame.size)
        fan = np.zeros((r1c - r0c, c1c - c0c), np.uint8)
        prow, pcol = self.frame.to_cell(
            np.concatenate([[gps[0]], ex]), np.concatenate([[gps[1]], ey])
        )
        poly = np.stack([pcol - c0c, prow - r0c], axis=1).astype(np.int32)
        cv2.fillPoly(fan, [poly], 1)
        self.explored[r0c:r1c, c0c:c1c] |= fan
        self._refresh_inflated(r0c, r1c, c0c, c1c)
        self._grow_bounds(r0c, r1c, c0c, c1c, fan, *kept)
        return FovPatch(
            r0=r0c,
            c0=c0c,
            mask=fan.astype(bool),
            agent_xy=(float(gps[0]), float(gps[1])),
            heading=float(heading),
        )

    def _mark_top_edges(
        self,
        fwd: np.ndarray,
        left: np.ndarray,
        horizontal: np.ndarray,
        valid: np.ndarray,
        height: np.ndarray,
        gps: np.ndarray,
        heading: float,
    ) -> None:
        """Keep the highest top-edge point per cell (a balustrade's climbing top)."""
        edge = top_edges(horizontal, valid, height, self.config.storeys.side_flight)
        if not edge.any():
            return
        x, y = to_agent_frame(fwd[edge], left[edge], gps, heading)
        rows, cols = self.frame.to_cell(x, y)
        keep = self.frame.inside(rows, cols)
        if not keep.any():
            return
        if self.edge_top is None:
            self.edge_top = np.full((self.frame.size, self.frame.size), np.nan, np.float32)
        np.fmax.at(self.edge_top, (rows[keep], cols[keep]), height[edge][keep].astype(np.float32))

    def _mark_drops(
        self,
        drops: np.ndarray,
        left_slope: np.ndarray,
        gps: np.ndarray,
        heading: float,
        depth_m: float,
    ) -> None:
        """A strip `depth_m` deep past each column's drop edge (0: its cell only): stairs
        down."""
        cfg = self.config
        cols = np.flatnonzero(np.isfinite(drops))
        az = heading + np.arctan(left_slope.astype(np.float64)[cols])
        t = np.arange(0.0, depth_m + 1e-9, 0.5 / cfg.mapping.cells_per_metre)
        dist = drops[cols][:, None] + t[None, :]
        x = gps[0] + dist * np.cos(az)[:, None]
        y = gps[1] + dist * np.sin(az)[:, None]
        self._mark_xy(x.ravel(), y.ravel(), STAIRS_DOWN)

    def _mark_stairs(
        self,
        fwd: np.ndarray,
        left: np.ndarray,
        gps: np.ndarray,
        heading: float,
        points: np.ndarray,
        kind: int,
    ) -> None:
        """Stair points: walkable and explored; an obstacle seen there earlier is cleared."""
        if not points.any():
            return
        x, y = to_agent_frame(fwd[points], left[points], gps, heading)
        self._mark_xy(x, y, kind)

    def _mark_xy(self, x: np.ndarray, y: np.ndarray, kind: int) -> None:
        """Stair cells at agent-frame points, closed over small gaps; explored, no obstacle."""
        rows, cols = self.frame.to_cell(x, y)
        keep = self.frame.inside(rows, cols)
        rows, cols = rows[keep], cols[keep]
        if rows.size == 0:
            return
        self.stairs[rows, cols] = kind
        # close the gaps between the sampled rows of treads (far treads are hit by few
        # points), so side glances at the flight cannot leave obstacles between them
        m = self.stair_close_cells
        n = self.frame.size
        r0, r1 = max(int(rows.min()) - m, 0), min(int(rows.max()) + m + 1, n)
        c0, c1 = max(int(cols.min()) - m, 0), min(int(cols.max()) + m + 1, n)
        sub = self.stairs[r0:r1, c0:c1]
        closed = cv2.morphologyEx((sub == kind).astype(np.uint8), cv2.MORPH_CLOSE, disk(m)) > 0
        self._set_stairs(r0, r1, c0, c1, (sub == kind) | (closed & (sub == 0)), kind)

    def _set_stairs(self, r0: int, r1: int, c0: int, c1: int, cells: np.ndarray, kind: int) -> None:
        """`cells` (a mask of the window [r0:r1, c0:c1]) become stairs of `kind`: walkable,
        explored, no obstacle."""
        self.has_stairs = True
        self.stairs[r0:r1, c0:c1][cells] = kind
        self.explored[r0:r1, c0:c1][cells] = 1
        self.obstacle[r0:r1, c0:c1][cells] = 0

    def mark_polygon_stairs(self, corners_xy: np.ndarray, kind: int) -> None:
        """Cells inside a polygon (agent-frame corners, (N, 2)) become stairs of `kind`:
        walkable, explored, no obstacle (a flight found from its side)."""
        rows, cols = self.frame.to_cell(corners_xy[:, 0], corners_xy[:, 1])
        n = self.frame.size
        r0, r1 = max(int(rows.min()), 0), min(int(rows.max()) + 1, n)
        c0, c1 = max(int(cols.min()), 0), min(int(cols.max()) + 1, n)
        if r1 <= r0 or c1 <= c0:
            return
        poly = np.zeros((r1 - r0, c1 - c0), np.uint8)
        pts = np.stack([cols - c0, rows - r0], axis=1).astype(np.int32)
        cv2.fillPoly(poly, [pts], 1)
        mask = poly > 0
        if not mask.any():
            return
        self._set_stairs(r0, r1, c0, c1, mask, kind)
        m = self.inflate_cells + 1
        self._refresh_inflated(max(r0 - m, 0), min(r1 + m, n), max(c0 - m, 0), min(c1 + m, n))
        self._grow_bounds(r0, r1, c0, c1, poly, rows[:0], cols[:0])

    def mark_blocked(self, gps: np.ndarray, heading: float, ahead_m: float) -> None:
        """A forward step was blocked: put a small obstacle just ahead of the agent."""
        cfg = self.config
        d = cfg.embodiment.agent_radius + 0.05
        xs, ys = [], []
        for lateral in np.linspace(-cfg.embodiment.agent_radius, cfg.embodiment.agent_radius, 5):
            xs.append(gps[0] + d * math.cos(heading) - lateral * math.sin(heading))
            ys.append(gps[1] + d * math.sin(heading) + lateral * math.cos(heading))
        rows, cols = self.frame.to_cell(np.array(xs), np.array(ys))
        keep = self.frame.inside(rows, cols)
        kept = rows[keep], cols[keep]
        self.obstacle[kept] = 1
        self.explored[kept] = 1
        if keep.any():
            m = self.inflate_cells + 2
            self._refresh_inflated(
                max(int(rows.min()) - m, 0),
                min(int(rows.max()) + m + 1, self.frame.size),
                max(int(cols.min()) - m, 0),
                min(int(cols.max()) + m + 1, self.frame.size),
            )

    def _refresh_inflated(self, r0: int, r1: int, c0: int, c1: int) -> None:
        """Recompute the inflated layer inside [r0:r1, c0:c1] (reads a margin around it)."""
        k = self.inflate_cells
        n = self.frame.size
        R0, C0 = max(r0 - k, 0), max(c0 - k, 0)
        R1, C1 = min(r1 + k, n), min(c1 + k, n)
        dil = cv2.dilate(self.obstacle[R0:R1, C0:C1], self._kernel)
        self.inflated[r0:r1, c0:c1] = dil[r0 - R0 : r1 - R0, c0 - C0 : c1 - C0]

    def _grow_bounds(
        self,
        r0: int,
        r1: int,
        c0: int,
        c1: int,
        fan: np.ndarray,
        rows: np.ndarray,
        cols: np.ndarray,
    ) -> None:
        """Widen `bounds` by the fan seen in the window [r0:r1, c0:c1] and the obstacle cells
        (rows, cols) marked this step."""
        nz_r = np.flatnonzero(fan.any(axis=1))
        nz_c = np.flatnonzero(fan.any(axis=0))
        b = self.bounds
        if nz_r.size:
            b[0] = min(b[0], r0 + int(nz_r[0]))
            b[1] = max(b[1], r0 + int(nz_r[-1]))
            b[2] = min(b[2], c0 + int(nz_c[0]))
            b[3] = max(b[3], c0 + int(nz_c[-1]))
        if rows.size:
            b[0] = min(b[0], int(rows.min()))
            b[1] = max(b[1], int(rows.max()))
            b[2] = min(b[2], int(cols.min()))
            b[3] = max(b[3], int(cols.max()))

    # ------------------------------------------------------------------ queries
    def navigable(self, r0: int, r1: int, c0: int, c1: int) -> np.ndarray:
        """Explored, not within agent_radius of an obstacle (bool), for a window."""
        return (self.explored[r0:r1, c0:c1] > 0) & (self.inflated[r0:r1, c0:c1] == 0)

    def is_free_floor(self, row: int, col: int) -> bool:
        """Explored, no obstacle and no stairs at a cell (floor the agent has seen)."""
        return bool(
            self.explored[row, col] and not self.obstacle[row, col] and not self.stairs[row, col]
        )

    def is_free_ahead(self, gps: np.ndarray, heading: float, distance: float) -> bool:
        """True when the cells swept by a straight move of `distance` are not inflated."""
        n = max(int(distance * self.frame.cells_per_metre) + 1, 2)
        t = np.linspace(0.05, distance, n)
        rows, cols = self.frame.to_cell(
            gps[0] + t * math.cos(heading), gps[1] + t * math.sin(heading)
        )
        keep = self.frame.inside(rows, cols)
        if not keep.all():
            return False
        return not bool(self.inflated[rows, cols].any() or self.obstacle[rows, cols].any())

    def semantic_grid(self, r0: int, r1: int, c0: int, c1: int) -> np.ndarray:
        """uint8 window: 0 unknown, 1 free (explored), 2 obstacle, 3 stairs
        (PerceptionContext.obstacle_map)."""
        n = self.frame.size
        out = np.zeros((r1 - r0, c1 - c0), np.uint8)
        R0, C0, R1, C1 = max(r0, 0), max(c0, 0), min(r1, n), min(c1, n)
        if R1 <= R0 or C1 <= C0:
            return out
        sub = self.explored[R0:R1, C0:C1].copy()
        np.putmask(sub, self.obstacle[R0:R1, C0:C1], 2)  # a boolean-index write costs 4x more
        if self.has_stairs:
            np.putmask(sub, self.stairs[R0:R1, C0:C1], 3)
        out[R0 - r0 : R1 - r0, C0 - c0 : C1 - c0] = sub
        return out

    def explored_bounds(self, margin: int = 4) -> tuple[int, int, int, int]:
        """(r0, r1, c0, c1) of everything touched so far, with a margin; whole map if none."""
        b = self.bounds
        n = self.frame.size
        if b[1] < 0:
            return 0, n, 0, n
        return (
            max(b[0] - margin, 0),
            min(b[1] + margin + 1, n),
            max(b[2] - margin, 0),
            min(b[3] + margin + 1, n),
        )
