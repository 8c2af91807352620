"""Map frame and depth back-projection: the one place that converts metres <-> cells.

Agent frame = start frame (x forward at start, y left, heading CCW positive), as gps/compass.
Grid arrays are indexed [row, col] with col along +x and row along +y; cell (0, 0) has its
lower corner at `origin_xy`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from objnav_mj.types import CameraIntrinsics


@dataclass(frozen=True)
class GridFrame:
    """A square grid of `size` x `size` cells at `cells_per_metre`, lower corner `origin_xy`."""

    size: int
    cells_per_metre: float
    origin_xy: tuple[float, float]

    @classmethod
    def centred(cls, size_m: float, cells_per_metre: float) -> GridFrame:
        """A grid centred on the agent's start position."""
        size = int(math.ceil(size_m * cells_per_metre))
        half = size / (2.0 * cells_per_metre)
        return cls(size=size, cells_per_metre=cells_per_metre, origin_xy=(-half, -half))

    def to_cell(self, x: np.ndarray | float, y: np.ndarray | float) -> tuple:
        """Agent-frame metres -> (row, col) integer cell indices (not clipped)."""
        col = np.floor((np.asarray(x) - self.origin_xy[0]) * self.cells_per_metre).astype(np.int64)
        row = np.floor((np.asarray(y) - self.origin_xy[1]) * self.cells_per_metre).astype(np.int64)
        return row, col

    def to_xy(self, row: np.ndarray | float, col: np.ndarray | float) -> tuple:
        """(row, col) -> agent-frame metres of the cell centre."""
        x = self.origin_xy[0] + (np.asarray(col, dtype=np.float64) + 0.5) / self.cells_per_metre
        y = self.origin_xy[1] + (np.asarray(row, dtype=np.float64) + 0.5) / self.cells_per_metre
        return x, y

    def inside(self, row: np.ndarray, col: np.ndarray) -> np.ndarray:
        """Boolean mask of indices that fall on the grid."""
        return (row >= 0) & (row < self.size) & (col >= 0) & (col < self.size)


@lru_cache(maxsize=8)
def pixel_rays(intr: CameraIntrinsics, stride: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per strided pixel: left/forward and up/forward slopes, plus the pixel rows/cols sampled.

    Cached per intrinsics so back-projection is two multiplications per pixel.
    """
    us = np.arange(stride // 2, intr.width, stride, dtype=np.float64)
    vs = np.arange(stride // 2, intr.height, stride, dtype=np.float64)
    left = -(us - intr.cx) / intr.fx  # per column
    up = -(vs - intr.cy) / intr.fy  # per row
    return (
        left.astype(np.float32),
        up.astype(np.float32),
        np.stack(np.meshgrid(vs, us, indexing="ij")),
    )


def camera_points(
    depth: np.ndarray, intr: CameraIntrinsics, stride: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Strided planar depth -> camera-frame forward, left, up (metres) and the valid mask.

    Depth is planar (distance along the optical axis); 0.0 marks out-of-range pixels.
    Arrays have shape (rows, cols) of the strided image.
    """
    if depth.shape != (intr.height, intr.width):
        raise ValueError(
            f"depth shape {depth.shape} does not match intrinsics {intr.height}x{intr.width}"
        )
    left_slope, up_slope, _ = pixel_rays(intr, stride)
    o = stride // 2
    d = depth[o::stride, o::stride].astype(np.float32, copy=False)
    valid = d > 0.0
    fwd = d
    left = d * left_slope[None, :]
    up = d * up_slope[:, None]
    return fwd, left, up, valid


def to_agent_frame(
    fwd: np.ndarray, left: np.ndarray, gps: np.ndarray, heading: float
) -> tuple[np.ndarray, np.ndarray]:
    """Camera-frame horizontal coordinates -> agent(start)-frame x, y."""
    c, s = math.cos(heading), math.sin(heading)
    x = gps[0] + c * fwd - s * left
    y = gps[1] + s * fwd + c * left
    return x, y


def dominant_orientation(x: np.ndarray, y: np.ndarray, bin_m: float = 0.1) -> float | None:
    """The orientation (radians in [0, pi/2)) of a set of wall points: the rotation whose x and
    y projections pile up in the fewest bins (straight walls meet at right angles in the
    houses). None for fewer than 20 points. Cost: 37 histograms of the points."""
    if x.size < 20:
        return None

    def score(phi: float) -> float:
        c, s = math.cos(phi), math.sin(phi)
        total = 0.0
        for proj in (c * x + s * y, -s * x + c * y):
            counts = np.bincount(np.floor((proj - proj.min()) / bin_m).astype(np.int64))
            total += float((counts.astype(np.float64) ** 2).sum())
        return total

    coarse = np.radians(np.arange(0.0, 90.0, 3.0))
    best = float(coarse[int(np.argmax([score(p) for p in coarse]))])
    fine = best + np.radians(np.arange(-1.5, 1.51, 0.5))
    best = float(fine[int(np.argmax([score(p) for p in fine]))])
    return best % (math.pi / 2.0)


def cells_of(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """`np.nonzero` of a 2-D mask (rows, cols in row-major order): one flat scan and a
    division, about a third of the cost of the 2-D scan on a map window."""
    flat = np.flatnonzero(mask)
    rows = flat // mask.shape[1]
    return rows, flat - rows * mask.shape[1]
