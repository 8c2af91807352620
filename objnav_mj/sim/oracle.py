"""Oracle agent: follows the geodesic shortest path with the discrete actions, then STOPs.

It reads privileged state (position, heading, the goal's geodesic field) from the env, so it
lives in `sim`, never in `agent`. Each step it evaluates the landing point of a forward step
for each reachable heading (the current one and +-k turns) and picks the one with the lowest
geodesic distance to the goal; it turns towards that heading, or moves forward if already
facing it. When the agent stands where STOP succeeds, it STOPs.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from objnav_mj.sim.env import ObjectNavEnv, wrap_angle
from objnav_mj.types import Action


class OracleAgent:
    """Shortest-path follower on the env's privileged geodesic field."""

    def __init__(self, env: ObjectNavEnv) -> None:
        self.env = env
        self._visited: dict[tuple[int, int, int], int] = {}

    def reset(self, *args: Any, **kwargs: Any) -> None:
        """Forget the previous episode (same signature shape as agents; arguments unused)."""
        self._visited = {}

    def _cost(self, xy: np.ndarray) -> float:
        env = self.env
        return env.world.geodesic(env._goal_field, xy)

    def act(self, obs: Any = None) -> Action:
        """Next action from privileged state; `obs` is ignored."""
        env = self.env
        if env.is_success_pose():
            return Action.STOP
        c = env.config
        turn = c.turn_angle
        n_turns = max(1, int(round(math.pi / turn)))
        here = self._cost(env.position)
        best: tuple[float, int] | None = None
        for k in range(-n_turns, n_turns + 1):
            heading = env.heading + k * turn
            step = np.array([math.cos(heading), math.sin(heading)]) * c.forward_step
            # sample along the step so that a path never cuts through an obstacle corner
            pts = [env.position + step * f for f in (0.5, 1.0)]
            if not all(env.world.grid.is_navigable(p)[()] for p in pts):
                continue
            cost = self._cost(pts[-1]) + 1e-3 * abs(k)
            cell = tuple(env.world.grid.world_to_cell(pts[-1])) + (k % (2 * n_turns),)
            cost += 0.05 * self._visited.get(cell, 0)
            if best is None or cost < best[0]:
                best = (cost, k)
        if best is None or (best[0] >= here and self._near_goal()):
            return Action.STOP
        k = best[1]
        if k == 0:
            key = tuple(env.world.grid.world_to_cell(env.position)) + (0,)
            self._visited[key] = self._visited.get(key, 0) + 1
            return Action.MOVE_FORWARD
        return Action.TURN_LEFT if k > 0 else Action.TURN_RIGHT

    def _near_goal(self) -> bool:
        env = self.env
        d, _ = env._goal_tree.query(env.position)
        return float(d) <= env.config.success_distance * 1.5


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


def evaluate_oracle(split: str, config: Any = None, limit: int | None = None,
                    render_sensors: bool = False) -> list[dict]:
    """Per-episode oracle metrics on a frozen split (episodes/<split>.json.gz).

    The oracle reads no images, so sensors are not rendered unless asked for.
    """
    from objnav_mj.episodes.schema import load_episodes
    from objnav_mj.paths import data_root, episodes_file
    from objnav_mj.sim.config import SimConfig

    episodes = load_episodes(episodes_file(split))[:limit]
    env = ObjectNavEnv(config or SimConfig(), scenes_root=data_root() / "scenes",
                       render_sensors=render_sensors)
    try:
        return [run_oracle_episode(env, ep) for ep in episodes]
    finally:
        env.close()


__all__ = ["OracleAgent", "evaluate_oracle", "run_oracle_episode", "wrap_angle"]
