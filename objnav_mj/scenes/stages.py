"""The stages of house generation and the recipe that names them.

A house is made in stages, each behind one small interface:

- floor plan (`plan_v1.py`, `plan_v2.py`, `plan_v3.py`): rooms, and within the same redraw
  loop and random stream, their openings and doors (`openings.py`, `plan_v3_doors.py`) and
  stairs (`stairs.py`);
- furnishing (`furnishing.py`, `placement.py`): objects from the priors and the catalogue;
- walls and MJCF writing (`walls.py`, `mjcf.py`, `mjcf_v2.py` on `mjcf_parts.py`);
- metadata (`sidecar_entries.py`): the sidecar the benchmark reads;
- validation (`validate.py`): the checks every house must pass, else it is redrawn.

A generator version is a `GeneratorRecipe`: its stages and its data (room spans, priors file,
furniture catalogue). A new version is a new recipe in `recipes.py`, reusing or adding stages.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from objnav_mj.mj import mujoco
from objnav_mj.scenes.furniture_parts import Builder
from objnav_mj.scenes.metadata import SceneMetadata
from objnav_mj.scenes.placement import ObjectInstance
from objnav_mj.scenes.plan_model import FloorPlan, RoomSpans
from objnav_mj.scenes.priors import RoomPrior, cached_priors
from objnav_mj.scenes.validate import ValidationReport


class FloorPlanStage(Protocol):
    """Seed `seed`'s plan from `rng` (the attempt's stream), rooms sized from `spans`."""

    def __call__(self, rng: np.random.Generator, seed: int, spans: RoomSpans) -> FloorPlan: ...


class FurnishStage(Protocol):
    """The plan's objects, numbered from 1 (per-room streams derived from seed and attempt)."""

    def __call__(
        self,
        plan: FloorPlan,
        seed: int,
        attempt: int,
        priors: Mapping[str, RoomPrior],
        catalogue: Mapping[str, Builder],
    ) -> list[ObjectInstance]: ...


class MjcfStage(Protocol):
    """The MjSpec of the furnished plan (`rng` picks looks and light levels)."""

    def __call__(
        self,
        plan: FloorPlan,
        objects: list[ObjectInstance],
        rng: np.random.Generator,
        name: str,
    ) -> mujoco.MjSpec: ...


class MetadataStage(Protocol):
    """The sidecar of the house, stamped with the generator's `version` string."""

    def __call__(
        self, version: str, seed: int, plan: FloorPlan, objects: list[ObjectInstance]
    ) -> SceneMetadata: ...


class ValidateStage(Protocol):
    """The problems of a compiled house (an empty list: the house is kept)."""

    def __call__(
        self, model: mujoco.MjModel, meta: SceneMetadata, label: str
    ) -> ValidationReport: ...


@dataclass(frozen=True)
class GeneratorRecipe:
    """One generator version: its number and version string, its stages and its data."""

    number: int
    version: str
    floor_plan: FloorPlanStage
    furnish: FurnishStage
    write_mjcf: MjcfStage
    metadata: MetadataStage
    validate: ValidateStage
    room_spans: RoomSpans
    priors_file: Path
    catalogue: Mapping[str, Builder]

    def priors(self) -> dict[str, RoomPrior]:
        """The recipe's placement priors (read once per process)."""
        return cached_priors(self.priors_file)
