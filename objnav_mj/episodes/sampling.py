"""Episode sampling: the registered sampler versions and the sampling of a scene directory.

A sampler version is a `SamplerRecipe`: a function sampling one house from a typed `SceneJob`
(jobs.py) and, optionally, a split-wide planner that gives each house's job its share of a plan
before the houses are sampled (v2's category and d0-strata quotas). Version 1 is
`sampling_v1.py`, version 2 `sampling_v2.py`, version 3 (the hard tier's) the v2 rules with a
farther-reaching start visibility check; a new version is a new recipe registered here.
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydantic import BaseModel

from objnav_mj.episodes import sampling_v1, sampling_v2
from objnav_mj.episodes.jobs import SceneJob
from objnav_mj.episodes.sampler_choice import choose_sampler, scene_sampling
from objnav_mj.episodes.sampling_v1 import SamplingConfig
from objnav_mj.episodes.schema import Episode
from objnav_mj.episodes.version import EPISODE_GENERATOR_VERSIONS
from objnav_mj.scenes.discover import find_scene_files
from objnav_mj.scenes.metadata import SceneFileError
from objnav_mj.seeding import stable_hash
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.world import World

HouseSampler = Callable[[World, SceneJob, np.random.Generator], list[Episode]]
"""`sample(world, job, rng)`: one house's episodes."""
SplitPlanner = Callable[[list[SceneJob], int, int, BaseModel | None], list[SceneJob]]
"""`plan(jobs, per_scene, seed, sampling)`: the jobs, each with its house's share of a plan."""


@dataclass(frozen=True)
class SamplerRecipe:
    """One episode sampler version: its number, version string and stages."""

    number: int
    version: str
    sample_house: HouseSampler
    config: type[BaseModel]
    """The sampler's config model (its defaults are the version's rules)."""
    plan_split: SplitPlanner | None = None


SAMPLERS: dict[int, SamplerRecipe] = {}
"""Sampler number (splits.yaml `episode_sampler`) -> its recipe."""


def register_sampler(recipe: SamplerRecipe) -> SamplerRecipe:
    """Add a recipe under its number (its version string must be the one `version.py` names)."""
    if recipe.number in SAMPLERS:
        raise ValueError(f"episode sampler {recipe.number} is already registered")
    if EPISODE_GENERATOR_VERSIONS.get(recipe.number) != recipe.version:
        raise ValueError(
            f"episode sampler {recipe.number}: version {recipe.version!r} is not the one "
            f"version.py names ({EPISODE_GENERATOR_VERSIONS.get(recipe.number)!r})"
        )
    SAMPLERS[recipe.number] = recipe
    return recipe


def sampler_recipe(number: int) -> SamplerRecipe:
    """The registered sampler `number` (ValueError naming the known ones otherwise)."""
    try:
        return SAMPLERS[number]
    except KeyError:
        known = ", ".join(str(n) for n in sorted(SAMPLERS))
        raise ValueError(
            f"episode sampler {number!r} does not exist (choose from {known})"
        ) from None


register_sampler(
    SamplerRecipe(1, EPISODE_GENERATOR_VERSIONS[1], sampling_v1.sample_house, SamplingConfig)
)
register_sampler(
    SamplerRecipe(
        2,
        EPISODE_GENERATOR_VERSIONS[2],
        sampling_v2.sample_house,
        sampling_v2.SamplingConfigV2,
        sampling_v2.plan_houses,
    )
)
register_sampler(
    SamplerRecipe(
        3,
        EPISODE_GENERATOR_VERSIONS[3],
        sampling_v2.sample_house,
        sampling_v2.SamplingConfigV3,
        sampling_v2.plan_houses,
    )
)


def generate_episodes_for_dir(
    scenes_dir: Path,
    per_scene: int,
    seed: int,
    config: SimConfig | None = None,
    sampling: BaseModel | None = None,
    scenes_root: Path | None = None,
    sampler: int | None = None,
    scene_id_dir: str | None = None,
    workers: int = 1,
) -> list[Episode]:
    """Episodes for every scene under a directory (subfolders too, scenes/discover.py); scene
    ids relative to `scenes_root` (or `<scene_id_dir>/<file>`: the renamed v1 splits keep
    their original ids).

    Each scene draws from `default_rng([seed, stable_hash(scene_id, "little")])`, so adding a scene
    never changes another scene's episodes. `sampler` names a registered recipe (1:
    `sampling_v1`, 2 and 3: `sampling_v2`), and `sampling` its config (None: the recipe's
    defaults); None follows the scenes' generator version, and a sampler
    that contradicts it is refused (sampler_choice.py); `workers` > 1 samples houses in parallel
    processes (same bytes).
    """
    scenes_dir = Path(scenes_dir)
    root = Path(scenes_root) if scenes_root is not None else scenes_dir.parent
    config = config or SimConfig()
    xmls = find_scene_files(scenes_dir)
    _check_unique_stems(xmls, scenes_dir)
    sampler = choose_sampler([scene_sampling(x) for x in xmls], sampler)
    recipe = sampler_recipe(sampler)
    if sampling is None:
        sampling = recipe.config()  # the version's rules, for its planner and its houses alike
    jobs = []
    for xml in xmls:
        if scene_id_dir is not None:
            scene_id = f"{scene_id_dir}/{xml.name}"
        else:
            scene_id = xml.resolve().relative_to(root.resolve()).as_posix()
        jobs.append(SceneJob(xml, scene_id, per_scene, seed, config, sampling, sampler))
    if recipe.plan_split is not None:
        jobs = recipe.plan_split(jobs, per_scene, seed, sampling)
    if workers <= 1 or len(jobs) <= 1:
        per_house = [_scene_episodes(job) for job in jobs]
    else:  # houses are independent: same episodes in any order, gathered in file order
        with ProcessPoolExecutor(max_workers=workers) as pool:
            per_house = list(pool.map(_scene_episodes, jobs))
    return [ep for eps in per_house for ep in eps]


def _check_unique_stems(xmls: list[Path], scenes_dir: Path) -> None:
    """Episode ids start with the scene file's stem: two scenes of one name would share ids."""
    seen: dict[str, Path] = {}
    for xml in xmls:
        other = seen.setdefault(xml.stem, xml)
        if other is not xml:
            raise SceneFileError(
                f"{scenes_dir}: two scenes are named {xml.name} ({other.relative_to(scenes_dir)} "
                f"and {xml.relative_to(scenes_dir)}); their episode ids would clash: rename one"
            )


def _scene_episodes(job: SceneJob) -> list[Episode]:
    """One scene's episodes (a process-pool job): the scene's own stream, then its sampler."""
    world = World(job.xml, job.config)
    rng = np.random.default_rng([job.seed, stable_hash(job.scene_id, byteorder="little")])
    return sampler_recipe(job.sampler).sample_house(world, job, rng)
