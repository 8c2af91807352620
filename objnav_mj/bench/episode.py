"""Running one episode in a worker: env + agent -> record, step file, failure tag.

A worker process (or Ray actor) builds one `EpisodeWorker`, which owns one simulator (one GL
context) for its lifetime and a fresh agent per episode. Every random choice of an episode is
seeded from (run seed, episode_id) alone, so results do not depend on which worker ran it or in
what order.
"""

from __future__ import annotations

import logging
import math
import time
from pathlib import Path
from typing import Any

import numpy as np

from objnav_mj.bench.config import RunConfig
from objnav_mj.bench.failures import GroundTruth, Trajectory, classify_failure
from objnav_mj.bench.perturbation import Perturbation
from objnav_mj.bench.record_model import EpisodeRecord
from objnav_mj.bench.records import write_step_file
from objnav_mj.bench.step_timing import StepTimer, agent_parts
from objnav_mj.seeding import stable_hash
from objnav_mj.types import needs_semantic

log = logging.getLogger(__name__)


def episode_seed(run_seed: int, episode_id: str) -> int:
    """The seed of one episode, a function of the run seed and the episode id only."""
    seq = np.random.SeedSequence([int(run_seed) & 0xFFFFFFFF, stable_hash(episode_id)])
    return int(seq.generate_state(1, dtype=np.uint32)[0])


def resolve_data_paths(config: RunConfig) -> tuple[Path, Path]:
    """(episode file, scenes root) of a run configuration."""
    from objnav_mj import paths

    episodes = (
        Path(config.episodes_path) if config.episodes_path else paths.episodes_file(config.split)
    )
    scenes = Path(config.scenes_root) if config.scenes_root else paths.data_root() / "scenes"
    return episodes, scenes


def _footprint_distance(xy: tuple[float, float], lo: Any, hi: Any) -> float:  # noqa: ANN401
    dx = max(lo[0] - xy[0], 0.0, xy[0] - hi[0])
    dy = max(lo[1] - xy[1], 0.0, xy[1] - hi[1])
    return math.hypot(dx, dy)


def goal_room_type(episode: Any, meta: Any) -> str:  # noqa: ANN401 - Episode, SceneMetadata
    """Room type of the goal instance nearest to the start (straight line to a view point)."""
    objects = meta.object_by_id()
    rooms = meta.room_by_id()
    sx, sy = episode.start_position[0], episode.start_position[1]
    best: tuple[float, str] | None = None
    for goal in episode.goals:
        obj = objects.get(goal.instance_id)
        if obj is None or obj.room_id not in rooms:
            continue
        pts = goal.view_points or [goal.position]
        d = min(math.hypot(p[0] - sx, p[1] - sy) for p in pts)
        if best is None or d < best[0]:
            best = (d, rooms[obj.room_id].type)
    return best[1] if best else "unknown"


def nearest_standing_object(
    meta: Any,  # noqa: ANN401 - SceneMetadata
    xy: tuple[float, float],
    min_height: float,
) -> tuple[str, float] | None:
    """(category, footprint distance) of the nearest object that rises above the floor band.

    Flat floor objects (rugs, lower than the sim's obstacle band) are left out: an agent
    standing on a rug has not "stopped next to a rug".
    """
    best: tuple[str, float] | None = None
    for o in meta.objects:
        if o.aabb_max[2] - meta.floor_z < min_height:
            continue
        d = _footprint_distance(xy, o.aabb_min, o.aabb_max)
        if best is None or d < best[1]:
            best = (o.category, d)
    return best


def ground_truth(
    env: Any,  # noqa: ANN401 - ObjectNavEnv
    episode: Any,  # noqa: ANN401 - Episode
    final_position: Any,  # noqa: ANN401 - (x, y, z)
) -> GroundTruth:
    """The privileged facts the failure classifier needs, looked up at the episode's end."""
    meta = env.scene_metadata
    goal_ids = {g.instance_id for g in episode.goals}
    xy = (float(final_position[0]), float(final_position[1]))
    unlisted = [
        _footprint_distance(xy, o.aabb_min, o.aabb_max)
        for o in meta.objects
        if o.category == episode.object_category and o.instance_id not in goal_ids
    ]
    nearest = nearest_standing_object(meta, xy, env.config.obstacle_min_height)
    goal_zs = [
        float(min(p[2] for p in g.view_points)) if g.view_points else float(meta.floor_z)
        for g in episode.goals
    ]
    objects = meta.object_by_id()
    storeys = [getattr(objects.get(g.instance_id), "storey", None) for g in episode.goals]
    world = env.world
    return GroundTruth(
        goal_storeys=[int(k) for k in storeys if k is not None],
        storey_floor_z={k: world.storey_z(k) for k in range(world.num_storeys)},
        goal_category=episode.object_category,
        start_z=float(episode.start_position[2]),
        goal_floor_zs=goal_zs,
        stop_nearest_object=nearest,
        unannotated_goal_distance=min(unlisted) if unlisted else None,
    )


def _info_dict(info: dict[str, Any]) -> dict[str, Any]:
    """The env info fields kept per step (plain JSON types)."""
    keep = (
        "position",
        "heading",
        "collided",
        "distance_to_goal",
        "target_pixels",
        "visible_pixels",
        "num_steps",
        "storey",
    )
    out: dict[str, Any] = {}
    for key in keep:
        if key not in info:
            continue
        value = info[key]
        if isinstance(value, np.ndarray):
            value = value.tolist()
        elif isinstance(value, tuple):
            value = [float(v) for v in value]
        elif isinstance(value, np.generic):
            value = value.item()
        elif isinstance(value, dict):
            value = {str(k): int(v) for k, v in value.items()}
        out[key] = value
    return out


def _clean_float(x: Any) -> float | None:  # noqa: ANN401
    v = float(x)
    return v if math.isfinite(v) else None


class EpisodeWorker:
    """One simulator, and a fresh agent per episode; `run` returns the episode's record."""

    def __init__(
        self,
        config: RunConfig | dict[str, Any],
        run_dir: Path | str,
        perturbation: Perturbation | None = None,
    ) -> None:
        """`perturbation`: the determinism test's stand-in for another CPU (perturbation.py)."""
        from objnav_mj.sim.env import ObjectNavEnv

        self.config = config if isinstance(config, RunConfig) else RunConfig.model_validate(config)
        self.run_dir = Path(run_dir)
        _, scenes_root = resolve_data_paths(self.config)
        self.env = ObjectNavEnv(self.config.sim, scenes_root)
        self._shared_backend: Any = None
        self._custom_agent: Any = None  # a custom agent lives as long as its worker
        self.perturbation = perturbation

    def _truth(self) -> Any:  # noqa: ANN401 - EpisodeTruth
        """Ground truth of the env's running episode, for the privileged ceilings only."""
        from objnav_mj.sim.ground_truth import EpisodeTruth

        return EpisodeTruth(self.env)

    def _make_vlm(self, seed: int) -> Any:  # noqa: ANN401 - VLMBackend
        """A backend for this episode: cheap offline ones fresh (seeded), servers/models shared;
        a privileged one gets the episode's ground truth from here."""
        from objnav_mj.variants import VLM_BACKENDS, load_factory
        from objnav_mj.vlm import make_backend

        cfg = self.config.vlm
        entry = VLM_BACKENDS[cfg.backend]
        if entry.privileged:
            return load_factory(entry.builder)(cfg.model_copy(update={"seed": seed}), self._truth())
        if cfg.backend in ("openai", "hf"):
            if self._shared_backend is None:
                self._shared_backend = make_backend(cfg)
            return self._shared_backend
        return make_backend(cfg.model_copy(update={"seed": seed}))

    def _make_agent(self, seed: int, episode_id: str) -> Any:  # noqa: ANN401 - Agent
        if self.config.agent_factory:
            from objnav_mj.bench.agent_api import CustomAgentRunner

            if self._custom_agent is None:
                self._custom_agent = CustomAgentRunner(
                    self.config.agent_factory, self.config.sim.max_steps
                )
            self._custom_agent.start(episode_id)
            return self._custom_agent
        if self.config.oracle:
            from objnav_mj.sim.oracle import OracleAgent

            return OracleAgent(self.env)
        from objnav_mj.agent import make_agent
        from objnav_mj.variants import AGENT_VARIANTS

        vlm = self._make_vlm(seed) if self.config.uses_vlm else None
        privileged = AGENT_VARIANTS[self.config.agent.variant].privileged
        cost = self._truth().goal_cost if privileged else None
        build_images = True if self.config.vlm.always_build_images else None
        detector = None
        if self.perturbation is not None:
            detector = self.perturbation.detector(self.config.agent.detector, seed)
        return make_agent(
            self.config.agent, vlm, detector, frontier_cost=cost, build_images=build_images
        )

    def _observe(self, obs: Any, seed: int, step: int) -> Any:  # noqa: ANN401 - obs dicts
        """What the agent sees of `obs` (perturbed for the determinism test)."""
        seen = self.env.agent_observation(obs)
        if self.perturbation is None:
            return seen
        return self.perturbation.observation(seen, seed, step)

    def run(self, episode: Any) -> dict[str, Any]:  # noqa: ANN401 - Episode or its dict
        """Run one episode to the end; write its step file; return its record."""
        from objnav_mj.episodes.schema import Episode

        if isinstance(episode, dict):
            episode = Episode.model_validate(episode)
        t0 = time.perf_counter()
        seed = episode_seed(self.config.seed, episode.episode_id)
        env = self.env
        agent = self._make_agent(seed, episode.episode_id)
        env.semantic_needed = needs_semantic(agent)  # render it only for a reader
        obs, info = env.reset(seed=seed, options={"episode": episode})
        first = self._observe(obs, seed, 0)
        agent.reset(first.objectgoal, first.intrinsics, first.camera_height, seed)
        infos = [_info_dict(info)]
        agent_obs = first
        timer = StepTimer()
        clock = time.perf_counter
        t_loop = clock()
        timer.outside_ms = (t_loop - t0) * 1e3
        while True:  # each step timed in parts (step_timing.py): agent, simulator, runner
            t_step = clock()
            action = agent.act(agent_obs)
            t_act = clock()
            env.semantic_needed = needs_semantic(agent)
            t_sim = clock()
            obs, _reward, terminated, truncated, info = env.step(int(action))
            t_sim_end = clock()
            infos.append(_info_dict(info))
            if not (terminated or truncated):
                agent_obs = self._observe(obs, seed, len(infos))
            t_end = clock()
            parts = agent_parts(agent, (t_act - t_step) * 1e3)
            parts["sim"] = (t_sim_end - t_sim) * 1e3
            parts["runner"] = ((t_sim - t_act) + (t_end - t_sim_end)) * 1e3
            timer.add((t_end - t_step) * 1e3, parts)
            if terminated or truncated:
                break
        t_after = clock()
        metrics = env.episode_metrics()
        steps = [s.to_dict() for s in getattr(agent, "step_records", [])]
        stats = agent.stats() if hasattr(agent, "stats") else {}
        truth = ground_truth(env, episode, infos[-1].get("position", episode.start_position))
        traj = Trajectory(
            infos=infos,
            agent_steps=steps,
            metrics=metrics,
            truth=truth,
            image_pixels=self.config.sim.width * self.config.sim.height,
        )
        tag = classify_failure(traj, self.config.failures)
        need_px = self.config.failures.seen_fraction * traj.image_pixels
        record = EpisodeRecord(
            episode_id=episode.episode_id,
            scene_id=episode.scene_id,
            object_category=episode.object_category,
            goal_room_type=goal_room_type(episode, env.scene_metadata),
            success=bool(metrics["success"]),
            spl=float(metrics["spl"]),
            soft_spl=float(metrics["soft_spl"]),
            distance_to_goal=_clean_float(metrics["distance_to_goal"]),
            geodesic_distance=_clean_float(metrics["geodesic_distance"]),
            path_length=float(metrics["path_length"]),
            num_steps=int(metrics["num_steps"]),
            stop_called=bool(metrics["stop_called"]),
            num_collisions=int(metrics.get("num_collisions", 0)),
            failure_mode=None if tag is None else str(tag.mode),
            failure_reason=None if tag is None else tag.reason,
            target_seen=any(float(i.get("target_pixels", 0) or 0) >= need_px for i in infos),
            vlm_calls=int(stats.get("vlm_calls", 0)),
            vlm_latency_s=float(stats.get("vlm_latency_s", 0.0)),
            vlm_tokens=int(stats.get("vlm_tokens", 0)),
            parse_failures=int(stats.get("parse_failures", 0)),
            episode_seed=seed,
            wall_time_s=0.0,
            step_timing=None,
        )
        if self.config.save_steps:
            snapshot = agent.map_snapshot() if hasattr(agent, "map_snapshot") else None
            payload = {
                "episode_id": episode.episode_id,
                "episode": episode.model_dump(mode="json"),
                "failure_mode": record.failure_mode,
                "failure_reason": record.failure_reason,
                "infos": infos,
                "agent_steps": steps,
                "exchanges": list(getattr(agent, "exchanges", [])),
                "metrics": metrics,
            }
            write_step_file(self.run_dir, episode.episode_id, payload, snapshot)
        t_done = time.perf_counter()
        timer.outside_ms += (t_done - t_after) * 1e3
        record.wall_time_s = round(t_done - t0, 3)
        record.step_timing = timer.record()
        return record.to_dict()

    def close(self) -> None:
        """Release the simulator (GL context)."""
        close = getattr(self.env, "close", None)
        if close is not None:
            close()
