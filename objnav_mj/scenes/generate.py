"""House generation: a generator version's recipe run stage by stage (floor plan ->
furnishing -> MJCF -> metadata -> validation), resampled until valid.

`generate_house(seed, generator_version)` is a pure function of the seed and the version: attempt
k uses `numpy.random.default_rng([seed, k])` (and per-room streams derived from it), so retries
are deterministic too. The recipes are in `recipes.py`, their stages described in `stages.py`.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np

from objnav_mj.errors import ObjnavError
from objnav_mj.mj import mujoco
from objnav_mj.scenes.metadata import SceneMetadata, save_metadata
from objnav_mj.scenes.recipes import GENERATORS
from objnav_mj.scenes.stages import GeneratorRecipe
from objnav_mj.scenes.version import GENERATOR_VERSIONS

log = logging.getLogger(__name__)
MAX_ATTEMPTS = 20


class GenerationError(ObjnavError, RuntimeError):
    """No valid house came out of MAX_ATTEMPTS tries for a seed."""


class GeneratorVersionError(ObjnavError, ValueError):
    """A generator version that does not exist was asked for."""


def attempt_house(
    recipe: GeneratorRecipe, seed: int, attempt: int
) -> tuple[str, SceneMetadata, list[str]]:
    """One deterministic sample of `recipe` for (seed, attempt): MJCF text, metadata and
    validation problems. The plan draws from `default_rng([seed, attempt])`, the looks and
    lights from `default_rng([seed, attempt, 999])`."""
    rng = np.random.default_rng([seed, attempt])
    plan = recipe.floor_plan(rng, seed, recipe.room_spans)
    instances = recipe.furnish(plan, seed, attempt, recipe.priors(), recipe.catalogue)
    style_rng = np.random.default_rng([seed, attempt, 999])
    spec = recipe.write_mjcf(plan, instances, style_rng, f"house_{seed}")
    xml = spec.to_xml()
    meta = recipe.metadata(recipe.version, seed, plan, instances)
    model = mujoco.MjModel.from_xml_string(xml)
    report = recipe.validate(model, meta, f"house_{seed} attempt {attempt}")
    return xml, meta, report.problems


def check_generator_version(version: int) -> int:
    """`version` if a generator of that number exists, else GeneratorVersionError."""
    if version not in GENERATOR_VERSIONS or version not in GENERATORS:
        raise GeneratorVersionError(
            f"generator version {version!r} does not exist (choose from "
            f"{', '.join(str(v) for v in sorted(GENERATOR_VERSIONS))})"
        )
    return version


def generate_house(seed: int, generator_version: int = 1) -> tuple[str, SceneMetadata]:
    """MJCF text and metadata of house `seed` by generator `generator_version` (a registered
    recipe); invalid samples are redrawn deterministically."""
    if seed < 0:
        raise ValueError(f"seed must be non-negative, got {seed}")
    recipe = GENERATORS[check_generator_version(generator_version)]
    problems: list[str] = []
    for attempt in range(MAX_ATTEMPTS):
        xml, meta, problems = attempt_house(recipe, seed, attempt)
        if not problems:
            return xml, meta
        log.info("house %d attempt %d invalid: %s", seed, attempt, "; ".join(problems[:3]))
    raise GenerationError(f"seed {seed}: no valid house in {MAX_ATTEMPTS} attempts: {problems[:3]}")


def write_house(seed: int, out_dir: Path, generator_version: int = 1) -> Path:
    """Write DIR/house_<seed>.xml and .json by generator `generator_version`; returns the XML
    path (the splits code calls this with the version its split names)."""
    out_dir = Path(out_dir)
    xml, meta = generate_house(seed, generator_version)
    out_dir.mkdir(parents=True, exist_ok=True)
    xml_path = out_dir / f"house_{seed}.xml"
    xml_path.write_text(xml)
    save_metadata(meta, xml_path.with_suffix(".json"))
    return xml_path
