"""Flights of stairs seen from the side: a balustrade whose top edge climbs at a stair's slope.

From its open side a flight shows its balustrade, not its treads: the panel hides them (its
top is above the camera), so the per-column profile of `stairs.py`, which needs the treads
themselves, finds nothing, and the treads' blocks behind it are never seen. What the depth
image does show is the panel's top edge: a point with something much farther right above it
in the image. Top edges of furniture, doors and walls are level; the top of a balustrade rises
along a straight line at the flight's slope (a riser of at most 0.18 m per tread of at least
0.28 m: about 0.6). The map keeps the highest top-edge point per cell (`ObstacleMap.edge_top`);
each thin, straight group of them whose height grows linearly along it at such a slope is a
flight. Its foot is where the line comes down to the floor (to handrail height when only the
balustrade was seen: building codes put the handrail 0.86-1.0 m above the nosings), and the
flight itself lies on the far side of the line from where the agent saw it: the explorer marks
a strip there, from the foot up, as stairs up, so its flight frontier and flight walk take
over as for a flight seen from its foot (docs/storeys.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from objnav_mj.agent.config import SideFlightConfig
from objnav_mj.agent.frontiers import cells_by_label
from objnav_mj.agent.geometry import GridFrame


@dataclass(frozen=True)
class SideFlight:
    """A flight found from its side: its foot, the directions up it and towards its treads
    (away from where it was seen), and how far up it was seen."""

    foot_xy: tuple[float, float]  # agent-frame metres, on the line of the seen side
    uphill: float  # heading (radians, agent frame) up the flight
    across: float  # heading from the seen side towards the treads
    length_m: float  # from the foot to the highest point seen

    def before_foot(self, distance_m: float) -> tuple[float, float]:
        """The point `distance_m` downhill of the foot, in the middle of the strip's width."""
        u = np.array([math.cos(self.uphill), math.sin(self.uphill)])
        n = np.array([math.cos(self.across), math.sin(self.across)])
        p = np.asarray(self.foot_xy) - u * distance_m + n * 0.45
        return float(p[0]), float(p[1])

    def footprint(self, config: SideFlightConfig) -> np.ndarray:
        """(4, 2) corners of the strip to mark as stairs up: `side_flight_mark_from_m` to
        `side_flight_mark_width_m` farther across the flight, from its foot up to the highest
        point seen (at most `side_flight_mark_max_m`)."""
        u = np.array([math.cos(self.uphill), math.sin(self.uphill)])
        n = np.array([math.cos(self.across), math.sin(self.across)])
        foot = np.asarray(self.foot_xy)
        near = config.side_flight_mark_from_m
        far = near + config.side_flight_mark_width_m
        run = min(self.length_m, config.side_flight_mark_max_m)
        return np.array(
            [foot + n * near, foot + n * far, foot + n * far + u * run, foot + n * near + u * run]
        )


def top_edges(
    horizontal: np.ndarray, valid: np.ndarray, height: np.ndarray, config: SideFlightConfig
) -> np.ndarray:
    """Strided depth points that are the top edge of something: the point above them in the
    image is out of range or `side_flight_edge_gap_m` farther, and the point is
    `side_flight_min_height_m` to `side_flight_max_height_m` above the storey's floor."""
    cfg = config
    edge = np.zeros_like(valid)
    above_far = ~valid[:-1] | (horizontal[:-1] > horizontal[1:] + cfg.side_flight_edge_gap_m)
    edge[1:] = valid[1:] & above_far
    return (
        edge & (height >= cfg.side_flight_min_height_m) & (height <= cfg.side_flight_max_height_m)
    )


def find_side_flights(
    edge_top: np.ndarray,
    frame: GridFrame,
    window: tuple[int, int, int, int],
    observer_xy: tuple[float, float],
    config: SideFlightConfig,
) -> list[SideFlight]:
    """Flights whose balustrade top edges lie in `window` (r0, r1, c0, c1) of the map."""
    cfg = config
    r0, r1, c0, c1 = window
    sub = edge_top[r0:r1, c0:c1]
    seen = np.isfinite(sub)
    if int(seen.sum()) < cfg.side_flight_min_cells:
        return []
    # points sampled a few cells apart along the edge: join them into one group
    joined = cv2.dilate(seen.astype(np.uint8), np.ones((3, 3), np.uint8))
    _, labels = cv2.connectedComponents(joined, connectivity=8)
    width = seen.shape[1]
    out: list[SideFlight] = []
    for part in cells_by_label(labels, seen):
        if part.size < cfg.side_flight_min_cells:
            continue
        rows, cols = part // width, part % width
        x, y = frame.to_xy(rows + r0, cols + c0)
        flight = _fit_flight(np.stack([x, y], axis=1), sub[rows, cols], observer_xy, cfg)
        if flight is not None:
            out.append(flight)
    return out


def _fit_flight(
    xy: np.ndarray, z: np.ndarray, observer_xy: tuple[float, float], cfg: SideFlightConfig
) -> SideFlight | None:
    """The flight of one group of top-edge points, or None when they are not a flight.

    Seen from the side, a flight shows two climbing lines of top edges: the treads' corners
    (the sawtooth of the blocks' side) and, about a handrail's height above, the balustrade's
    top. Along the group's major axis, the lowest point of each `side_flight_bin_m` bin traces
    the lower one; a line fitted robustly to those minima must climb at a stair's slope with a
    small residual. Its foot is where that line comes down to the floor, or, when the group
    holds only the balustrade (nothing under handrail height), down to handrail height."""
    centre = xy.mean(axis=0)
    d = xy - centre
    evals, evecs = np.linalg.eigh(np.cov(d.T))
    along = evecs[:, 1]  # the major axis
    if math.sqrt(max(float(evals[0]), 0.0)) > cfg.side_flight_max_width_m:
        return None
    s = d @ along
    fit = _climbing_line(s, z, cfg)
    if fit is None:
        return None
    slope, intercept, s_low, z_low = fit
    if slope < 0:  # point `along` up the flight
        along, slope, s_low, s = -along, -slope, -s_low, -s
    base = 0.0 if z_low < cfg.side_flight_rail_height_m - 0.3 else cfg.side_flight_rail_height_m
    # the line's height at s is z_low + slope * (s - s_low): down to `base` at the foot
    s_foot = s_low - max(z_low - base, 0.0) / slope
    if s_low - s_foot > cfg.side_flight_max_extrapolation_m:
        return None  # the seen part is far up a flight: its foot is a guess
    # the treads are on the far side of the seen line from where it was seen; the foot is
    # placed on the group's near side (tread tops seen over it widen the group)
    normal = np.array([-along[1], along[0]])
    if float(np.dot(np.asarray(observer_xy) - centre, normal)) > 0:
        normal = -normal
    near = float(np.quantile(d @ normal, 0.1))
    foot = centre + along * s_foot + normal * near
    return SideFlight(
        foot_xy=(float(foot[0]), float(foot[1])),
        uphill=math.atan2(float(along[1]), float(along[0])),
        across=math.atan2(float(normal[1]), float(normal[0])),
        length_m=float(s.max() - s_foot),
    )


def _climbing_line(
    s: np.ndarray, z: np.ndarray, cfg: SideFlightConfig
) -> tuple[float, float, float, float] | None:
    """(slope, intercept, s and z of its lowest inlier bin) of the line through the per-bin
    minima of z along s, refitted twice without bins more than `side_flight_outlier_m` off;
    None unless it climbs at a stair's slope over `side_flight_min_length_m` with most bins
    on it."""
    b = np.floor((s - s.min()) / cfg.side_flight_bin_m).astype(np.int64)
    order = np.lexsort((z, b))
    first = np.ones(order.size, bool)
    first[1:] = b[order][1:] != b[order][:-1]
    bins_s = (b[order][first] + 0.5) * cfg.side_flight_bin_m + float(s.min())
    bins_z = z[order][first].astype(np.float64)
    if bins_s.size < 4:
        return None
    keep = np.ones(bins_s.size, bool)
    for _ in range(3):
        if int(keep.sum()) < 4:
            return None
        slope, intercept = np.polyfit(bins_s[keep], bins_z[keep], 1)
        keep = np.abs(bins_z - (slope * bins_s + intercept)) <= cfg.side_flight_outlier_m
    if int(keep.sum()) < 4 or keep.mean() < cfg.side_flight_min_inliers:
        return None
    res = bins_z[keep] - (slope * bins_s[keep] + intercept)
    span = float(bins_s[keep].max() - bins_s[keep].min())
    lo, hi = cfg.side_flight_slope
    if not lo <= abs(slope) <= hi or span < cfg.side_flight_min_length_m:
        return None
    if float(np.sqrt(np.mean(res**2))) > cfg.side_flight_max_residual_m:
        return None
    low = int(np.argmin(np.where(keep, slope * bins_s, np.inf)))  # the downhill end
    z_low = float(slope * bins_s[low] + intercept)
    return float(slope), float(intercept), float(bins_s[low]), z_low
