"""Where the agent has seen each object category, per storey: the memory a frontier scorer reads.

The goal memory keeps the one candidate target; this keeps every category the detector reports,
one point per detection (its median depth along the mask's centroid ray), snapped to
`CELL_M` cells so a long episode stores a few hundred points, not thousands. What was seen
where says something about what is beyond a frontier: beds and toilets come in rooms apart
from sofas and TVs, chairs gather around tables.
"""

from __future__ import annotations

import math

import numpy as np

from objnav_mj.agent.detector import DetectionInfo
from objnav_mj.agent.geometry import to_agent_frame
from objnav_mj.types import CameraIntrinsics

CELL_M = 0.5
MAX_DISTANCE_M = 6.0  # farther sightings are placed too unreliably to keep


class Sightings:
    """Per storey and category, the set of cells where the category was seen."""

    def __init__(self, categories: tuple[str, ...]) -> None:
        self.categories = tuple(categories)
        self.index = {c: i for i, c in enumerate(self.categories)}
        self.cells: dict[int, list[set[tuple[int, int]]]] = {}
        self._arrays: dict[tuple[int, int], np.ndarray] = {}

    def add(
        self,
        storey: int,
        dets: list[DetectionInfo],
        intr: CameraIntrinsics,
        gps: np.ndarray,
        heading: float,
    ) -> None:
        """Remember this frame's detections of known categories on `storey`."""
        per = self.cells.setdefault(storey, [set() for _ in self.categories])
        for d in dets:
            k = self.index.get(d.category)
            if k is None or not math.isfinite(d.distance) or d.distance > MAX_DISTANCE_M:
                continue
            lat = -(d.column - intr.cx) / intr.fx
            x, y = to_agent_frame(
                np.array([d.distance]), np.array([d.distance * lat]), gps, heading
            )
            cell = (int(math.floor(float(x[0]) / CELL_M)), int(math.floor(float(y[0]) / CELL_M)))
            if cell not in per[k]:
                per[k].add(cell)
                self._arrays.pop((storey, k), None)

    def points(self, storey: int, k: int) -> np.ndarray:
        """(N, 2) agent-frame centres of category k's cells on `storey`."""
        key = (storey, k)
        if key not in self._arrays:
            cells = self.cells.get(storey, [set()] * len(self.categories))[k]
            arr = np.array(sorted(cells), np.float64).reshape(-1, 2)
            self._arrays[key] = (arr + 0.5) * CELL_M
        return self._arrays[key]

    def nearest(self, storey: int, xy: np.ndarray) -> np.ndarray:
        """(N, C) metres from each point to the nearest sighting of each category on
        `storey` (inf where the category was not seen there)."""
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        out = np.full((len(xy), len(self.categories)), np.inf)
        for k in range(len(self.categories)):
            pts = self.points(storey, k)
            if len(pts):
                out[:, k] = np.min(
                    np.hypot(*(xy[:, None, :] - pts[None, :, :]).transpose(2, 0, 1)), axis=1
                )
        return out

    def seen_anywhere(self) -> np.ndarray:
        """(C,) whether each category was seen on any storey."""
        out = np.zeros(len(self.categories), bool)
        for per in self.cells.values():
            out |= np.array([bool(s) for s in per])
        return out
