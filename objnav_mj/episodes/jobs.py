"""One house's sampling job: everything a sampler version needs to sample a house, on its own
and in another process (a job is plain, picklable data)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from pydantic import BaseModel

from objnav_mj.sim.config import SimConfig


@dataclass(frozen=True)
class HousePlan:
    """A house's share of a split-wide plan (sampler v2): one category per episode, the
    categories by planned share smallest first (the off-plan fallback order), and the d0
    strata (indices into the sampling config's strata; None: the house cycles over them)."""

    categories: list[str]
    rarest_first: list[str]
    strata: list[int] | None = None


@dataclass(frozen=True)
class SceneJob:
    """Sample `per_scene` episodes in the scene `xml` (named `scene_id` in the episode file) with
    sampler `sampler`; `sampling` is that sampler's config (None: its defaults)."""

    xml: Path
    scene_id: str
    per_scene: int
    seed: int
    config: SimConfig
    sampling: BaseModel | None
    sampler: int
    plan: HousePlan | None = None
