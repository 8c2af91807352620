"""Geodesic distance fields on the navigable grid with scikit-fmm's fast marching."""

from __future__ import annotations

import numpy as np
import skfmm
from scipy import ndimage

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
