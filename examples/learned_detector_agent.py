"""A custom agent on the benchmark's learned RGB-D detector, the one the built-in agents use.

    objnav-bench run --split mini --agent examples.learned_detector_agent:make_agent

It is `depth_wanderer.py` with one change: its detector is
`make_detector(DetectorConfig())` (kind `learned`: the packaged ONNX net on RGB and depth)
instead of the semantic sensor, loaded once per worker process. That net never reads
`obs.semantic`, so the agent declares `needs_semantic = False` and the simulator skips the
semantic render pass (about the cost of the RGB-D frame) on every step.
"""

from __future__ import annotations

from functools import cache

from examples.depth_wanderer import DepthWanderer
from objnav_mj.agent import Detector, DetectorConfig, make_detector


@cache
def learned_detector() -> Detector:
    """The packaged learned detector (one ONNX session per process, shared by episodes)."""
    return make_detector(DetectorConfig(kind="learned"))


class LearnedWanderer(DepthWanderer):
    """The depth wanderer seeing objects through the learned detector."""

    needs_semantic = False  # RGB-D only: no semantic pass

    def make_detector(self) -> Detector:
        """The learned RGB-D detector instead of the semantic sensor."""
        return learned_detector()


def make_agent() -> LearnedWanderer:
    """The factory `objnav-bench run --agent examples.learned_detector_agent:make_agent` calls."""
    return LearnedWanderer()
