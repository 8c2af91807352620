"""Furniture models: several parts in plausible proportions, varied per instance, rugs flat."""

from __future__ import annotations

import numpy as np
import pytest

from objnav_mj.constants import TARGET_CATEGORIES
from objnav_mj.scenes.catalogue import BUILDERS, build

VARIANTS = [
    ("chair", "dining"),
    ("chair", "arm"),
    ("chair", "office"),
    ("tv_monitor", "tv"),
    ("tv_monitor", "monitor"),
    ("table", "coffee"),
    ("cabinet", "tv_stand"),
    ("sink", "bathroom"),
    ("lamp", "table"),
]
# (min height, max height) of a plausible instance, metres
HEIGHTS = {
    "chair": (0.7, 1.2),
    "sofa": (0.7, 1.0),
    "bed": (0.9, 1.4),
    "toilet": (0.7, 0.9),
    "plant": (0.5, 1.9),
    "tv_monitor": (0.3, 0.9),
    "refrigerator": (1.6, 2.0),
    "wardrobe": (1.8, 2.2),
    "rug": (0.0, 0.01),
    "table": (0.35, 0.8),
}


@pytest.mark.parametrize("category", sorted(BUILDERS))
def test_every_category_builds_several_valid_parts(category: str) -> None:
    model = build(category, np.random.default_rng(1))
    assert model.category == category
    small = {"rug": 1, "mirror": 2, "vase": 1, "books": 2, "trash_can": 2}
    min_parts = small.get(category, 3)
    assert len(model.parts) >= min_parts
    names = [p.name for p in model.parts]
    assert len(set(names)) == len(names)
    assert all(n.replace("_", "").isalnum() and n.islower() for n in names)
    for p in model.parts:
        assert all(s > 0 for s in p.size), (category, p)
        assert p.kind in ("box", "cylinder", "capsule", "sphere", "ellipsoid", "lathe")
    lo, hi = model.aabb()
    if model.wall_mounted:
        assert lo[2] > 1.0, "pictures and mirrors hang above the agent's height"
    else:
        assert abs(lo[2]) < 1e-6, "models stand on the floor"
    if category in HEIGHTS:
        assert HEIGHTS[category][0] <= hi[2] <= HEIGHTS[category][1]


@pytest.mark.parametrize("category,variant", VARIANTS)
def test_variants_build(category: str, variant: str) -> None:
    model = build(category, np.random.default_rng(2), variant)
    assert model.variant == variant and len(model.parts) >= 3


@pytest.mark.parametrize("category", TARGET_CATEGORIES)
def test_instances_vary_in_size_and_colour(category: str) -> None:
    models = [build(category, np.random.default_rng(s)) for s in range(8)]
    sizes = {tuple(np.round(np.subtract(m.aabb()[1], m.aabb()[0]), 3)) for m in models}
    colours = {m.parts[0].rgba for m in models}
    assert len(sizes) >= 3 and len(colours) >= 3


def test_target_parts_as_described() -> None:
    rng = np.random.default_rng(0)
    parts = {c: {p.name for p in build(c, rng).parts} for c in TARGET_CATEGORIES}
    assert {"seat", "back", "leg0"} <= parts["chair"]
    assert {"tank", "bowl", "seat"} <= parts["toilet"]
    assert {"pot"} <= parts["plant"] and any(n.startswith("leaves") for n in parts["plant"])
    assert {"frame", "mattress", "pillow0"} <= parts["bed"]
    assert {"screen", "bezel"} <= parts["tv_monitor"]


def test_rug_is_flat_and_not_collidable() -> None:
    rug = build("rug", np.random.default_rng(0))
    assert not rug.collide and rug.height < 0.01
    assert all(build(c, np.random.default_rng(0)).collide for c in BUILDERS if c != "rug")


def test_unknown_category() -> None:
    with pytest.raises(ValueError, match="unknown furniture category 'piano'"):
        build("piano", np.random.default_rng(0))


def test_known_categories_are_the_builders_keys_plus_the_name_only_ones():
    from objnav_mj.scenes.metadata import (
        KNOWN_CATEGORIES,
        NAME_ONLY_CATEGORIES,
        category_from_name,
        known_categories,
    )

    assert KNOWN_CATEGORIES == tuple(BUILDERS) + NAME_ONLY_CATEGORIES
    assert len(set(KNOWN_CATEGORIES)) == len(KNOWN_CATEGORIES)  # no name both built and name-only
    assert KNOWN_CATEGORIES[: len(TARGET_CATEGORIES)] == TARGET_CATEGORIES
    # a built category is recognised whole, not by a shorter known prefix
    assert category_from_name("picture_frame_0_frame", known_categories()) == "picture_frame"
