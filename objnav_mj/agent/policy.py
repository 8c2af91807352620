"""The navigation policy: initialisation, exploration (Algorithm 1), goal navigation, backup.

Modes: `init` (a 360 deg turn), `explore` (frontiers ranked by the VLM value map, or nearest
frontier, or a random walk, by variant), `goal` (to the detected object's 3D point, STOP
within `stop_radius_m` while it is in view) and `backup` (repeat the last successful action
for a few steps when stuck, paper Section 4). See docs/agent.md.
"""

from __future__ import annotations

import logging
import math
import time
from collections import deque
from typing import Any

import cv2
import numpy as np
from scipy.spatial import cKDTree

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.detector import DetectionInfo, Detector, describe
from objnav_mj.agent.geometry import camera_points, to_agent_frame
from objnav_mj.agent.mapping import FovPatch, ObstacleMap
from objnav_mj.agent.planner import (
    PlanGrid,
    bearing_error,
    build_plan_grid,
    find_frontiers,
    next_action,
    pooled_values,
    turn_towards,
)
from objnav_mj.agent.records import StepRecord
from objnav_mj.agent.selection import is_blacklisted, query_value_map, select_waypoint
from objnav_mj.agent.stuck import StuckDetector
from objnav_mj.agent.value_map import ValueMap
from objnav_mj.types import Action, CameraIntrinsics, Observation
from objnav_mj.vlm.base import PerceptionContext, RegionDetection

log = logging.getLogger(__name__)

TURNS = (Action.TURN_LEFT, Action.TURN_RIGHT)
CONTEXT_HALF_M = 8.0


class Agent:
    """One ObjectNav agent; `reset` per episode, then `act` per observation."""

    def __init__(self, config: AgentConfig, client: Any | None, detector: Detector) -> None:
        self.config = config
        self.client = client
        self.detector = detector
        self.step_records: list[StepRecord] = []
        self._ready = False

    # ------------------------------------------------------------------ episode
    def reset(
        self, objectgoal: str, intrinsics: CameraIntrinsics, camera_height: float, seed: int
    ) -> None:
        """Start an episode: empty maps, V0 = 0.5 / C0 = 0, empty action history."""
        cfg = self.config
        self.goal = str(objectgoal)
        self.intrinsics = intrinsics
        self.camera_height = float(camera_height)
        self.rng = np.random.default_rng(seed)
        self.map = ObstacleMap(cfg)
        self.values = ValueMap(cfg, self.map.frame)
        self.stuck = StuckDetector(cfg)
        self.history: deque[str] = deque(maxlen=max(cfg.action_history_len, 1))
        self.step_records = []
        if self.client is not None:
            self.client.reset()
        self.step = 0
        self.mode = "init"
        self.init_left = int(math.ceil(360.0 / cfg.turn_angle_deg))
        self.prev_action: Action | None = None
        self.prev_pose: tuple[np.ndarray, float] | None = None
        self.last_success: Action | None = None
        self.backup_queue: list[Action] = []
        self.path: np.ndarray | None = None
        self.waypoint: tuple[float, float] | None = None
        self.waypoint_value: float | None = None
        self.num_frontiers = 0
        self.since_plan = 0
        self.force_replan = True
        self.blacklist: list[tuple[float, float]] = []
        self.blacklist_cleared = False
        self.random_turns = 0
        self.random_dir = Action.TURN_LEFT
        self.patrol_xy: tuple[float, float] | None = None
        # goal memory
        self.goal_xy: tuple[float, float] | None = None
        self.lead_xy: tuple[float, float] | None = None
        self.lead_until = 0
        self.goal_pts: np.ndarray | None = None
        self.goal_near = False
        self.goal_streak = 0
        self.goal_votes_for = 0
        self.goal_votes_against = 0
        self.goal_confirm = 0
        self.goal_vlm_agree = False
        self.goal_missing = 0
        self.goal_steps = 0
        self.goal_near_miss = 0
        self.goal_blacklist: list[tuple[float, float]] = []
        self.goal_in_view = False
        self.compute_ms: list[float] = []  # wall clock, VLM call excluded
        self.cpu_ms: list[float] = []  # process CPU time, VLM call excluded
        self._ready = True

    # ------------------------------------------------------------------ step
    def act(self, obs: Observation) -> Action:
        """Map, detect, ask the VLM, decide; returns the next discrete action."""
        if not self._ready:
            raise RuntimeError("Agent.act called before Agent.reset")
        t0 = time.perf_counter()
        c0 = time.process_time()
        cfg = self.config
        gps = np.asarray(obs.gps, dtype=np.float64).reshape(2)
        heading = float(np.asarray(obs.compass).reshape(-1)[0])
        blocked = self._judge_last_action(gps)
        self.stuck.observe(self.step, gps, blocked)
        patch = self.map.update(obs.depth, self.intrinsics, self.camera_height, gps, heading)
        t_map = time.perf_counter()
        dets = [describe(d, obs.depth) for d in self.detector.detect(obs, self.rng)]
        t_det = time.perf_counter()
        vlm_s, exchange_id, vlm_found, vlm_cpu = 0.0, None, None, 0.0
        if self.client is not None and self.step % cfg.vlm_every_n_steps == 0:
            context = self._context(dets, gps, heading)
            tv, cv = time.perf_counter(), time.process_time()
            parsed, record = self.client.ask(obs.rgb, context)
            vlm_s = time.perf_counter() - tv
            vlm_cpu += time.process_time() - cv
            exchange_id = record.get(
                "exchange_id", record.get("id", len(self.client.exchanges) - 1)
            )
            vlm_found = parsed.found
            self.values.update(patch, parsed.scores, self.intrinsics.hfov, self.map.explored)
        t_val = time.perf_counter()
        self._update_goal_memory(dets, obs, gps, heading, vlm_found)
        stuck_reason = None
        action = self._decide(gps, heading, blocked, patch)
        if isinstance(action, tuple):
            action, stuck_reason = action
        self._finish(action, gps, heading)
        t_end = time.perf_counter()
        ms = (t_end - t0 - vlm_s) * 1000.0
        self.compute_ms.append(ms)
        self.cpu_ms.append((time.process_time() - c0 - vlm_cpu) * 1000.0)
        self.last_timing = {
            "map_ms": (t_map - t0) * 1e3,
            "detector_ms": (t_det - t_map) * 1e3,
            "value_map_ms": (t_val - t_det - vlm_s) * 1e3,
            "policy_planning_ms": (t_end - t_val) * 1e3,
            "vlm_ms": vlm_s * 1e3,
        }
        self.step_records.append(
            StepRecord(
                step=self.step - 1,
                gps=(float(gps[0]), float(gps[1])),
                compass=heading,
                action=action.name,
                mode=self._record_mode,
                waypoint=self.goal_xy if self._record_mode == "goal" else self.waypoint,
                waypoint_value=None if self._record_mode == "goal" else self.waypoint_value,
                num_frontiers=self.num_frontiers,
                vlm_exchange_id=exchange_id,
                detections=[d.to_dict() for d in dets],
                stuck=stuck_reason is not None,
                stuck_reason=stuck_reason,
                compute_ms=ms,
                cpu_ms=self.cpu_ms[-1],
            )
        )
        return action

    def _judge_last_action(self, gps: np.ndarray) -> bool:
        """Was the last forward step blocked? Marks the blocking spot on the map."""
        if self.prev_action is None or self.prev_pose is None:
            return False
        pgps, ph = self.prev_pose
        if self.prev_action == Action.MOVE_FORWARD:
            moved = float(np.hypot(*(gps - pgps)))
            if moved < self.config.blocked_move_m:
                self.map.mark_blocked(pgps, ph, self.config.forward_step)
                self.force_replan = True
                return True
            self.last_success = Action.MOVE_FORWARD
        elif self.prev_action in TURNS:
            self.last_success = self.prev_action
        return False

    def _finish(self, action: Action, gps: np.ndarray, heading: float) -> None:
        self.prev_action = action
        self.prev_pose = (gps.copy(), heading)
        self.history.append(action.name)
        self.stuck.record_action(action)
        self.step += 1

    # ------------------------------------------------------------------ VLM
    def _context(
        self, dets: list[DetectionInfo], gps: np.ndarray, heading: float
    ) -> PerceptionContext:
        """What the agent perceived, for the VLM client (map crop, detections, history)."""
        cfg = self.config
        half = int(CONTEXT_HALF_M * self.map.frame.cells_per_metre)
        ar, ac = self.map.frame.to_cell(gps[0], gps[1])
        grid = self.map.semantic_grid(
            int(ar) - half, int(ar) + half + 1, int(ac) - half, int(ac) + half + 1
        )
        return PerceptionContext(
            target=self.goal,
            detections=[
                RegionDetection(
                    category=d.category,
                    region=d.region,
                    pixel_area=d.pixel_area,
                    distance=d.distance,
                    confidence=d.confidence,
                )
                for d in dets
            ],
            obstacle_map=grid,
            agent_cell=(half, half),
            agent_heading=heading,
            cells_per_metre=self.map.frame.cells_per_metre,
            action_history=list(self.history)[-cfg.action_history_len :]
            if cfg.use_action_history and cfg.action_history_len > 0
            else [],
            step=self.step,
        )

    # ------------------------------------------------------------------ goal memory
    def _object_points(
        self, det: DetectionInfo, obs: Observation, gps: np.ndarray, heading: float
    ) -> tuple[np.ndarray, bool]:
        """Agent-frame xy (N, 2) of a detection's mask pixels with depth, and whether the
        object is closer than min_depth (no valid depth but covering 15% of the image or more:
        one point at 0.45 m along the mask's central ray)."""
        s = self.config.depth_stride
        fwd, left, _, valid = camera_points(obs.depth, self.intrinsics, s)
        mask = det.detection.mask[s // 2 :: s, s // 2 :: s]
        m = mask & valid
        if m.sum() < 2:
            fwd, left, _, valid = camera_points(obs.depth, self.intrinsics, 1)
            mask = det.detection.mask
            m = mask & valid
        if not m.any():
            # no valid depth: beyond max_depth (small in the image) or nearer than min_depth
            # (then it fills a good part of the view)
            if mask.mean() < 0.15:
                return np.zeros((0, 2)), False
            cols = np.flatnonzero(mask.any(axis=0))
            u = float(cols.mean()) * (obs.depth.shape[1] / mask.shape[1])
            lat = -(u - self.intrinsics.cx) / self.intrinsics.fx
            x, y = to_agent_frame(np.array([0.45]), np.array([0.45 * lat]), gps, heading)
            return np.stack([x, y], axis=1), True
        x, y = to_agent_frame(fwd[m], left[m], gps, heading)
        pts = np.stack([x, y], axis=1)
        if len(pts) > 400:
            pts = pts[:: int(math.ceil(len(pts) / 400))]
        return pts, False

    def _update_goal_memory(
        self,
        dets: list[DetectionInfo],
        obs: Observation,
        gps: np.ndarray,
        heading: float,
        vlm_found: bool | None,
    ) -> None:
        """Track one candidate target object: its points, confirmations and contradictions."""
        cfg = self.config
        thr = cfg.detector.confidence_threshold
        best = None
        self.goal_near = False
        for d in sorted(
            (d for d in dets if d.category == self.goal and d.confidence >= thr),
            key=lambda d: -d.pixel_area,
        ):
            pts, near = self._object_points(d, obs, gps, heading)
            if len(pts) == 0:
                continue
            anchor = pts[np.argmin(np.hypot(pts[:, 0] - gps[0], pts[:, 1] - gps[1]))]
            if is_blacklisted(tuple(anchor), self.goal_blacklist, 1.0):
                continue
            same = self.goal_pts is not None and _min_dist(pts, self.goal_pts) < 0.75
            if self.mode == "goal" and not same:
                continue  # another instance while approaching this one
            best = (pts, same, near)
            break
        self.goal_in_view = best is not None
        if self.mode == "goal" and self.goal_pts is not None:
            self._count_contradictions(dets, obs, gps, heading, thr)
        if best is None:
            self.goal_missing += 1
            self.goal_streak = 0
            lead_alive = self.lead_xy is not None and self.step < self.lead_until
            if self.mode != "goal" and self.goal_missing >= 3 and not lead_alive:
                self.goal_confirm = 0
                self.goal_vlm_agree = False
            return
        pts, same, near = best
        self.goal_missing = 0
        self.goal_near = near
        # the latest matched frame's points replace the old ones: one confused frame cannot
        # leave a neighbouring object's points in the memory for good
        self.goal_pts = pts
        if same:
            self.goal_confirm += 1
            self.goal_streak += 1
            self.goal_votes_for += 1
        else:
            self.goal_confirm = 1
            self.goal_streak = 1
            if self.config.investigate_leads and self.mode != "goal":
                # a first sighting: worth a closer look (misses fall with distance)
                self.lead_xy = (float(np.median(pts[:, 0])), float(np.median(pts[:, 1])))
                self.lead_until = self.step + self.config.lead_timeout_steps
                self.force_replan = True
            self.goal_vlm_agree = False
            self.goal_votes_for, self.goal_votes_against = 1, 0
        if vlm_found:
            self.goal_vlm_agree = True
        if self.mode == "goal" and not same:
            self.force_replan = True
        self._refresh_goal_xy(gps)

    def _count_contradictions(
        self,
        dets: list[DetectionInfo],
        obs: Observation,
        gps: np.ndarray,
        heading: float,
        thr: float,
    ) -> None:
        """A detection of another category on the same points says 'this is not the target'."""
        tree = cKDTree(self.goal_pts)
        for d in dets:
            if d.category == self.goal or d.confidence < thr:
                continue
            pts, _ = self._object_points(d, obs, gps, heading)
            if len(pts) == 0:
                continue
            dist, _ = tree.query(pts, distance_upper_bound=0.12)
            if np.mean(np.isfinite(dist)) > 0.5:
                self.goal_votes_against += 1

    def _refresh_goal_xy(self, gps: np.ndarray) -> None:
        if self.goal_pts is None or len(self.goal_pts) == 0:
            self.goal_xy = None
            return
        # the point at the 5th percentile of distance: the near surface, minus edge outliers
        d = np.hypot(self.goal_pts[:, 0] - gps[0], self.goal_pts[:, 1] - gps[1])
        k = int(np.argsort(d)[int(0.05 * (len(d) - 1))])
        self.goal_xy = (float(self.goal_pts[k, 0]), float(self.goal_pts[k, 1]))

    def _goal_triggered(self) -> bool:
        cfg = self.config
        if self.goal_xy is None or self.goal_confirm < cfg.goal_confirm_frames:
            return False
        if self.client is not None and cfg.goal_require_vlm:
            return self.goal_vlm_agree
        return True

    def _give_up_goal(self) -> None:
        if self.goal_pts is not None and len(self.goal_pts):
            self.goal_blacklist.append(tuple(np.median(self.goal_pts, axis=0)))
        self.goal_xy = None
        self.goal_pts = None
        self.goal_confirm = 0
        self.goal_vlm_agree = False
        self.mode = "explore"
        self.path = None
        self.force_replan = True

    # ------------------------------------------------------------------ decisions
    def _decide(self, gps: np.ndarray, heading: float, blocked: bool, patch: FovPatch):
        cfg = self.config
        if self.mode != "goal" and self._goal_triggered():
            self.mode = "goal"
            self.lead_xy = None
            self.goal_steps = 0
            self.goal_near_miss = 0
            self.path = None
            self.force_replan = True
        if self.mode == "goal":
            self._record_mode = "goal"
            a = self._goal_action(gps, heading)
            if a is not None:
                return a
        if self.mode == "init":
            self._record_mode = "init"
            if self.init_left > 0:
                self.init_left -= 1
                return Action.TURN_LEFT
            self.mode = "explore"
            self.stuck.reset_window(self.step)  # the init turn is not a turn loop
        if self.mode == "backup":
            self._record_mode = "backup"
            if self.backup_queue:
                a = self.backup_queue.pop(0)
                if a == Action.MOVE_FORWARD and not self.map.is_free_ahead(
                    gps, heading, cfg.forward_step
                ):
                    a = self.random_dir
                return a
            self.mode = "explore"
            self.force_replan = True
        self._record_mode = "explore"
        reason = self.stuck.check(self.step)
        if reason is not None:
            return self._start_backup(gps, heading, reason), reason
        if cfg.variant == "random":
            return self._random_action(gps, heading, blocked)
        return self._explore_action(gps, heading)

    def _start_backup(self, gps: np.ndarray, heading: float, reason: str) -> Action:
        """Backup plan: repeat the last successful action for `backup_steps` steps."""
        cfg = self.config
        log.debug("stuck (%s) at step %d", reason, self.step)
        if self.waypoint is not None:
            self.blacklist.append(self.waypoint)
        self.waypoint = None
        self.path = None
        self.force_replan = True
        last = self.last_success or Action.TURN_LEFT
        self.random_dir = TURNS[int(self.rng.integers(2))]
        self.backup_queue = [last] * cfg.backup_steps
        self.stuck.reset_window(self.step)
        self.mode = "backup"
        self._record_mode = "backup"
        a = self.backup_queue.pop(0)
        if a == Action.MOVE_FORWARD and not self.map.is_free_ahead(gps, heading, cfg.forward_step):
            a = self.random_dir
        return a

    def _random_action(self, gps: np.ndarray, heading: float, blocked: bool) -> Action:
        """Random walk with collision avoidance on the agent's own map."""
        cfg = self.config
        if self.random_turns > 0:
            self.random_turns -= 1
            return self.random_dir
        ahead_free = self.map.is_free_ahead(gps, heading, 2 * cfg.forward_step)
        if blocked or not ahead_free or self.rng.random() < cfg.random_turn_prob:
            self.random_dir = TURNS[int(self.rng.integers(2))]
            self.random_turns = int(self.rng.integers(0, 5))
            return self.random_dir
        return Action.MOVE_FORWARD

    def _plan(self, gps: np.ndarray) -> PlanGrid:
        self.since_plan = 0
        self.force_replan = False
        return build_plan_grid(self.map, gps, self.config)

    def _select_frontier(self, gps: np.ndarray) -> None:
        cfg = self.config
        grid = self._plan(gps)
        frontiers = find_frontiers(grid, cfg.min_frontier_cells)
        frontiers = [
            f for f in frontiers if not is_blacklisted(f.xy, self.blacklist, cfg.blacklist_radius_m)
        ]
        if cfg.variant == "full":
            vals = pooled_values(grid, self.values.value)
            r = int(round(cfg.frontier_query_radius_cells / grid.factor))
            for f in frontiers:
                f.value = query_value_map(f, vals, r)
        self.num_frontiers = len(frontiers)
        chosen = select_waypoint(frontiers, self.waypoint, cfg)
        if chosen is None:
            self.waypoint, self.waypoint_value, self.path = None, None, None
            if cfg.patrol_when_explored and self.blacklist_cleared:
                self._patrol(grid, gps)
            return
        self.patrol_xy = None
        if self.waypoint is None or math.dist(chosen.xy, self.waypoint) > 0.5:
            self.stuck.waypoint_changed(self.step, chosen.xy)
        self.waypoint = chosen.xy
        self.waypoint_value = float(chosen.value)
        self.path = grid.path_to(chosen.waypoint)

    def _patrol(self, grid: PlanGrid, gps: np.ndarray) -> None:
        """Nothing left to explore: walk to random reachable places for another look (the
        detector may have missed the target), instead of giving up with STOP."""
        if self.patrol_xy is not None and math.dist(gps, self.patrol_xy) > 0.5:
            cell = grid.to_cell(*self.patrol_xy)
            if grid.inside(*cell) and np.isfinite(grid.dist[cell]):
                self.waypoint = self.patrol_xy
                self.path = grid.path_to(cell)
                return
        if self.goal_blacklist:
            self.goal_blacklist.clear()
        rr, cc = np.nonzero(np.isfinite(grid.dist) & (grid.dist >= 2.0))
        if rr.size == 0:
            self.patrol_xy = None
            return
        i = int(self.rng.integers(rr.size))
        x, y = grid.to_xy(rr[i], cc[i])
        self.patrol_xy = (float(x), float(y))
        self.waypoint = self.patrol_xy
        self.path = grid.path_to((int(rr[i]), int(cc[i])))

    def _path_blocked(self) -> bool:
        """Has a newly seen obstacle landed on the next 2 m of the path?"""
        if self.path is None or len(self.path) < 2:
            return False
        pts = self.path[3:20]
        if pts.size == 0:
            return False
        rows, cols = self.map.frame.to_cell(pts[:, 0], pts[:, 1])
        return bool(self.map.inflated[rows, cols].any())

    def _explore_action(self, gps: np.ndarray, heading: float) -> Action:
        cfg = self.config
        self.since_plan += 1
        reached = (
            self.waypoint is not None and math.dist(gps, self.waypoint) < cfg.waypoint_reached_m
        )
        if reached:
            self.blacklist.append(self.waypoint)
        if self.lead_xy is not None:
            a = self._lead_action(gps, heading)
            if a is not None:
                return a
        if (
            self.path is None
            or self.force_replan
            or reached
            or self.since_plan >= cfg.replan_every
            or self._path_blocked()
        ):
            self._select_frontier(gps)
            if self.waypoint is None and not self.blacklist_cleared:
                self.blacklist.clear()
                self.blacklist_cleared = True
                self._select_frontier(gps)
        if self.waypoint is None or self.path is None:
            return Action.STOP  # nothing left to explore
        action, _ = next_action(self.path, gps, heading, cfg)
        return action

    def _lead_action(self, gps: np.ndarray, heading: float) -> Action | None:
        """Go within `lead_radius_m` of an unconfirmed sighting of the target; None when the
        lead is over (expired, reached without confirmation, or unreachable)."""
        cfg = self.config
        lead = self.lead_xy
        if self.step >= self.lead_until or is_blacklisted(lead, self.goal_blacklist, 1.0):
            self._drop_lead(blacklist=False)
            return None
        if math.dist(gps, lead) <= cfg.lead_radius_m and (
            self.path is None or math.dist(self.path[-1], gps) < cfg.waypoint_reached_m
        ):
            if abs(bearing_error(lead, gps, heading)) > math.radians(cfg.turn_threshold_deg):
                return turn_towards(lead, gps, heading)
            self._drop_lead(blacklist=True)  # close, facing it, still not confirmed
            return None
        if self.path is None or self.force_replan or self.since_plan >= cfg.replan_every:
            grid = self._plan(gps)
            reach = np.isfinite(grid.dist)
            rr, cc = np.nonzero(reach)
            if rr.size == 0:
                self._drop_lead(blacklist=True)
                return None
            x, y = grid.to_xy(rr, cc)
            e = np.hypot(x - lead[0], y - lead[1])
            ok = e <= cfg.lead_radius_m - 0.2
            i = (
                int(np.argmin(np.where(ok, grid.dist[rr, cc], np.inf)))
                if ok.any()
                else int(np.argmin(e))
            )
            self.path = grid.path_to((int(rr[i]), int(cc[i])))
            self.waypoint = (float(x[i]), float(y[i]))
            self.waypoint_value = None
        action, _ = next_action(self.path, gps, heading, cfg)
        return action

    def _drop_lead(self, blacklist: bool) -> None:
        if blacklist and self.lead_xy is not None:
            self.goal_blacklist.append(self.lead_xy)
        self.lead_xy = None
        self.waypoint = None
        self.path = None
        self.force_replan = True

    def _goal_action(self, gps: np.ndarray, heading: float) -> Action | None:
        """Approach the candidate object; None hands control back to exploration.

        STOP when the target is in view and its nearest seen point is within stop_radius_m
        (or the mask has no valid depth: closer than min_depth).
        """
        cfg = self.config
        self.goal_steps += 1
        self._refresh_goal_xy(gps)
        if (
            self.goal_xy is None
            or self.goal_steps > cfg.goal_give_up_steps
            or (self.goal_votes_against >= 2 and self.goal_votes_against > self.goal_votes_for)
        ):
            self._give_up_goal()
            return None
        d = math.dist(gps, self.goal_xy)
        # two matched frames in a row, or a candidate seen many times already (the detector
        # misses now and then even at close range)
        confirmed = self.goal_streak >= cfg.goal_stop_confirm_frames or self.goal_votes_for >= 4
        if self.goal_in_view and confirmed and (self.goal_near or d <= cfg.stop_radius_m):
            return Action.STOP
        err = bearing_error(self.goal_xy, gps, heading)
        if d <= cfg.stop_radius_m:
            if abs(err) > math.radians(25.0):
                return turn_towards(self.goal_xy, gps, heading)
            # facing it from close by and not seeing it: a well-confirmed object is trusted
            # (STOP), a barely-seen one was not the target after all (give up)
            self.goal_near_miss += 1
            if self.goal_near_miss >= 3:
                if self.goal_votes_for >= 4 and self.goal_votes_against < self.goal_votes_for:
                    return Action.STOP
                self._give_up_goal()
                return None
            return Action.TURN_LEFT if self.goal_near_miss % 2 else Action.TURN_RIGHT
        self.since_plan += 1
        if (
            self.path is None
            or self.force_replan
            or self.since_plan >= cfg.replan_every
            or self._path_blocked()
        ):
            grid = self._plan(gps)
            cell = self._approach_cell(grid)
            if cell is None:
                self._give_up_goal()
                return None
            self.path = grid.path_to(cell)
        if len(self.path) <= 2 or math.dist(self.path[-1], gps) < 0.15:
            if abs(err) > math.radians(cfg.turn_threshold_deg):
                return turn_towards(self.goal_xy, gps, heading)
            if self.map.is_free_ahead(gps, heading, cfg.forward_step):
                return Action.MOVE_FORWARD
            self.force_replan = True
            return turn_towards(self.goal_xy, gps, heading)
        action, _ = next_action(self.path, gps, heading, cfg)
        return action

    def _approach_cell(self, grid: PlanGrid) -> tuple[int, int] | None:
        """Nearest (geodesic) reachable cell within the stop radius of any seen point of the
        object, else the reachable cell closest to the object."""
        cfg = self.config
        reach = np.isfinite(grid.dist)
        if not reach.any() or self.goal_pts is None:
            return None
        rows, cols = grid.to_cells(self.goal_pts[:, 0], self.goal_pts[:, 1])
        h, w = grid.dist.shape
        ok = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
        if not ok.any():
            return None
        free = np.ones((h, w), np.uint8)
        free[rows[ok], cols[ok]] = 0
        e = cv2.distanceTransform(free, cv2.DIST_L2, 5) * grid.cell_m
        near = reach & (e <= cfg.stop_radius_m - 0.05) & (e >= cfg.approach_min_m)
        if near.any():
            i = int(np.argmin(np.where(near, grid.dist, np.inf)))
        else:
            i = int(np.argmin(np.where(reach, e, np.inf)))
        return i // w, i % w

    # ------------------------------------------------------------------ outputs
    @property
    def exchanges(self) -> list[dict]:
        """The VLM exchange log of this episode (JSON-able)."""
        return list(self.client.exchanges) if self.client is not None else []

    def stats(self) -> dict:
        """VLM cost figures and the agent's own compute time for this episode."""
        out = {"vlm_calls": 0, "vlm_latency_s": 0.0, "vlm_tokens": 0, "parse_failures": 0}
        if self.client is not None:
            s = dict(self.client.stats())
            for k in out:
                out[k] = s.get(k, out[k])
        ms = getattr(self, "compute_ms", [])
        out["agent_ms_median"] = float(np.median(ms)) if ms else 0.0
        out["agent_ms_mean"] = float(np.mean(ms)) if ms else 0.0
        return out

    def map_snapshot(self) -> dict:
        """The touched part of the maps (agent frame), for records and drawings."""
        r0, r1, c0, c1 = self.map.explored_bounds()
        f = self.map.frame
        return {
            "obstacle": self.map.obstacle[r0:r1, c0:c1].copy(),
            "explored": self.map.explored[r0:r1, c0:c1].copy(),
            "value": self.values.value[r0:r1, c0:c1].copy(),
            "confidence": self.values.conf[r0:r1, c0:c1].copy(),
            "origin_xy": np.array(
                [f.origin_xy[0] + c0 / f.cells_per_metre, f.origin_xy[1] + r0 / f.cells_per_metre]
            ),
            "cells_per_metre": float(f.cells_per_metre),
        }


def _min_dist(a: np.ndarray, b: np.ndarray) -> float:
    """Smallest distance between two point sets (N, 2) and (M, 2)."""
    return float(cKDTree(b).query(a, k=1)[0].min())
