"""Top-down navigable grid derived from the scene geometry; world <-> cell lives here only.

Cell (i, j) covers x in [x0 + j*c, x0 + (j+1)*c), y in [y0 + i*c, y0 + (i+1)*c): rows follow
+y, columns +x. A cell is navigable when it lies over a floor geom (objnav_mj/scenes/floors.py:
named `floor_*`, or a plane facing up, bounded by the house) and its centre is more
than `agent_radius + cell` from every obstacle cell. Obstacles are the footprints of collidable
geoms (not floor/ceiling/agent) whose z extent meets the agent's obstacle band
[obstacle_min_height, agent_height] above the floor. The extra cell of clearance makes the grid
conservative with respect to MuJoCo's exact collision test of the agent cylinder, so a
navigable cell centre is always a collision-free agent position. A morphological opening
(disk of radius 2 cells) then removes passages too thin for the discrete agent.

Scenes with storeys or stairs get one such grid per storey (`build_storey_grids`), all on the
same cells: storey k's grid stands on its own slabs and on every stair that reaches it, and
records the surface height of each cell (`height`). The obstacle band is then taken above
each cell's own height, walkable geoms of other storeys are obstacles like any other geom,
and a height jump above MAX_STEP_UP between neighbouring cells (a stair's side, a stairwell
edge) is an obstacle too. The stairs' cells are in both storeys' grids; geodesic.py joins them.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from scipy import ndimage
from shapely.geometry import box

from objnav_mj.constants import MAX_STEP_UP
from objnav_mj.mj import mujoco
from objnav_mj.scenes.floors import floor_geoms, is_plane, plane_height, plane_polygon
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.footprint import Footprint, geom_footprint
from objnav_mj.sim.surface import SurfaceMap

_SHIFT = 4  # sub-pixel bits for cv2 rasterisation
_PAD = 0.5  # metres of grid padding around the house bounds


@dataclass
class NavigableGrid:
    """Boolean navigable mask plus the world <-> cell mapping."""

    origin: tuple[float, float]
    cell_size: float
    navigable: np.ndarray  # bool (rows, cols)
    obstacle: np.ndarray  # bool (rows, cols): footprint of obstacle geoms in the band
    floor: np.ndarray  # bool (rows, cols): over a floor geom
    floor_z: float = 0.0
    storey: int = 0
    height: np.ndarray | None = None  # float (rows, cols) surface height; None: flat floor_z

    def height_at_cells(self, cells: np.ndarray) -> np.ndarray:
        """Surface height of in-bounds (row, col) cells (the storey's floor when flat)."""
        cells = np.asarray(cells)
        if self.height is None:
            return np.full(cells.shape[:-1], self.floor_z)
        return self.height[cells[..., 0], cells[..., 1]]

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, cols)."""
        return self.navigable.shape

    def world_to_cell(self, xy: np.ndarray) -> np.ndarray:
        """World x, y (..., 2) -> integer (row, col) (..., 2); may fall outside the grid."""
        xy = np.asarray(xy, dtype=np.float64)[..., :2]
        col = np.floor((xy[..., 0] - self.origin[0]) / self.cell_size)
        row = np.floor((xy[..., 1] - self.origin[1]) / self.cell_size)
        return np.stack([row, col], axis=-1).astype(np.int64)

    def cell_to_world(self, cells: np.ndarray) -> np.ndarray:
        """Integer (row, col) (..., 2) -> world x, y of the cell centres (..., 2)."""
        cells = np.asarray(cells, dtype=np.float64)
        x = self.origin[0] + (cells[..., 1] + 0.5) * self.cell_size
        y = self.origin[1] + (cells[..., 0] + 0.5) * self.cell_size
        return np.stack([x, y], axis=-1)

    def in_bounds(self, cells: np.ndarray) -> np.ndarray:
        """Whether (row, col) cells lie inside the grid."""
        cells = np.asarray(cells)
        rows, cols = self.shape
        return (
            (cells[..., 0] >= 0)
            & (cells[..., 0] < rows)
            & (cells[..., 1] >= 0)
            & (cells[..., 1] < cols)
        )

    def is_navigable(self, xy: np.ndarray) -> np.ndarray:
        """Navigability of world positions (False outside the grid)."""
        cells = self.world_to_cell(xy)
        ok = self.in_bounds(cells)
        out = np.zeros(ok.shape, dtype=bool)
        out[ok] = self.navigable[cells[ok][:, 0], cells[ok][:, 1]]
        return out

    def to_pixels(self, xy: np.ndarray) -> np.ndarray:
        """World x, y -> fixed-point cv2 pixel coordinates (x = col, y = row)."""
        xy = np.asarray(xy, dtype=np.float64)
        px = (xy[..., 0] - self.origin[0]) / self.cell_size - 0.5
        py = (xy[..., 1] - self.origin[1]) / self.cell_size - 0.5
        return np.round(np.stack([px, py], axis=-1) * (1 << _SHIFT)).astype(np.int32)

    def rasterise(self, footprints: list[Footprint]) -> np.ndarray:
        """Boolean mask of the cells whose centres the footprints cover."""
        img = np.zeros(self.shape, dtype=np.uint8)
        for fp in footprints:
            if fp.polygon is not None:
                cv2.fillConvexPoly(img, self.to_pixels(fp.polygon), 1, cv2.LINE_8, _SHIFT)
            else:
                c = self.to_pixels(np.array(fp.centre))
                r = int(round(fp.radius / self.cell_size * (1 << _SHIFT)))
                cv2.circle(img, (int(c[0]), int(c[1])), r, 1, -1, cv2.LINE_8, _SHIFT)
        return img.astype(bool)


def _geom_names(model: mujoco.MjModel) -> list[str]:
    return [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or "" for g in range(model.ngeom)]


def build_navigable_grid(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    config: SimConfig,
    bounds_min: tuple[float, float],
    bounds_max: tuple[float, float],
    floor_z: float = 0.0,
    exclude_geoms: set[int] | None = None,
) -> NavigableGrid:
    """Rasterise floor and obstacle footprints (geom poses from data, after mj_kinematics)."""
    c = config.grid_cell_size
    x0, y0 = bounds_min[0] - _PAD, bounds_min[1] - _PAD
    cols = int(np.ceil((bounds_max[0] + _PAD - x0) / c))
    rows = int(np.ceil((bounds_max[1] + _PAD - y0) / c))
    grid = NavigableGrid(
        (float(x0), float(y0)),
        c,
        np.zeros((rows, cols), bool),
        np.zeros((rows, cols), bool),
        np.zeros((rows, cols), bool),
        floor_z,
    )
    exclude = exclude_geoms or set()
    band_lo, band_hi = floor_z + config.obstacle_min_height, floor_z + config.agent_height
    floor_set = set(floor_geoms(model, data))
    house = box(bounds_min[0], bounds_min[1], bounds_max[0], bounds_max[1])
    floors, obstacles = [], []
    for g, name in enumerate(_geom_names(model)):
        if g in exclude:
            continue
        if g in floor_set and is_plane(model, g):  # a ground plane: bounded by the house
            poly = plane_polygon(model, data, g, house)
            if poly is not None:
                z = plane_height(data, g)
                floors.append(Footprint(z, z, polygon=poly))
            continue
        fp = geom_footprint(model, data, g)
        if fp is None:
            continue
        if g in floor_set:
            floors.append(fp)
        elif name.startswith("ceiling_"):
            continue
        elif (model.geom_contype[g] or model.geom_conaffinity[g]) and (
            fp.z_max > band_lo and fp.z_min < band_hi
        ):
            obstacles.append(fp)
    grid.floor = grid.rasterise(floors) if floors else np.ones((rows, cols), bool)
    grid.obstacle = grid.rasterise(obstacles)
    free = grid.floor & ~grid.obstacle
    clearance = ndimage.distance_transform_edt(free) * c
    navigable = clearance > config.agent_radius + c
    # drop slivers and pinch points narrower than ~5 cells: fast marching would route through
    # them, but an agent moving in 0.25 m steps cannot
    disk = np.hypot(*np.mgrid[-2:3, -2:3]) <= 2.0
    grid.navigable = ndimage.binary_opening(navigable, structure=disk)
    return grid


def _open_navigable(free: np.ndarray, config: SimConfig) -> np.ndarray:
    c = config.grid_cell_size
    clearance = ndimage.distance_transform_edt(free) * c
    navigable = clearance > config.agent_radius + c
    disk = np.hypot(*np.mgrid[-2:3, -2:3]) <= 2.0
    return ndimage.binary_opening(navigable, structure=disk)


def _cliffs(height: np.ndarray, floor: np.ndarray) -> np.ndarray:
    """Floor cells next to a floor cell more than MAX_STEP_UP higher or lower."""
    out = np.zeros(floor.shape, dtype=bool)
    for axis in (0, 1):
        a = [slice(None)] * 2
        b = [slice(None)] * 2
        a[axis], b[axis] = slice(None, -1), slice(1, None)
        both = floor[tuple(a)] & floor[tuple(b)]
        jump = both & (np.abs(height[tuple(a)] - height[tuple(b)]) > MAX_STEP_UP + 1e-6)
        out[tuple(a)] |= jump
        out[tuple(b)] |= jump
    return out


def build_storey_grids(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    config: SimConfig,
    bounds_min: tuple[float, float],
    bounds_max: tuple[float, float],
    surfaces: SurfaceMap,
    exclude_geoms: set[int] | None = None,
) -> list[NavigableGrid]:
    """One grid per storey on shared cells, each with its per-cell surface height."""
    c = config.grid_cell_size
    x0, y0 = bounds_min[0] - _PAD, bounds_min[1] - _PAD
    cols = int(np.ceil((bounds_max[0] + _PAD - x0) / c))
    rows = int(np.ceil((bounds_max[1] + _PAD - y0) / c))
    exclude = exclude_geoms or set()
    walk_geoms = {w.geom: w for w in surfaces.walkables}
    others = []  # (footprint, geom) of collidable non-walkable geoms
    for g, name in enumerate(_geom_names(model)):
        if g in exclude or g in walk_geoms or name.startswith(("ceiling_", "floor_")):
            continue
        if not (model.geom_contype[g] or model.geom_conaffinity[g]):
            continue
        fp = geom_footprint(model, data, g)
        if fp is not None:
            others.append(fp)
    grids = []
    for k, floor_z in enumerate(surfaces.storey_z):
        grid = NavigableGrid(
            (float(x0), float(y0)),
            c,
            np.zeros((rows, cols), bool),
            np.zeros((rows, cols), bool),
            np.zeros((rows, cols), bool),
            float(floor_z),
            storey=k,
        )
        stairs_here = {n for n, st in surfaces.stairs.items() if k in (st.bottom, st.top)}
        height = np.full((rows, cols), -np.inf)
        foreign = []
        for w in surfaces.walkables:
            mine = (w.kind == "floor" and w.index == k) or (
                w.kind == "stair" and w.index in stairs_here
            )
            fp = geom_footprint(model, data, w.geom)
            if mine:
                mask = grid.rasterise([fp])
                height[mask] = np.maximum(height[mask], w.top)
            else:
                foreign.append(fp)
        floor = np.isfinite(height)
        height = np.where(floor, height, floor_z)
        lo, hi = height + config.obstacle_min_height, height + config.agent_height
        obstacle = np.zeros((rows, cols), bool)
        for fp in others + foreign:
            mask = grid.rasterise([fp]) & floor
            obstacle |= mask & (fp.z_max > lo) & (fp.z_min < hi)
        grid.floor, grid.obstacle, grid.height = floor, obstacle, height
        free = floor & ~obstacle & ~_cliffs(height, floor)
        grid.navigable = _open_navigable(free, config)
        grids.append(grid)
    return grids
