"""The navigation agent: one step = perceive (map, detector, VLM), remember, decide, record.

The decision itself is made by parts with one job each: `GoalMemory` (the candidate object,
its votes, leads and give-ups), `ModeMachine` (init / explore / goal / backup and their
transitions), the variant's `ExplorationStrategy` (value-map frontier, nearest frontier,
random walk) and `GoalApproach` (approach and STOP). This module wires them together and keeps
the per-step records and timings. See docs/agent.md.
"""

from __future__ import annotations

import time
from collections import deque
from typing import TYPE_CHECKING

import numpy as np

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.detector import DetectionInfo, Detector, describe_all
from objnav_mj.agent.exploration import (
    TURNS,
    FrontierCost,
    FrontierExploration,
    FrontierLog,
    make_strategy,
)
from objnav_mj.agent.frontier_prior import FrontierPrior
from objnav_mj.agent.goal_approach import GoalApproach
from objnav_mj.agent.goal_memory import GoalMemory
from objnav_mj.agent.mapping import ObstacleMap
from objnav_mj.agent.mode_machine import ModeMachine
from objnav_mj.agent.modes import Decision, Mode
from objnav_mj.agent.navigation import Navigator
from objnav_mj.agent.records import StepRecord
from objnav_mj.agent.sightings import Sightings
from objnav_mj.agent.state import EpisodeState
from objnav_mj.agent.storeys import StoreyMaps, elevation, storey_of
from objnav_mj.agent.stuck import StuckDetector
from objnav_mj.agent.value_map import ValueMap
from objnav_mj.types import Action, CameraIntrinsics, Observation, needs_semantic
from objnav_mj.vlm.base import PerceptionContext, RegionDetection

if TYPE_CHECKING:
    from objnav_mj.vlm.client import VLMClient

CONTEXT_HALF_M: float = AgentConfig.model_fields["context_half_m"].default
"""Half side of the map crop in the VLM context at the default config (the replay uses it)."""


class Agent:
    """One ObjectNav agent; `reset` per episode, then `act` per observation."""

    clock = staticmethod(time.perf_counter)
    """The clock of `last_timing` (a benchmark may set `time.process_time` on an instance; the
    detector's `clock` should match it)."""

    def __init__(
        self,
        config: AgentConfig,
        client: VLMClient | None,
        detector: Detector,
        frontier_cost: FrontierCost | None = None,
        frontier_prior: FrontierPrior | None = None,
    ) -> None:
        self.config = config
        self.client = client
        self.detector = detector
        self.frontier_cost = frontier_cost  # privileged variants only (exploration.py)
        self.frontier_prior = frontier_prior
        self.sighting_categories: tuple[str, ...] = (
            frontier_prior.spec.categories if frontier_prior is not None else ()
        )
        self.frontier_log: FrontierLog | None = None  # a data builder's hook (exploration.py)
        self.step_records: list[StepRecord] = []
        self.compute_ms: list[float] = []  # wall clock, VLM call excluded
        self.cpu_ms: list[float] = []  # process CPU time, VLM call excluded
        self._ready = False

    @property
    def needs_semantic(self) -> bool:
        """Whether the next `act` reads the semantic image: only the detector might."""
        return needs_semantic(self.detector)

    # ------------------------------------------------------------------ episode
    def reset(
        self, objectgoal: str, intrinsics: CameraIntrinsics, camera_height: float, seed: int
    ) -> None:
        """Start an episode: empty maps, V0 = 0.5 / C0 = 0, empty action history."""
        cfg = self.config
        self.goal = str(objectgoal)
        self.intrinsics = intrinsics
        self.camera_height = float(camera_height)
        self.episode_seed = int(seed)  # keys a scorer's random draws with the step
        self.storey_maps = StoreyMaps(cfg)
        omap, values = self.storey_maps.get(0)
        self.state = EpisodeState(
            config=cfg,
            rng=np.random.default_rng(seed),
            map=omap,
            values=values,
            navigator=Navigator(cfg.planner),
            memory=GoalMemory(cfg, self.goal),
            stuck=StuckDetector(cfg),
            sightings=Sightings(self.sighting_categories),
        )
        strategy = make_strategy(cfg.variant, self.state, self.frontier_cost, self.frontier_prior)
        if isinstance(strategy, FrontierExploration):
            strategy.on_ranked = self.frontier_log
        self.machine = ModeMachine(
            self.state,
            strategy,
            GoalApproach(self.state),
            needs_vlm=self.client is not None and cfg.goal.goal_require_vlm,
        )
        self.history: deque[str] = deque(maxlen=max(cfg.action_history_len, 1))
        self.step_records = []
        if self.client is not None:
            self.client.reset()
        self.prev_action: Action | None = None
        self.prev_pose: tuple[np.ndarray, float] | None = None
        self.compute_ms = []
        self.cpu_ms = []
        self.last_timing: dict[str, float] = {}
        self._knows_storey = False  # this step's GPS had a z component
        self._ready = True

    @property
    def map(self) -> ObstacleMap:
        """The obstacle map the agent is planning on."""
        return self.state.map

    @property
    def values(self) -> ValueMap:
        """The value map paired with `map`."""
        return self.state.values

    @property
    def mode(self) -> Mode:
        """The mode the next step starts in."""
        return self.machine.mode

    # ------------------------------------------------------------------ step
    def act(self, obs: Observation) -> Action:
        """Map, detect, ask the VLM, decide; returns the next discrete action."""
        if not self._ready:
            raise RuntimeError("Agent.act called before Agent.reset")
        clock = self.clock
        k0 = clock()
        t0 = time.perf_counter()
        c0 = time.process_time()
        cfg, st = self.config, self.state
        raw_gps = np.asarray(obs.gps, dtype=np.float64).reshape(-1)
        gps = raw_gps[:2]
        heading = float(np.asarray(obs.compass).reshape(-1)[0])
        z = elevation(raw_gps, cfg)
        self._knows_storey = z is not None
        standing = 0.0
        if z is not None:
            storey = storey_of(z, st.storey, cfg)
            if storey != st.storey:
                self._change_storey(storey)
            standing = z - st.storey * cfg.storeys.storey_height_m
        st.standing = standing
        blocked = self._judge_last_action(gps)
        st.stuck.observe(st.step, gps, blocked)
        patch = st.map.update(
            obs.depth, self.intrinsics, self.camera_height, gps, heading, standing, z is not None
        )
        k_map = clock()
        dets = describe_all(self.detector.detect(obs, st.rng), obs.depth)
        if st.sightings.categories:
            st.sightings.add(st.storey, dets, self.intrinsics, gps, heading)
        network_ms = float(getattr(self.detector, "last_network_ms", 0.0))
        k_det = clock()
        vlm_s, exchange_id, vlm_found, vlm_cpu = 0.0, None, None, 0.0
        k_ask = k_det
        if self.client is not None and st.step % cfg.vlm_every_n_steps == 0:
            context = self._context(dets, gps, heading)
            tv, cv = time.perf_counter(), time.process_time()
            parsed, record = self.client.ask(obs.rgb, context)
            vlm_s = time.perf_counter() - tv
            vlm_cpu += time.process_time() - cv
            k_ask = clock()
            exchange_id = record["exchange_id"]
            vlm_found = parsed.found
            st.values.update(patch, parsed.scores, self.intrinsics.hfov, st.map.explored)
        k_val = clock()
        approaching = self.machine.mode == Mode.GOAL
        eye_height = None if z is None else self.camera_height + standing
        if st.memory.observe(
            dets,
            obs.depth,
            self.intrinsics,
            gps,
            heading,
            st.step,
            approaching,
            vlm_found,
            eye_height,
        ):
            st.navigator.force_replan = True  # a new lead: plan towards it
        decision = self.machine.decide(gps, heading, blocked)
        self._finish(decision.action, gps, heading)
        t_end = time.perf_counter()
        ms = (t_end - t0 - vlm_s) * 1000.0
        self.compute_ms.append(ms)
        self.cpu_ms.append((time.process_time() - c0 - vlm_cpu) * 1000.0)
        step_record = self._record(decision, gps, heading, dets, exchange_id, ms)
        step_record.storey = None if z is None else st.storey
        self.step_records.append(step_record)
        k_done = clock()
        self.last_timing = {  # AGENT_TIMING_PARTS, ms of `clock`; they add up to the whole call
            "detector_network": network_ms,
            "detector_rest": (k_det - k_map) * 1e3 - network_ms,
            "mapping": ((k_map - k0) + (k_val - k_ask)) * 1e3,
            "scorer": (k_ask - k_det) * 1e3,
            "policy": (k_done - k_val) * 1e3,
        }
        return decision.action

    def _change_storey(self, storey: int) -> None:
        """Arrived on another storey: plan on its maps; plans and places of the old one go."""
        st = self.state
        st.storey = storey
        st.visited_storeys.add(storey)
        st.map, st.values = self.storey_maps.get(storey)
        st.navigator.drop()
        st.navigator.blacklist.clear()
        st.navigator.blacklist_cleared = False
        st.memory.forget()
        st.stuck.reset_window(st.step)
        self.machine.new_storey()

    def _record(
        self,
        decision: Decision,
        gps: np.ndarray,
        heading: float,
        dets: list[DetectionInfo],
        exchange_id: int | None,
        ms: float,
    ) -> StepRecord:
        nav, goal_mode = self.state.navigator, decision.mode == Mode.GOAL
        return StepRecord(
            step=self.state.step - 1,
            gps=(float(gps[0]), float(gps[1])),
            compass=heading,
            action=decision.action.name,
            mode=decision.mode.value,
            reason=decision.reason.value,
            waypoint=self.state.memory.xy if goal_mode else nav.waypoint,
            waypoint_value=None if goal_mode else nav.waypoint_value,
            num_frontiers=nav.num_frontiers,
            vlm_exchange_id=exchange_id,
            detections=[d.to_dict() for d in dets],
            stuck=decision.stuck is not None,
            stuck_reason=decision.stuck,
            compute_ms=ms,
            cpu_ms=self.cpu_ms[-1],
        )

    def _judge_last_action(self, gps: np.ndarray) -> bool:
        """Was the last forward step blocked? Marks the blocking spot on the map."""
        if self.prev_action is None or self.prev_pose is None:
            return False
        pgps, ph = self.prev_pose
        if self.prev_action == Action.MOVE_FORWARD:
            moved = float(np.hypot(*(gps - pgps)))
            if moved < self.config.stuck.blocked_move_m:
                self.state.map.mark_blocked(pgps, ph, self.config.embodiment.forward_step)
                self.state.navigator.force_replan = True
                return True
            self.machine.last_success = Action.MOVE_FORWARD
        elif self.prev_action in TURNS:
            self.machine.last_success = self.prev_action
        return False

    def _finish(self, action: Action, gps: np.ndarray, heading: float) -> None:
        self.prev_action = action
        self.prev_pose = (gps.copy(), heading)
        self.history.append(action.name)
        self.state.stuck.record_action(action)
        self.state.step += 1

    # ------------------------------------------------------------------ VLM
    def _context(
        self, dets: list[DetectionInfo], gps: np.ndarray, heading: float
    ) -> PerceptionContext:
        """What the agent perceived, for the VLM client (map crop, detections, history)."""
        cfg, omap = self.config, self.state.map
        half = int(cfg.context_half_m * omap.frame.cells_per_metre)
        ar, ac = omap.frame.to_cell(gps[0], gps[1])
        grid = omap.semantic_grid(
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
            cells_per_metre=omap.frame.cells_per_metre,
            action_history=list(self.history)[-cfg.action_history_len :]
            if cfg.use_action_history and cfg.action_history_len > 0
            else [],
            step=self.state.step,
            storey=self.state.storey if self._knows_storey else None,
            episode=self.episode_seed,
        )

    # ------------------------------------------------------------------ outputs
    @property
    def exchanges(self) -> list[dict]:
        """The VLM exchange log of this episode (JSON-able)."""
        return list(self.client.exchanges) if self.client is not None else []

    def stats(self) -> dict:
        """VLM cost figures and the agent's own compute time for this episode."""
        out = {"vlm_calls": 0, "vlm_latency_s": 0.0, "vlm_tokens": 0, "parse_failures": 0}
        if self.client is not None:
            s = self.client.stats()
            out = {k: s[k] for k in out}
        ms = self.compute_ms
        out["agent_ms_median"] = float(np.median(ms)) if ms else 0.0
        out["agent_ms_mean"] = float(np.mean(ms)) if ms else 0.0
        return out

    def map_snapshot(self) -> dict:
        """The touched part of the current storey's maps (agent frame), for records and
        drawings."""
        omap, values = self.state.map, self.state.values
        r0, r1, c0, c1 = omap.explored_bounds()
        f = omap.frame
        return {
            "obstacle": omap.obstacle[r0:r1, c0:c1].copy(),
            "explored": omap.explored[r0:r1, c0:c1].copy(),
            "value": values.value[r0:r1, c0:c1].copy(),
            "confidence": values.conf[r0:r1, c0:c1].copy(),
            "stairs": omap.stairs[r0:r1, c0:c1].copy(),
            "storey": int(self.state.storey),
            "origin_xy": np.array(
                [f.origin_xy[0] + c0 / f.cells_per_metre, f.origin_xy[1] + r0 / f.cells_per_metre]
            ),
            "cells_per_metre": float(f.cells_per_metre),
        }
