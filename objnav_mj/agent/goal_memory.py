"""Goal memory: the one candidate target object, its votes, leads and the places given up on.

The detector is noisy (misses, confusions, false positives), so a single frame decides
nothing: the memory keeps the candidate's latest points, counts frames that match it (votes
for) and frames where another category lies on its points (votes against), remembers a first
unconfirmed sighting as a lead worth a closer look, and blacklists places that turned out not
to be the target. See docs/agent.md, Policy.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.detector import DetectionInfo
from objnav_mj.agent.geometry import camera_points, to_agent_frame
from objnav_mj.agent.selection import is_blacklisted
from objnav_mj.types import CameraIntrinsics

XY = tuple[float, float]


def object_points(
    mask: np.ndarray,
    depth: np.ndarray,
    intr: CameraIntrinsics,
    gps: np.ndarray,
    heading: float,
    config: AgentConfig,
) -> tuple[np.ndarray, bool]:
    """Agent-frame xy (N, 2) of a mask's pixels with depth (their largest depth-continuous part:
    `largest_depth_part`), and whether the object is nearer than min_depth (no valid depth but
    covering `near_object_min_mask_fraction` of the image: one point `near_object_distance_m`
    along the mask's central ray)."""
    s = config.mapping.depth_stride
    fwd, left, _, valid = camera_points(depth, intr, s)
    sub = mask[s // 2 :: s, s // 2 :: s]
    m = sub & valid
    if m.sum() < 2:  # a small mask: use every pixel
        fwd, left, _, valid = camera_points(depth, intr, 1)
        sub = mask
        m = sub & valid
    if not m.any():
        # no valid depth: beyond max_depth (small in the image) or nearer than min_depth
        # (then it fills a good part of the view)
        if sub.mean() < config.goal.near_object_min_mask_fraction:
            return np.zeros((0, 2)), False
        cols = np.flatnonzero(sub.any(axis=0))
        u = float(cols.mean()) * (depth.shape[1] / sub.shape[1])
        lat = -(u - intr.cx) / intr.fx
        d = config.goal.near_object_distance_m
        x, y = to_agent_frame(np.array([d]), np.array([d * lat]), gps, heading)
        return np.stack([x, y], axis=1), True
    x, y = to_agent_frame(fwd[m], left[m], gps, heading)
    pts = np.stack([x, y], axis=1)[largest_depth_part(np.hypot(fwd[m], left[m]), config)]
    if len(pts) > config.goal.object_max_points:
        pts = pts[:: int(math.ceil(len(pts) / config.goal.object_max_points))]
    return pts, False


def largest_depth_part(distance: np.ndarray, config: AgentConfig) -> np.ndarray:
    """Indices of the biggest group of points whose sorted distances have no jump wider than
    `object_depth_gap_m`: an object's visible surface is continuous in depth, so a group apart
    from it (a wall or door frame a learned mask spilled onto, a metre nearer) is something
    else. Its near end would otherwise be taken for the object's near surface, and
    the agent would stop a metre short. All points when the gap is 0."""
    gap = config.goal.object_depth_gap_m
    if gap <= 0 or distance.size < 2:
        return np.arange(distance.size)
    order = np.argsort(distance, kind="stable")
    parts = np.split(order, np.flatnonzero(np.diff(distance[order]) > gap) + 1)
    return np.sort(max(parts, key=len))


def median_height(
    mask: np.ndarray, depth: np.ndarray, intr: CameraIntrinsics, eye_height: float, stride: int
) -> float | None:
    """Median height (m above the current storey's floor) of a mask's strided pixels with
    depth, for a camera `eye_height` above that floor; None when no pixel has depth."""
    _, _, up, valid = camera_points(depth, intr, stride)
    m = mask[stride // 2 :: stride, stride // 2 :: stride] & valid
    if not m.any():
        return None
    return float(np.median(up[m])) + eye_height


def on_other_storey(height: float | None, config: AgentConfig) -> bool:
    """Whether an object this high above the storey's floor stands on another storey: below
    the floor (seen down a stairwell, or from the stairs above it) or up at the ceiling (the
    floor above, seen from the stairs)."""
    if height is None:
        return False
    margin = config.storeys.goal_other_storey_margin_m
    return height < -margin or height > config.storeys.storey_height_m - margin


def min_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Smallest distance between two point sets (N, 2) and (M, 2)."""
    return float(cKDTree(b).query(a, k=1)[0].min())


class GoalMemory:
    """The candidate target object of one episode and what the agent knows about it."""

    def __init__(self, config: AgentConfig, target: str) -> None:
        self.config = config
        self.target = target
        self.points: np.ndarray | None = None  # latest matched frame's points (N, 2)
        self.xy: XY | None = None  # the near surface seen from the current pose
        self.near = False  # nearer than min_depth in this frame
        self.in_view = False  # matched in this frame
        self.streak = 0  # consecutive matched frames
        self.confirm = 0  # matched frames, reset after `goal_forget_after_missed` misses
        self.votes_for = 0
        self.votes_against = 0
        self.vlm_agree = False
        self.missing = 0  # frames since the last match
        self.blacklist: list[XY] = []
        self.lead_xy: XY | None = None
        self.lead_until = 0

    # ------------------------------------------------------------------ per frame
    def observe(
        self,
        dets: list[DetectionInfo],
        depth: np.ndarray,
        intr: CameraIntrinsics,
        gps: np.ndarray,
        heading: float,
        step: int,
        approaching: bool,
        vlm_found: bool | None,
        eye_height: float | None = None,
    ) -> bool:
        """Match this frame's detections against the candidate; True when a new lead was
        opened (the explorer should re-plan). While `approaching`, only the candidate itself
        is matched (another instance is ignored). `eye_height`: the camera's height above the
        current storey's floor when storeys are known (a 3-D GPS); a target seen on another
        storey is then skipped: its points would land on this storey's map, where the agent
        would walk to them and stop on the stairs, a storey away."""
        cfg = self.config
        thr = cfg.detector.confidence_threshold
        best = None
        self.near = False
        for d in sorted(
            (d for d in dets if d.category == self.target and d.confidence >= thr),
            key=lambda d: -d.pixel_area,
        ):
            if eye_height is not None and on_other_storey(
                median_height(d.detection.mask, depth, intr, eye_height, cfg.mapping.depth_stride),
                cfg,
            ):
                continue
            pts, near = object_points(d.detection.mask, depth, intr, gps, heading, cfg)
            if len(pts) == 0:
                continue
            anchor = pts[np.argmin(np.hypot(pts[:, 0] - gps[0], pts[:, 1] - gps[1]))]
            if self.is_blacklisted(tuple(anchor)):
                continue
            same = (
                self.points is not None and min_distance(pts, self.points) < cfg.goal.same_object_m
            )
            if approaching and not same:
                continue  # another instance while approaching this one
            best = (pts, same, near)
            break
        self.in_view = best is not None
        if approaching and self.points is not None:
            self._count_contradictions(dets, depth, intr, gps, heading, thr)
        if best is None:
            self.missing += 1
            self.streak = 0
            if (
                not approaching
                and self.missing >= cfg.goal.goal_forget_after_missed
                and not self.lead_alive(step)
            ):
                self.confirm = 0
                self.vlm_agree = False
            return False
        pts, same, near = best
        self.missing = 0
        self.near = near
        # the latest matched frame's points replace the old ones: one confused frame cannot
        # leave a neighbouring object's points in the memory for good
        self.points = pts
        new_lead = False
        if same:
            self.confirm += 1
            self.streak += 1
            self.votes_for += 1
        else:
            self.confirm = 1
            self.streak = 1
            if cfg.goal.investigate_leads and not approaching:
                # a first sighting: worth a closer look (misses fall with distance)
                self.lead_xy = (float(np.median(pts[:, 0])), float(np.median(pts[:, 1])))
                self.lead_until = step + cfg.goal.lead_timeout_steps
                new_lead = True
            self.vlm_agree = False
            self.votes_for, self.votes_against = 1, 0
        if vlm_found:
            self.vlm_agree = True
        self.refresh_xy(gps)
        return new_lead

    def _count_contradictions(
        self,
        dets: list[DetectionInfo],
        depth: np.ndarray,
        intr: CameraIntrinsics,
        gps: np.ndarray,
        heading: float,
        thr: float,
    ) -> None:
        """A detection of another category on the same points says 'this is not the target'."""
        cfg = self.config
        tree = cKDTree(self.points)
        for d in dets:
            if d.category == self.target or d.confidence < thr:
                continue
            pts, _ = object_points(d.detection.mask, depth, intr, gps, heading, cfg)
            if len(pts) == 0:
                continue
            dist, _ = tree.query(pts, distance_upper_bound=cfg.goal.contradiction_match_m)
            if np.mean(np.isfinite(dist)) > cfg.goal.contradiction_min_fraction:
                self.votes_against += 1

    def refresh_xy(self, gps: np.ndarray) -> None:
        """Recompute the candidate's near surface as seen from `gps`."""
        if self.points is None or len(self.points) == 0:
            self.xy = None
            return
        # a low quantile of distance: the near surface, minus edge outliers
        d = np.hypot(self.points[:, 0] - gps[0], self.points[:, 1] - gps[1])
        k = int(np.argsort(d)[int(self.config.goal.goal_near_surface_quantile * (len(d) - 1))])
        self.xy = (float(self.points[k, 0]), float(self.points[k, 1]))

    # ------------------------------------------------------------------ judgements
    def triggered(self, needs_vlm: bool) -> bool:
        """Enough matched frames (and, when `needs_vlm`, the VLM said found) to approach."""
        if self.xy is None or self.confirm < self.config.goal.goal_confirm_frames:
            return False
        return self.vlm_agree if needs_vlm else True

    @property
    def confirmed(self) -> bool:
        """Seen in enough consecutive frames, or matched often: in view means STOP."""
        cfg = self.config
        return (
            self.streak >= cfg.goal.goal_stop_confirm_frames
            or self.votes_for >= cfg.goal.goal_trusted_votes
        )

    @property
    def trusted(self) -> bool:
        """Matched often and contradicted less: STOP near it even when not in view now."""
        return (
            self.votes_for >= self.config.goal.goal_trusted_votes
            and self.votes_against < self.votes_for
        )

    @property
    def contradicted(self) -> bool:
        """Other categories seen on its points often enough, and more often than the target."""
        return (
            self.votes_against >= self.config.goal.goal_min_contradictions
            and self.votes_against > self.votes_for
        )

    def is_blacklisted(self, xy: XY) -> bool:
        """Whether a place was given up on (a failed candidate or lead)."""
        return is_blacklisted(xy, self.blacklist, self.config.goal.goal_blacklist_radius_m)

    # ------------------------------------------------------------------ changes
    def give_up(self) -> None:
        """Not the target after all: blacklist its place and forget it."""
        if self.points is not None and len(self.points):
            self.blacklist.append(tuple(np.median(self.points, axis=0)))
        self.xy = None
        self.points = None
        self.confirm = 0
        self.vlm_agree = False

    def forget(self) -> None:
        """A new storey: the candidate, the lead and the places given up on were elsewhere."""
        self.points = None
        self.xy = None
        self.near = self.in_view = False
        self.streak = self.confirm = self.votes_for = self.votes_against = 0
        self.vlm_agree = False
        self.blacklist.clear()
        self.lead_xy = None

    def lead_alive(self, step: int) -> bool:
        """A lead is open and has not timed out."""
        return self.lead_xy is not None and step < self.lead_until

    def lead_expired(self, step: int) -> bool:
        """The open lead timed out or its place has been given up on."""
        return step >= self.lead_until or self.is_blacklisted(self.lead_xy)

    def drop_lead(self, blacklist: bool) -> None:
        """Close the open lead; `blacklist` when it was looked at closely and not confirmed."""
        if blacklist and self.lead_xy is not None:
            self.blacklist.append(self.lead_xy)
        self.lead_xy = None
