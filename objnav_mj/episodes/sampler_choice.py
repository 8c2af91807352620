"""Which episode sampler a directory of scenes calls for: the one of the generator that made them.

A generated house's sidecar records its scene generator's version (`generator_version`,
e.g. "2.1.0"); its major number names the generator, and `SAMPLER_OF_GENERATOR` the episode
sampler written for its houses (sampler 1: one storey, the v1 splits; sampler 2: storeys, d0
strata, cross-storey episodes, for generator 2; sampler 3: the same rules with a farther start
visibility check, for generator 3). Scenes without a generator version
(hand-written, or metadata derived from the MJCF) take sampler 1 unless one has more than one
storey, which only sampler 2 can sample. An explicit sampler
that contradicts the scenes is refused rather than run: the v1 sampler on a two-storey house
would plan on the wrong storey's grid.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from objnav_mj.episodes.version import SAMPLER_OF_GENERATOR
from objnav_mj.errors import ObjnavError


class SamplerChoiceError(ObjnavError, ValueError):
    """The scenes call for different samplers, or not for the one asked; names the files."""


@dataclass(frozen=True)
class SceneSampling:
    """What one scene says about its sampler."""

    path: Path
    generator_version: str  # as its metadata records it ("" or free text: not generated)
    storeys: int

    @property
    def sampler(self) -> int | None:
        """The sampler of the generator that made the scene, None when no generator did."""
        major = self.generator_version.split(".", 1)[0]
        return SAMPLER_OF_GENERATOR.get(int(major)) if major.isdigit() else None


def scene_sampling(xml: Path) -> SceneSampling:
    """Read a scene's generator version and storey count (its sidecar, or derived metadata)."""
    from objnav_mj.scenes.derive import scene_metadata

    meta = scene_metadata(Path(xml))
    return SceneSampling(Path(xml), meta.generator_version, len(meta.storeys or ()) or 1)


def choose_sampler(scenes: list[SceneSampling], requested: int | None = None) -> int:
    """The sampler for these scenes (`requested` when given and consistent with them)."""
    made = [s for s in scenes if s.sampler is not None]
    versions = sorted({s.sampler for s in made})
    if len(versions) > 1:
        a = next(s for s in made if s.sampler == versions[0])
        b = next(s for s in made if s.sampler == versions[-1])
        raise SamplerChoiceError(
            f"the scenes come from different scene generators ({a.path} from "
            f"{a.generator_version}, {b.path} from {b.generator_version}); sample each "
            "generator's scenes from their own folder"
        )
    if versions and requested is not None and requested != versions[0]:
        s = made[0]
        raise SamplerChoiceError(
            f"--sampler {requested} contradicts the scenes: {s.path} comes from scene "
            f"generator {s.generator_version}, whose houses sampler {versions[0]} is for; "
            "leave --sampler out (it follows the scenes)"
        )
    chosen = requested or (versions[0] if versions else None)
    tall = next((s for s in scenes if s.storeys > 1), None)
    if chosen == 1 and tall is not None:
        raise SamplerChoiceError(
            f"sampler 1 samples one storey, but {tall.path} has {tall.storeys}; use "
            "--sampler 2 (or leave --sampler out)"
        )
    if chosen is None:
        chosen = 2 if tall is not None else 1
    return chosen
