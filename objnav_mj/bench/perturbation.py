"""A stand-in for another CPU: the last-bit differences another machine's kernels make.

The learned detector's logits come out of onnxruntime a few ulps apart on another CPU, and a
depth computed elsewhere could differ by one float32 ulp. `Perturbation` makes both happen on
this machine, seeded: the logits multiplied by 1 +- `logit_relative` inside the detector's
graph (`LogitNoise`) and every valid depth pixel moved one ulp up or down (`np.nextafter`)
before the agent sees it. An episode's record that changes under it depends on last bits,
which is what the determinism test (tests/bench/test_bench_perturbation.py) rules out.
Only tests build one; a run's config has no field for it.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from objnav_mj.agent.config import DetectorConfig
from objnav_mj.agent.detector import Detector
from objnav_mj.types import Observation


@dataclass(frozen=True)
class Perturbation:
    """How far from this machine's arithmetic to step, and the seed of the signs."""

    logit_relative: float = 1e-6
    depth_ulp: bool = True
    seed: int = 0

    def _key(self, episode_seed: int) -> int:
        """One seed per (perturbation seed, episode): each episode gets its own signs."""
        return int(np.random.SeedSequence([self.seed, episode_seed]).generate_state(1)[0])

    def detector(self, config: DetectorConfig, episode_seed: int) -> Detector | None:
        """The learned detector with noisy logits (None for the semantic ones: built as
        configured, they have no logits)."""
        if config.kind != "learned" or not self.logit_relative:
            return None
        from pathlib import Path

        from objnav_mj.agent.learned_detector import LearnedDetector, LogitNoise

        path = None if config.model_path is None else Path(config.model_path)
        noise = LogitNoise(self.logit_relative, self._key(episode_seed))
        return LearnedDetector(path, logit_noise=noise)

    def observation(self, obs: Observation, episode_seed: int, step: int) -> Observation:
        """`obs` with each valid depth pixel one float32 ulp up or down (0 = invalid stays)."""
        if not self.depth_ulp:
            return obs
        rng = np.random.default_rng([self._key(episode_seed), step])
        depth = np.asarray(obs.depth, np.float32)
        toward = np.where(rng.integers(0, 2, size=depth.shape) == 1, np.inf, -np.inf)
        moved = np.nextafter(depth, toward.astype(np.float32))
        return dataclasses.replace(obs, depth=np.where(depth > 0, moved, depth))
