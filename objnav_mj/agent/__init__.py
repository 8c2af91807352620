"""The paper's navigation agent: obstacle map, frontiers, VLM value map, planner, policy.

Sees only `objnav_mj.types.Observation`; talks to a VLM only through
`objnav_mj.vlm.client.VLMClient`.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from objnav_mj.agent.config import AgentConfig, AgentConfigError, DetectorConfig
from objnav_mj.agent.detector import Detector, SemanticDetector, make_detector
from objnav_mj.agent.exploration import FrontierCost
from objnav_mj.agent.frontier_prior import load_frontier_prior
from objnav_mj.agent.policy import Agent
from objnav_mj.agent.records import StepRecord
from objnav_mj.variants import AGENT_VARIANTS

if TYPE_CHECKING:
    from objnav_mj.vlm.base import VLMBackend

__all__ = [
    "Agent",
    "AgentConfig",
    "AgentConfigError",
    "Detector",
    "DetectorConfig",
    "FrontierCost",
    "SemanticDetector",
    "StepRecord",
    "make_agent",
]


def make_agent(
    config: AgentConfig,
    vlm: VLMBackend | None = None,
    detector: Detector | None = None,
    frontier_cost: FrontierCost | None = None,
    build_images: bool | None = None,
) -> Agent:
    """Build an agent of `config.variant`; `full` needs a VLM backend, the others ignore it;
    the privileged `oracle_ranked` needs `frontier_cost` (the bench's ground truth).
    `build_images`: the VLM client's (None: only for a backend that reads images)."""
    client = None
    if AGENT_VARIANTS[config.variant].uses_vlm:
        if vlm is None:
            without = [v.name for v in AGENT_VARIANTS.values() if not v.uses_vlm]
            raise AgentConfigError(
                f"AgentConfig.variant {config.variant!r} needs a VLM backend "
                f"(e.g. vlm.backend=prior); variants {', '.join(without)} run without one"
            )
        from objnav_mj.vlm.client import VLMClient

        client = VLMClient(
            vlm,
            prompt_level=config.prompt_level,
            send_action_history=config.use_action_history,
            send_map=config.use_map_image,
            build_images=build_images,
        )
    prior = None
    if config.variant == "full" and config.exploration.frontier_prior == "learned":
        path = config.exploration.prior_model_path
        prior = load_frontier_prior(None if path is None else Path(path))
    return Agent(config, client, detector or make_detector(config.detector), frontier_cost, prior)
