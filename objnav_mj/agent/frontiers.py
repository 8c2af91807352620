"""Geometric frontiers: navigable explored cells next to unknown cells, grouped and filtered."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass
class Frontier:
    """One connected frontier on the planning grid; waypoint is a reachable cell of it."""

    rows: np.ndarray
    cols: np.ndarray
    waypoint: tuple[int, int] | None = None
    xy: tuple[float, float] | None = None
    distance: float = float("inf")
    value: float = 0.5
    stairs: bool = False  # a flight to an unvisited storey (waypoint: its far end)

    @property
    def size(self) -> int:
        """Number of grid cells in the frontier."""
        return int(self.rows.size)


def frontier_mask(navigable: np.ndarray, unknown: np.ndarray) -> np.ndarray:
    """uint8 mask of navigable cells with an unknown cell among their 8 neighbours."""
    near_unknown = cv2.dilate(unknown.astype(np.uint8), np.ones((3, 3), np.uint8))
    return (navigable & (near_unknown > 0)).astype(np.uint8)


def group_frontiers(mask: np.ndarray, min_cells: int) -> list[Frontier]:
    """8-connected groups of frontier cells with at least `min_cells` cells."""
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    if n <= 1:
        return []
    out = []
    w = mask.shape[1]
    for part in cells_by_label(labels, labels > 0):
        if part.size < min_cells:
            continue
        out.append(Frontier(rows=part // w, cols=part % w))
    return out


def cells_by_label(labels: np.ndarray, cells: np.ndarray) -> list[np.ndarray]:
    """Flat indices of the `cells` (a bool mask) grouped by their label, groups in label order,
    row-major within a group: one sort instead of a pass over the grid per label."""
    flat = np.flatnonzero(cells.ravel())
    lab = labels.ravel()[flat]
    order = np.argsort(lab, kind="stable")
    flat, lab = flat[order], lab[order]
    return np.split(flat, np.flatnonzero(np.diff(lab)) + 1)


def choose_waypoint(f: Frontier, reachable: np.ndarray) -> tuple[int, int] | None:
    """The reachable frontier cell nearest the frontier's centroid (its 'midpoint')."""
    ok = reachable[f.rows, f.cols]
    if not ok.any():
        return None
    rows, cols = f.rows[ok], f.cols[ok]
    cr, cc = f.rows.mean(), f.cols.mean()
    i = int(np.argmin((rows - cr) ** 2 + (cols - cc) ** 2))
    return int(rows[i]), int(cols[i])
