"""The registered generator versions: each a recipe of stages and data (see `stages.py`).

Version strings come from `version.py` (bumped whenever a version's bytes change); adding a
version is one entry there and one `register_generator` call here.
"""

from __future__ import annotations

import numpy as np

from objnav_mj.scenes import plan_v1, plan_v2, plan_v3
from objnav_mj.scenes.catalogue import V1_CATALOGUE, V2_CATALOGUE
from objnav_mj.scenes.furnishing import furnish_plan_v1, furnish_plan_v2
from objnav_mj.scenes.mjcf import build_spec
from objnav_mj.scenes.mjcf_v2 import build_spec_v2
from objnav_mj.scenes.plan_model import FloorPlan, RoomSpans
from objnav_mj.scenes.priors import PRIORS_PATH, PRIORS_V2_PATH, PRIORS_V3_PATH
from objnav_mj.scenes.sidecar_entries import metadata_v1, metadata_v2, metadata_v3
from objnav_mj.scenes.stages import GeneratorRecipe
from objnav_mj.scenes.validate import validate_model
from objnav_mj.scenes.version import GENERATOR_VERSIONS

GENERATORS: dict[int, GeneratorRecipe] = {}
"""Generator number -> its recipe."""


def register_generator(recipe: GeneratorRecipe) -> GeneratorRecipe:
    """Add a recipe under its number (its version string must be the one `version.py` names)."""
    if recipe.number in GENERATORS:
        raise ValueError(f"generator {recipe.number} is already registered")
    if GENERATOR_VERSIONS.get(recipe.number) != recipe.version:
        raise ValueError(
            f"generator {recipe.number}: version {recipe.version!r} is not the one version.py "
            f"names ({GENERATOR_VERSIONS.get(recipe.number)!r})"
        )
    GENERATORS[recipe.number] = recipe
    return recipe


def plan_v1_stage(rng: np.random.Generator, seed: int, spans: RoomSpans) -> FloorPlan:
    """v1 plan: 4-10 rooms on one storey (the seed is not used: the stream carries it)."""
    return plan_v1.generate_floor_plan(rng, spans=spans)


def plan_v2_stage(rng: np.random.Generator, seed: int, spans: RoomSpans) -> FloorPlan:
    """v2 plan: two storeys for two seeds in five, else one."""
    return plan_v2.generate_plan_v2(rng, plan_v2.two_storey_seed(seed), spans)


def plan_v3_stage(rng: np.random.Generator, seed: int, spans: RoomSpans) -> FloorPlan:
    """v3 plan: a layout family and a storey count that follow the seed (plan_v3.py)."""
    return plan_v3.generate_plan_v3(seed, rng, spans)


register_generator(
    GeneratorRecipe(
        number=1,
        version=GENERATOR_VERSIONS[1],
        floor_plan=plan_v1_stage,
        furnish=furnish_plan_v1,
        write_mjcf=build_spec,
        metadata=metadata_v1,
        validate=validate_model,
        room_spans=plan_v1.ROOM_WIDTH,
        priors_file=PRIORS_PATH,
        catalogue=V1_CATALOGUE,
    )
)
register_generator(
    GeneratorRecipe(
        number=2,
        version=GENERATOR_VERSIONS[2],
        floor_plan=plan_v2_stage,
        furnish=furnish_plan_v2,
        write_mjcf=build_spec_v2,
        metadata=metadata_v2,
        validate=validate_model,
        room_spans=plan_v2.SPAN,
        priors_file=PRIORS_V2_PATH,
        catalogue=V2_CATALOGUE,
    )
)
register_generator(
    GeneratorRecipe(
        number=3,
        version=GENERATOR_VERSIONS[3],
        floor_plan=plan_v3_stage,
        furnish=furnish_plan_v2,
        write_mjcf=build_spec_v2,
        metadata=metadata_v3,
        validate=validate_model,
        room_spans=plan_v3.SPAN,
        priors_file=PRIORS_V3_PATH,
        catalogue=V2_CATALOGUE,
    )
)
