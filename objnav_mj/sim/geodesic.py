"""Geodesic distance fields on the navigable grid with scikit-fmm's fast marching.

One storey: `distance_field` on its grid. Several storeys (`StoreyGeodesics`): fields have
shape (storeys, rows, cols). Each storey's grid includes the stairs that reach it; on stair
cells fast marching runs at the stair's speed (horizontal / 3-D length), so times are 3-D
metres walked. Storeys are joined at portal cells: a row of cells, 0.1 m apart, across the
middle tread of each stair, which every path between the two storeys crosses. For each
portal cell the field from it within each storey is computed once per scene; a field from
any sources is then, per storey, the minimum of its own fast marching and, over the portal
cells p, (value at p) + (field from p), relaxed twice (there and back). The error is at most
the portal spacing (a path crosses the middle tread within 0.05 m of a portal cell).
"""

from __future__ import annotations

import math

import numpy as np
import skfmm
from scipy import ndimage

from objnav_mj.constants import MAX_STEP_UP
from objnav_mj.sim.grid import NavigableGrid


def distance_field(grid: NavigableGrid, sources_xy: np.ndarray) -> np.ndarray:
    """Geodesic metres from every cell to the nearest source (inf where unreachable).

    Sources are world x, y positions; those off the navigable grid are ignored. Source cells
    get 0; fast marching measures to the zero level set half a cell away, so half a cell is
    added back elsewhere.
    """
    field = np.full(grid.shape, np.inf)
    sources_xy = np.asarray(sources_xy, dtype=np.float64).reshape(-1, 2)
    cells = grid.world_to_cell(sources_xy)
    ok = grid.in_bounds(cells)
    cells = cells[ok]
    cells = cells[grid.navigable[cells[:, 0], cells[:, 1]]]
    if len(cells) == 0:
        return field
    phi = np.ones(grid.shape)
    phi[cells[:, 0], cells[:, 1]] = -1.0
    if phi.min() > 0 or (phi[grid.navigable] < 0).all():
        field[cells[:, 0], cells[:, 1]] = 0.0
        return field
    masked = np.ma.MaskedArray(phi, mask=~grid.navigable)
    dist = skfmm.distance(masked, dx=grid.cell_size)
    values = np.ma.filled(dist, np.inf).astype(np.float64)
    values = np.where(values > 0, values + grid.cell_size / 2.0, 0.0)
    # cells that fast marching could not reach keep their initial phi; find them by labels
    labels, _ = ndimage.label(grid.navigable, structure=np.ones((3, 3)))
    reached = np.unique(labels[cells[:, 0], cells[:, 1]])
    reachable = np.isin(labels, reached[reached > 0])
    field[reachable] = values[reachable]
    return field


class FieldLookup:
    """Reads a distance field at continuous positions, snapping to the nearest navigable cell."""

    def __init__(self, grid: NavigableGrid) -> None:
        self.grid = grid
        _, idx = ndimage.distance_transform_edt(~grid.navigable, return_indices=True)
        self._nearest = idx  # (2, rows, cols): nearest navigable cell of every cell

    def nearest_cell(self, xy: np.ndarray) -> np.ndarray:
        """The navigable cell nearest to world position xy (clamped into the grid)."""
        cell = self.grid.world_to_cell(xy)
        rows, cols = self.grid.shape
        r = int(np.clip(cell[0], 0, rows - 1))
        c = int(np.clip(cell[1], 0, cols - 1))
        return np.array([self._nearest[0, r, c], self._nearest[1, r, c]])

    def value(self, field: np.ndarray, xy: np.ndarray) -> float:
        """Field value at xy: the nearest navigable cell's value plus the offset to its centre."""
        xy = np.asarray(xy, dtype=np.float64)[:2]
        cell = self.nearest_cell(xy)
        base = float(field[cell[0], cell[1]])
        if not np.isfinite(base):
            return float("inf")
        cell_xy = self.grid.cell_to_world(cell)
        inside = bool(self.grid.navigable[cell[0], cell[1]]) and np.array_equal(
            cell, self.grid.world_to_cell(xy)
        )
        return base if inside else base + float(np.linalg.norm(cell_xy - xy))


def cell_field(grid: NavigableGrid, cells: np.ndarray, speed: np.ndarray | None) -> np.ndarray:
    """Travel metres from source cells over the grid (speed None: distance, as above)."""
    field = np.full(grid.shape, np.inf)
    cells = np.asarray(cells, dtype=np.int64).reshape(-1, 2)
    if len(cells) == 0:
        return field
    cells = cells[grid.navigable[cells[:, 0], cells[:, 1]]]
    if len(cells) == 0:
        return field
    phi = np.ones(grid.shape)
    phi[cells[:, 0], cells[:, 1]] = -1.0
    if (phi[grid.navigable] < 0).all():
        field[cells[:, 0], cells[:, 1]] = 0.0
        return field
    masked = np.ma.MaskedArray(phi, mask=~grid.navigable)
    if speed is None:
        dist = skfmm.distance(masked, dx=grid.cell_size)
    else:
        dist = skfmm.travel_time(masked, speed, dx=grid.cell_size)
    values = np.ma.filled(dist, np.inf).astype(np.float64)
    values = np.where(values > 0, values + grid.cell_size / 2.0, 0.0)
    labels, _ = ndimage.label(grid.navigable, structure=np.ones((3, 3)))
    reached = np.unique(labels[cells[:, 0], cells[:, 1]])
    reachable = np.isin(labels, reached[reached > 0])
    field[reachable] = values[reachable]
    return field


class StoreyGeodesics:
    """Fields over several storeys' grids joined through the stairs' portal cells."""

    def __init__(
        self,
        grids: list[NavigableGrid],
        stair_masks: dict[int, np.ndarray],
        stair_speed: dict[int, float],
        stair_storeys: dict[int, tuple[int, int]],
        portal_tops: dict[int, tuple[np.ndarray, float]],
    ) -> None:
        self.grids = grids
        self.lookups = [FieldLookup(g) for g in grids]
        # (row, col, z) -> storeys standing there; z takes few values (surface tops), and the
        # oracle's and sampler's searches ask the same cell again and again
        self._here: dict[tuple[int, int, float], tuple[int, ...]] = {}
        self.speed = []
        for g in grids:
            sp = np.ones(g.shape)
            for n, mask in stair_masks.items():
                sp[mask] = stair_speed[n]
            self.speed.append(sp)
        self.stair_storeys = stair_storeys
        self.shared = {
            n: stair_masks[n] & grids[b].navigable & grids[t].navigable
            for n, (b, t) in stair_storeys.items()
        }
        self.portals = {
            n: portal_cells(grids[b], grids[t], *portal_tops[n])
            for n, (b, t) in stair_storeys.items()
        }
        self._portal_fields: dict[tuple[int, int], np.ndarray] = {}

    def portal_fields(self, storey: int, stair: int) -> np.ndarray:
        """(portals, rows, cols): the field from each portal cell of a stair within a storey."""
        key = (storey, stair)
        if key not in self._portal_fields:
            g, sp = self.grids[storey], self.speed[storey]
            cells = self.portals[stair]
            stack = [cell_field(g, cells[i : i + 1], sp) for i in range(len(cells))]
            self._portal_fields[key] = np.stack(stack) if stack else np.zeros((0, *g.shape))
        return self._portal_fields[key]

    def field(self, sources: list[np.ndarray]) -> np.ndarray:
        """(storeys, rows, cols) field from source cells given per storey."""
        out = np.stack(
            [
                cell_field(g, src, sp)
                for g, src, sp in zip(self.grids, sources, self.speed, strict=True)
            ]
        )
        for _ in range(2):
            for n, (b, t) in self.stair_storeys.items():
                cells = self.portals[n]
                if len(cells) == 0:
                    continue
                at = np.minimum(out[b][cells[:, 0], cells[:, 1]], out[t][cells[:, 0], cells[:, 1]])
                if not np.isfinite(at).any():
                    continue
                for k in (b, t):
                    via = (at[:, None, None] + self.portal_fields(k, n)).min(axis=0)
                    out[k] = np.minimum(out[k], via)
        for n, (b, t) in self.stair_storeys.items():  # a stair cell has one value
            shared = self.shared[n]
            low = np.minimum(out[b][shared], out[t][shared])
            out[b][shared] = low
            out[t][shared] = low
        return out

    def storeys_at(self, xy: np.ndarray, z: float) -> list[int]:
        """Storey grids an agent at xy with feet at z may stand in, best first: those whose
        cell under xy is navigable at about that height, else those whose nearest navigable
        cell is within a step of z, else the storey with the nearest floor height."""
        tol = MAX_STEP_UP + 0.05
        g0 = self.grids[0]
        # scalar cell arithmetic (the oracle calls this per search node); same as world_to_cell
        r = math.floor((float(xy[1]) - g0.origin[1]) / g0.cell_size)
        c = math.floor((float(xy[0]) - g0.origin[0]) / g0.cell_size)
        rows, cols = g0.shape
        if 0 <= r < rows and 0 <= c < cols:
            key = (r, c, float(z))
            found = self._here.get(key)
            if found is None:
                here = []
                for k, g in enumerate(self.grids):
                    dz = abs(float(g.height[r, c]) - z)
                    if dz <= tol and g.navigable[r, c]:
                        here.append((dz, k))
                found = self._here[key] = tuple(k for _, k in sorted(here))
            if found:
                return list(found)
        near = []
        for k, lookup in enumerate(self.lookups):
            nc = lookup.nearest_cell(xy)
            dz = abs(float(self.grids[k].height[nc[0], nc[1]]) - z)
            if dz <= tol:
                near.append((dz, k))
        if not near:
            near = [min((abs(g.floor_z - z), k) for k, g in enumerate(self.grids))]
        return [k for _, k in sorted(near)]

    def value(self, field: np.ndarray, xy: np.ndarray, z: float) -> float:
        """Field value at (x, y) for an agent whose feet are at height z."""
        xy = np.asarray(xy, dtype=np.float64)[:2]
        return min(self.lookups[k].value(field[k], xy) for k in self.storeys_at(xy, z))


def portal_cells(
    bottom: NavigableGrid, top: NavigableGrid, tread_mask: np.ndarray, tread_top: float
) -> np.ndarray:
    """Cells 0.1 m apart along the lower edge of a stair's middle tread, navigable in both
    storeys' grids (every path between the storeys crosses that edge)."""
    both = bottom.navigable & top.navigable
    on = tread_mask & both & (np.abs(bottom.height - tread_top) < 1e-3)
    lower = np.zeros_like(on)
    for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        nb_nav = np.roll(both, (dr, dc), axis=(0, 1))
        nb_h = np.roll(bottom.height, (dr, dc), axis=(0, 1))
        lower |= on & nb_nav & (nb_h < tread_top - 1e-3)
    cells = np.argwhere(lower if lower.any() else on)
    return cells[::2]
