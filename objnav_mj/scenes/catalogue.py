"""Furniture catalogues: category -> builder tables a generator recipe furnishes from.

Each generator version names its catalogue; `BUILDERS` is every category any version builds
(what the placement priors may name and what sidecar parsing recognises in geom names).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from objnav_mj.scenes.furniture import V1_BUILDERS
from objnav_mj.scenes.furniture_parts import Builder, FurnitureModel
from objnav_mj.scenes.furniture_v2 import V2_BUILDERS

V1_CATALOGUE: Mapping[str, Builder] = V1_BUILDERS
V2_CATALOGUE: Mapping[str, Builder] = {**V1_BUILDERS, **V2_BUILDERS}
"""v2 adds look-alikes and clutter to the v1 models."""
BUILDERS: Mapping[str, Builder] = V2_CATALOGUE


def build(
    category: str,
    rng: np.random.Generator,
    variant: str = "",
    catalogue: Mapping[str, Builder] = BUILDERS,
) -> FurnitureModel:
    """A new random instance of a category (and variant, '' for the default) from `catalogue`."""
    try:
        fn = catalogue[category]
    except KeyError as exc:
        raise ValueError(f"unknown furniture category {category!r}") from exc
    return fn(rng, variant) if variant else fn(rng)
