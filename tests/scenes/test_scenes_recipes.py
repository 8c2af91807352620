"""Generator and sampler versions are registered recipes: a new version is a new recipe made of
existing stages, with no module copied."""

from __future__ import annotations

import dataclasses

import pytest

from objnav_mj.episodes.sampling import SAMPLERS, sampler_recipe
from objnav_mj.episodes.version import EPISODE_GENERATOR_VERSIONS
from objnav_mj.scenes import generate as gen
from objnav_mj.scenes import recipes
from objnav_mj.scenes.version import GENERATOR_VERSIONS


def test_every_version_string_has_its_recipe():
    assert sorted(recipes.GENERATORS) == sorted(GENERATOR_VERSIONS)
    assert all(r.version == GENERATOR_VERSIONS[n] for n, r in recipes.GENERATORS.items())
    assert sorted(SAMPLERS) == sorted(EPISODE_GENERATOR_VERSIONS)


def test_a_recipe_must_match_its_version_string_and_number_once():
    v2 = recipes.GENERATORS[2]
    with pytest.raises(ValueError, match="already registered"):
        recipes.register_generator(v2)
    with pytest.raises(ValueError, match="not the one version.py names"):
        recipes.register_generator(dataclasses.replace(v2, number=7, version="7.0.0"))
    assert 7 not in recipes.GENERATORS


def test_an_unknown_sampler_names_the_registered_ones():
    known = r"\(choose from 1, 2, 3\)"
    with pytest.raises(ValueError, match=r"episode sampler 5 does not exist " + known):
        sampler_recipe(5)


def test_a_new_version_is_a_recipe_of_existing_stages(monkeypatch: pytest.MonkeyPatch) -> None:
    # v1's one-storey plan, furnished and written by v2's stages with v2's priors and catalogue
    v1, v2 = recipes.GENERATORS[1], recipes.GENERATORS[2]
    mixed = dataclasses.replace(
        v2, number=9, version="9.0.0-test", floor_plan=v1.floor_plan, room_spans=v1.room_spans
    )
    monkeypatch.setitem(GENERATOR_VERSIONS, 9, mixed.version)
    monkeypatch.setitem(recipes.GENERATORS, 9, mixed)
    xml, meta = gen.generate_house(5, generator_version=9)
    plain, plain_meta = gen.generate_house(5, generator_version=1)
    assert meta.generator_version == "9.0.0-test"
    assert [r.polygon for r in meta.rooms] == [r.polygon for r in plain_meta.rooms]
    assert "floor_s0_r0" in xml and "floor_s0_r0" not in plain  # v2's writer, v1's plan
    v2_only = {"armchair", "bench", "stool", "vase", "books", "trash_can", "picture_frame"}
    assert {o.category for o in meta.objects} & v2_only
    assert not {o.category for o in plain_meta.objects} & v2_only
