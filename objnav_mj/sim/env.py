"""The ObjectNav gymnasium environment (Habitat ObjectNav rules on MuJoCo houses).

Actions: STOP, MOVE_FORWARD (`forward_step` m), TURN_LEFT / TURN_RIGHT (`turn_angle_deg`), and
with `look_actions` LOOK_UP / LOOK_DOWN (`look_angle_deg`, camera pitch within
`max_pitch_deg`). A blocked MOVE_FORWARD stops short of the obstacle (see collision.py); the
episode terminates on STOP and is truncated after `max_steps` actions. The reward is Habitat's
ObjectNav reward (reward.py). Observations follow CONTRACTS.md; the info dict carries
privileged ground truth for the runner and metrics, never for the agent.

Rendering is the cost of a step, so only what is used is rendered: the full-resolution
semantic image only when `semantic_needed` (default `config.semantic`; the runner sets it each
step from the agent's `needs_semantic`), and the privileged info figures (the goal category's
pixels) from a semantic pass at 1/`privileged_semantic_scale` resolution that draws only the
geoms that can change them, and nothing when no goal geom can be in view (culling.py).

Built with no arguments (`gym.make("objnav_mj/ObjectNav-v0")`) it evaluates the `val` split;
`reset()` without an episode option takes the next episode of a seeded permutation of the
episode list (a new permutation on every seeded reset and when one is used up).
On stairs the agent's feet follow the walkable surface (`z`, see surface.py), the camera stays
`camera_height` above them, and `info["storey"]` says which storey it is on.
"""

from __future__ import annotations

import logging
import math
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from pydantic import ValidationError

from objnav_mj.config_files import load_yaml_mapping
from objnav_mj.constants import wrap_angle
from objnav_mj.episodes.schema import Episode, load_episodes
from objnav_mj.episodes.splits import resolve_scene_path
from objnav_mj.errors import format_validation_error
from objnav_mj.paths import data_root, episodes_file
from objnav_mj.scenes.metadata import SceneMetadata
from objnav_mj.sim import metrics
from objnav_mj.sim.collision import agent_collides, move_forward
from objnav_mj.sim.config import SimConfig, SimConfigError
from objnav_mj.sim.goal_points import GoalPoints
from objnav_mj.sim.grid import NavigableGrid
from objnav_mj.sim.renderer import EgoRenderer
from objnav_mj.sim.reward import objectnav_reward
from objnav_mj.sim.world import World
from objnav_mj.types import Action, Observation

log = logging.getLogger(__name__)


_F32 = np.finfo(np.float32)


def visible_pixels(ids: np.ndarray, scale: int, categories: dict[int, str]) -> dict[str, int]:
    """Category -> pixel count of an instance-id image rendered at 1/scale resolution, in
    full-resolution pixels (each low-resolution pixel stands for scale**2 of them)."""
    ids = ids[ids >= 0]
    visible: dict[str, int] = {}
    if ids.size:
        counts = np.bincount(ids)
        for iid in np.nonzero(counts)[0]:
            cat = categories.get(int(iid))
            if cat is not None:
                visible[cat] = visible.get(cat, 0) + int(counts[iid]) * scale * scale
    return visible


class ObjectNavEnv(gym.Env):
    """Egocentric ObjectNav on a MuJoCo scene; one episode per reset."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        config: SimConfig | dict[str, Any] | str | Path | None = None,
        scenes_root: Path | str | None = None,
        episodes: list[Episode] | None = None,
        render_mode: str | None = "rgb_array",
        render_sensors: bool = True,
        split: str = "val",
        episodes_path: Path | str | None = None,
        cull_privileged: bool = True,
    ) -> None:
        """`config`: a SimConfig, its dict, or a YAML file; episodes for option-less resets come
        from `episodes`, else `episodes_path`, else the `split`'s file (read on first use).
        `cull_privileged=False` renders the privileged pass every step (same figures, slower:
        for checking the culling)."""
        self.config = _as_sim_config(config)
        self.render_sensors = render_sensors  # False: blank images (oracle / metric checks)
        self.cull_privileged = cull_privileged
        self.privileged_passes = [0, 0]  # [rendered, skipped: no goal geom could be in view]
        self.scenes_root = Path(scenes_root) if scenes_root is not None else data_root() / "scenes"
        self.episodes = list(episodes or [])
        self.episodes_path = Path(episodes_path) if episodes_path else episodes_file(split)
        self.render_mode = render_mode
        self.categories: list[str] = list(self.config.goal_categories)
        c = self.config
        self.semantic_needed = c.semantic
        self.action_space = spaces.Discrete(len(Action) if c.look_actions else int(Action.LOOK_UP))
        obs_spaces: dict[str, spaces.Space] = {
            "rgb": spaces.Box(0, 255, (c.height, c.width, 3), np.uint8),
            "depth": spaces.Box(0.0, c.max_depth, (c.height, c.width), np.float32),
            "semantic": spaces.Box(-1, np.iinfo(np.int32).max, (c.height, c.width), np.int32),
            # finite like Habitat's GPS sensor (float32 extremes): checkers reject infinite boxes
            "gps": spaces.Box(_F32.min, _F32.max, (c.gps_dimensionality,), np.float32),
            "compass": spaces.Box(-math.pi, math.pi, (1,), np.float32),
            "objectgoal": spaces.Discrete(len(self.categories)),
        }
        if c.look_actions:
            limit = math.radians(c.max_pitch_deg)
            obs_spaces["camera_pitch"] = spaces.Box(-limit, limit, (1,), np.float32)
        self.observation_space = spaces.Dict(obs_spaces)
        # reproducible by default: option-less resets before any seeded one draw from seed 0
        self._np_random, self._np_random_seed = gym.utils.seeding.np_random(0)
        self._episode_order: list[int] = []
        self._no_semantic: np.ndarray | None = None
        self.intrinsics = c.intrinsics
        self._renderer: EgoRenderer | None = None
        self._world: World | None = None
        self._scene_path: Path | None = None
        self.episode: Episode | None = None
        self._last_obs: dict[str, Any] | None = None
        self._reset_state()

    # ---- scene and episode ------------------------------------------------------------------

    def _reset_state(self) -> None:
        self.position = np.zeros(2)
        self.z = 0.0  # height of the agent's feet (the walkable surface under it)
        self.start_z = 0.0
        self.heading = 0.0
        self.start_position = np.zeros(2)
        self.start_heading = 0.0
        self.num_steps = 0
        self.num_collisions = 0
        self.path_length = 0.0
        self.stop_called = False
        self.done = False
        self.collided = False
        self._goal_tree: GoalPoints | None = None
        self._goal_field: np.ndarray | None = None
        self._d0 = 0.0
        self._previous_distance = math.inf
        self.pitch = 0.0
        self._privileged_ids: np.ndarray | None = None
        self._target_geoms: np.ndarray | None = None  # mask of the goal category's geoms

    def load_scene(self, scene_path: Path) -> World:
        """Make `scene_path` current (no-op when it already is); reuses the GL context."""
        scene_path = Path(scene_path)
        if self._world is None or self._scene_path != scene_path.resolve():
            self._world = World(scene_path, self.config)
            self._scene_path = scene_path.resolve()
            if self._renderer is None:
                c = self.config
                self._renderer = EgoRenderer(c.width, c.height, c.min_depth, c.max_depth)
            self._renderer.set_scene(self._world.scene)
        return self._world

    @property
    def world(self) -> World:
        """The current scene with its grid and geodesic caches."""
        if self._world is None:
            raise RuntimeError("no scene loaded: call reset(options={'episode': ...}) first")
        return self._world

    def _next_episode(self, reshuffle: bool) -> Episode:
        """The next episode of the seeded permutation (reading the episode file on first use)."""
        if not self.episodes:
            self.episodes = load_episodes(self.episodes_path)
            if not self.episodes:
                raise ValueError(f"{self.episodes_path}: no episodes to draw from")
        if reshuffle or not self._episode_order:
            self._episode_order = self.np_random.permutation(len(self.episodes)).tolist()
        return self.episodes[self._episode_order.pop(0)]

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, Any], dict[str, Any]]:
        """Start an episode: options['episode'] (an Episode), else the next one drawn."""
        super().reset(seed=seed)
        episode = (options or {}).get("episode")
        if episode is None:
            episode = self._next_episode(reshuffle=seed is not None)
        if episode.object_category not in self.categories:
            raise ValueError(
                f"episode {episode.episode_id!r}: object_category {episode.object_category!r} "
                f"is not in goal_categories {self.categories}"
            )
        world = self.load_scene(resolve_scene_path(self.scenes_root, episode.scene_id))
        self._reset_state()
        self.episode = episode
        self.position = np.array(episode.start_position[:2], dtype=np.float64)
        hint = float(episode.start_position[2])
        surface = world.surfaces.surface_at(*self.position, hint)
        self.z = hint if surface is None else surface
        self.start_z = self.z
        self.heading = wrap_angle(episode.start_heading)
        self.start_position = self.position.copy()
        self.start_heading = self.heading
        vps = np.concatenate([np.asarray(g.view_points, dtype=np.float64) for g in episode.goals])
        self._goal_tree = GoalPoints(vps)
        key = (
            "episode",
            episode.scene_id,
            episode.object_category,
            tuple(g.instance_id for g in episode.goals),
            len(vps),
        )
        self._goal_field = world.field_to_points(key, vps if world.num_storeys > 1 else vps[:, :2])
        self._d0 = float(episode.info.get("geodesic_distance", self._distance_to_goal()))
        self._previous_distance = self._distance_to_goal()
        scene = world.scene
        self._target_geoms = np.zeros(scene.model.ngeom, dtype=bool)
        for i in world.instances_of(episode.object_category):
            self._target_geoms[scene.instance_geoms[i]] = True
        if agent_collides(world.scene, *self.position, self.heading, self.z):
            log.warning("episode %s: start pose collides with the scene", episode.episode_id)
        obs = self._observe()
        return obs, self._info(obs)

    # ---- stepping ---------------------------------------------------------------------------

    def step(self, action: int) -> tuple[dict[str, Any], float, bool, bool, dict[str, Any]]:
        """Apply one discrete action; the reward is Habitat's (benchmarks read metrics)."""
        if self.episode is None or self.done:
            raise RuntimeError("step called on a finished or unstarted episode; call reset")
        if not self.action_space.contains(int(action)):
            raise ValueError(f"action {action!r} is not in {self.action_space}")
        action = Action(int(action))
        c = self.config
        self.collided = False
        if action == Action.STOP:
            self.stop_called = True
        elif action == Action.MOVE_FORWARD:
            x, y, z, self.collided = move_forward(
                self.world.scene,
                *self.position,
                self.heading,
                c.forward_step,
                c.collision_bisect_iters,
                self.z,
            )
            new = np.array([x, y])
            moved = float(np.linalg.norm(new - self.position))
            self.path_length += math.hypot(moved, z - self.z) if z != self.z else moved
            self.position, self.z = new, z
            self.num_collisions += int(self.collided)
        elif action == Action.TURN_LEFT:
            self.heading = wrap_angle(self.heading + c.turn_angle)
        elif action == Action.TURN_RIGHT:
            self.heading = wrap_angle(self.heading - c.turn_angle)
        else:
            tilt = math.radians(c.look_angle_deg) * (1 if action == Action.LOOK_UP else -1)
            limit = math.radians(c.max_pitch_deg)
            self.pitch = float(np.clip(self.pitch + tilt, -limit, limit))
        self.num_steps += 1
        terminated = self.stop_called
        truncated = not terminated and self.num_steps >= c.max_steps
        self.done = terminated or truncated
        if action == Action.STOP and self._last_obs is not None:  # pose unchanged: no render
            obs = {
                k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in self._last_obs.items()
            }
        else:
            obs = self._observe()
        distance = self._distance_to_goal()
        succeeded = terminated and self.is_success_pose()
        reward = objectnav_reward(c.reward, self._previous_distance, distance, succeeded)
        self._previous_distance = distance
        return obs, reward, terminated, truncated, self._info(obs, distance)

    def _observe(self) -> dict[str, Any]:
        scene = self.world.scene
        scene.set_agent_pose(*self.position, self.heading, self.z)
        c = self.config
        semantic = None
        if self.render_sensors:
            full, low = 1, c.privileged_semantic_scale
            scales = {low} | ({full} if self.semantic_needed else set())
            # the privileged pass only counts goal-category pixels: it draws only what can
            # affect them, and nothing when no such geom can be in view (culling.py)
            targets = None
            if self.cull_privileged and not (low == full and self.semantic_needed):
                targets = {low: self._target_geoms}  # (at scale 1 the observation's is whole)
            rgb, depth, sems = self._renderer.render_views(scales, self.pitch, targets)
            semantic = sems.get(full)
            self._privileged_ids = sems.get(low)
            self.privileged_passes[self._privileged_ids is None] += 1
        else:
            rgb = np.zeros((c.height, c.width, 3), np.uint8)
            depth = np.zeros((c.height, c.width), np.float32)
            self._privileged_ids = None
        if semantic is None:  # not rendered: one shared read-only "nothing" image
            if self._no_semantic is None or self._no_semantic.shape != depth.shape:
                self._no_semantic = np.full(depth.shape, -1, dtype=np.int32)
                self._no_semantic.flags.writeable = False
            semantic = self._no_semantic
        rel = self.position - self.start_position
        cs, sn = math.cos(self.start_heading), math.sin(self.start_heading)
        gps_xy = [cs * rel[0] + sn * rel[1], -sn * rel[0] + cs * rel[1]]
        if c.gps_dimensionality == 3:
            gps_xy.append(self.z - self.start_z)
        gps = np.array(gps_xy, np.float32)
        compass = np.array([wrap_angle(self.heading - self.start_heading)], np.float32)
        obs = {
            "rgb": rgb,
            "depth": depth,
            "semantic": semantic,
            "gps": gps,
            "compass": compass,
            "objectgoal": self.categories.index(self.episode.object_category),
        }
        if c.look_actions:
            obs["camera_pitch"] = np.array([self.pitch], np.float32)
        self._last_obs = obs
        return obs

    def _distance_to_goal(self) -> float:
        return self.world.geodesic(self._goal_field, self.position, self.z)

    @property
    def goal_field(self) -> np.ndarray:
        """Geodesic field (storeys, rows, cols) to this episode's goal view points (privileged:
        for oracles and failure tags)."""
        if self._goal_field is None:
            raise RuntimeError("no episode started: call reset first")
        return self._goal_field

    def _distance_to_view_point(self) -> float:
        return self._goal_tree.distance(self.position, self.z)

    @property
    def storey(self) -> int:
        """The storey the agent is on (on stairs: the nearer end)."""
        return self.world.storey_of(self.z)

    def _target_pixels(self) -> int:
        """Goal-category pixels of this frame (full-resolution units), from the privileged
        pass; 0 when it was skipped (no goal-category geom could be in view) or not run."""
        if self._privileged_ids is None:
            return 0
        visible = visible_pixels(
            self._privileged_ids,
            self.config.privileged_semantic_scale,
            self.world.scene.instance_category,
        )
        return int(visible.get(self.episode.object_category, 0))

    def _info(self, obs: dict[str, Any], distance: float | None = None) -> dict[str, Any]:
        target = self._target_pixels()
        if distance is None:
            distance = self._distance_to_goal()
        info = {
            "position": (
                float(self.position[0]),
                float(self.position[1]),
                float(self.z),
            ),
            "storey": self.storey,
            "heading": float(self.heading),
            "collided": bool(self.collided),
            "distance_to_goal": distance,
            "target_pixels": target,
            "visible_pixels": {self.episode.object_category: target} if target else {},
            "num_steps": int(self.num_steps),
            "episode_id": self.episode.episode_id,
        }
        if self.config.look_actions:
            info["camera_pitch"] = float(self.pitch)
        return info

    # ---- metrics and privileged helpers -----------------------------------------------------

    def is_success_pose(self) -> bool:
        """Whether STOP here would succeed (privileged: for the oracle and failure tags)."""
        return self._distance_to_view_point() <= self.config.success_distance

    def episode_metrics(self) -> dict[str, Any]:
        """Success, SPL, SoftSPL, DistanceToGoal and bookkeeping of the current episode."""
        d_end = self._distance_to_goal()
        success = metrics.is_success(
            self.stop_called, self._distance_to_view_point(), self.config.success_distance
        )
        return {
            "success": float(success),
            "spl": metrics.spl(success, self._d0, self.path_length),
            "soft_spl": metrics.soft_spl(self._d0, d_end, self.path_length),
            "distance_to_goal": d_end,
            "geodesic_distance": self._d0,
            "path_length": self.path_length,
            "num_steps": self.num_steps,
            "stop_called": self.stop_called,
            "num_collisions": self.num_collisions,
        }

    def agent_observation(self, obs: dict[str, Any]) -> Observation:
        """The agent's view of an observation dict (no privileged data)."""
        return Observation(
            rgb=obs["rgb"],
            depth=obs["depth"],
            semantic=obs["semantic"],
            gps=np.asarray(obs["gps"], dtype=np.float32),
            compass=float(obs["compass"][0]),
            objectgoal=self.categories[int(obs["objectgoal"])],
            intrinsics=self.intrinsics,
            camera_height=self.config.camera_height,
            semantic_categories=dict(self.world.scene.instance_category),
            camera_pitch=self.pitch,
        )

    def nearest_object(self, position_xyz: tuple[float, ...]) -> tuple[int, str, float]:
        """(instance_id, category, distance to its footprint) of the nearest object."""
        return self.world.nearest_object(np.asarray(position_xyz, dtype=np.float64))

    def geodesic_to_category(self, position_xyz: tuple[float, ...], category: str) -> float:
        """Geodesic metres from a position to the nearest view point of any instance."""
        xyz = np.asarray(position_xyz, dtype=np.float64)
        z = float(xyz[2]) if len(xyz) > 2 else None
        return self.world.geodesic(self.world.category_field(category), xyz[:2], z)

    @property
    def scene_metadata(self) -> SceneMetadata:
        """Metadata of the current scene (sidecar, or derived from the MJCF)."""
        return self.world.scene.metadata

    @property
    def navigable_grid(self) -> NavigableGrid:
        """The current scene's navigable grid (world <-> cell conversion)."""
        return self.world.grid

    def render(self) -> np.ndarray | None:
        """The last RGB frame (render_mode 'rgb_array')."""
        if self.render_mode != "rgb_array" or self._last_obs is None:
            return None
        return self._last_obs["rgb"]

    def close(self) -> None:
        """Free the renderer's scene resources and its hold on the process GL context."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self._world = None
        self._scene_path = None


def _as_sim_config(config: SimConfig | dict[str, Any] | str | Path | None) -> SimConfig:
    """A SimConfig from what `gym.make` keyword arguments can carry."""
    if config is None:
        return SimConfig()
    if isinstance(config, SimConfig):
        return config
    where = "sim config: "
    if not isinstance(config, dict):
        # the hardened YAML reader (size, encoding, alias limits)
        where = f"{config}: "
        config = load_yaml_mapping(Path(config))
    try:
        return SimConfig.model_validate(config)
    except ValidationError as exc:
        raise SimConfigError(format_validation_error(exc, where)) from None
