"""Oracle agent: follows the geodesic shortest path with the discrete actions, then STOPs.

It reads privileged state (position, heading, the goal's geodesic field and view points) from
the env, so it lives in `sim`, never in `agent`. It plans with A* over the agent's own action
lattice (position, heading index) - MOVE_FORWARD lands where the env would put it, turns
change the heading index - using the navigable grid (conservative with respect to MuJoCo's
collision test) for valid moves and the geodesic field as the heuristic. The goal is any pose
within the success distance of a goal view point. If an executed step ends somewhere else
than planned (a collision), it replans from where the agent really is. In scenes with storeys
a state also carries the height of the agent's feet: MOVE_FORWARD lands on the surface the
env would put it on (`SurfaceMap.surface_at`) and must be navigable on that storey's grid.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from objnav_mj.sim.action_lattice import plan_actions
from objnav_mj.sim.env import ObjectNavEnv
from objnav_mj.types import Action


class OracleAgent:
    """Shortest-path follower on the env's privileged state."""

    needs_semantic = False  # it never looks at observations

    def __init__(self, env: ObjectNavEnv) -> None:
        self.env = env
        self._plan: list[tuple[Action, tuple[float, float, float], float]] = []

    def reset(self, *args: Any, **kwargs: Any) -> None:
        """Forget the previous plan (same call shape as agents; arguments unused)."""
        self._plan = []

    def act(self, obs: Any = None) -> Action:
        """Next action from privileged state; `obs` is ignored."""
        env = self.env
        if env.is_success_pose():
            return Action.STOP
        if self._plan:
            # drop the step just executed if the agent is where the plan put it
            _, expect_xyz, expect_h = self._plan[0]
            if (
                np.allclose(env.position, expect_xyz[:2], atol=1e-6)
                and abs(env.z - expect_xyz[2]) < 1e-6
                and abs(math.remainder(env.heading - expect_h, 2 * math.pi)) < 1e-6
            ):
                self._plan.pop(0)
            else:
                self._plan = []
        if not self._plan:
            self._plan = self._search()
            if not self._plan:
                return Action.STOP  # no path: give up where we are
        return self._plan[0][0]

    def _search(self) -> list[tuple[Action, tuple[float, float], float]]:
        env = self.env
        return plan_actions(
            env.world,
            env._goal_field,
            env._goal_tree,
            env.position,
            env.heading,
            env.config,
            env.z,
        )


def run_oracle_episode(env: ObjectNavEnv, episode: Any, seed: int = 0) -> dict[str, Any]:
    """Reset on an episode, run the oracle to the end, return `env.episode_metrics()`."""
    agent = OracleAgent(env)
    obs, _ = env.reset(seed=seed, options={"episode": episode})
    agent.reset()
    done = False
    while not done:
        obs, _, terminated, truncated, _ = env.step(agent.act(obs))
        done = terminated or truncated
    out = env.episode_metrics()
    out["episode_id"] = episode.episode_id
    return out


def evaluate_oracle(
    split: str,
    config: Any = None,
    limit: int | None = None,
    render_sensors: bool = False,
    root: Path | None = None,
) -> list[dict]:
    """Per-episode oracle metrics on a frozen split (episodes/<split>.json.gz under root).

    The oracle reads no images, so sensors are not rendered unless asked for.
    """
    from objnav_mj.episodes.schema import load_episodes
    from objnav_mj.paths import data_root
    from objnav_mj.sim.config import SimConfig

    base = Path(root) if root is not None else data_root()
    episodes = load_episodes(base / "episodes" / f"{split}.json.gz")[:limit]
    env = ObjectNavEnv(
        config or SimConfig(), scenes_root=base / "scenes", render_sensors=render_sensors
    )
    try:
        return [run_oracle_episode(env, ep) for ep in episodes]
    finally:
        env.close()
