"""Generated houses: loadable MJCF, tagging convention, render settings, determinism, retries."""

from __future__ import annotations

import dataclasses
import json
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest

from objnav_mj.constants import TARGET_CATEGORIES
from objnav_mj.scenes import generate as gen
from objnav_mj.scenes.catalogue import BUILDERS
from objnav_mj.scenes.metadata import load_metadata, parse_object_geom_name
from objnav_mj.scenes.recipes import GENERATORS
from objnav_mj.scenes.version import GENERATOR_VERSION

SEEDS = (0, 1, 11)  # the seeds conftest's house_dir holds


def test_files_load_and_match_metadata(house_dir: Path) -> None:
    for seed in SEEDS:
        xml = house_dir / f"house_{seed}.xml"
        model = mujoco.MjModel.from_xml_path(str(xml))
        meta = load_metadata(xml.with_suffix(".json"))
        assert meta.seed == seed and meta.generator_version == GENERATOR_VERSION
        assert 100 <= model.ngeom <= 600, "a few hundred geoms keep rendering fast"
        ids = {o.instance_id: o.category for o in meta.objects}
        seen = set()
        for g in range(model.ngeom):
            name = model.geom(g).name
            parsed = parse_object_geom_name(name, set(BUILDERS))
            if parsed is None:
                assert name.startswith(("floor_", "wall_", "ceiling_")), name
                continue
            iid, cat = parsed
            assert ids[iid] == cat
            seen.add(iid)
            flat = cat == "rug"
            assert model.geom_contype[g] == (0 if flat else 1)
            assert model.geom_conaffinity[g] == (0 if flat else 1)
        assert seen == set(ids)
        assert {r.type for r in meta.rooms} >= {"bedroom", "bathroom", "kitchen", "living_room"}
        if len(meta.rooms) >= 6:
            assert "corridor" in {r.type for r in meta.rooms}


def test_objects_metadata_pose_and_aabb(house_dir: Path) -> None:
    xml = house_dir / f"house_{SEEDS[0]}.xml"
    model = mujoco.MjModel.from_xml_path(str(xml))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    meta = load_metadata(xml.with_suffix(".json"))
    rooms = meta.room_by_id()
    for obj in meta.objects:
        body = model.body(f"obj{obj.instance_id}_{obj.category}")
        assert np.allclose(data.xpos[body.id], obj.position, atol=1e-3)
        poly = np.array(rooms[obj.room_id].polygon)
        x, y = obj.position[:2]
        assert poly[:, 0].min() <= x <= poly[:, 0].max()
        assert poly[:, 1].min() <= y <= poly[:, 1].max()
        assert all(lo < hi for lo, hi in zip(obj.aabb_min, obj.aabb_max, strict=True))


def test_render_settings_are_cpu_friendly(house_dir: Path) -> None:
    root = ET.parse(house_dir / f"house_{SEEDS[0]}.xml").getroot()
    quality = root.find("visual/quality")
    assert quality is not None and quality.get("shadowsize") == "0"
    assert quality.get("offsamples") == "0"
    lights = root.findall(".//light")
    assert 1 <= len(lights) <= 8 and all(lt.get("castshadow") == "false" for lt in lights)
    floor_mats = {
        g.get("material") for g in root.iter("geom") if (g.get("name") or "").startswith("floor_")
    }
    assert len(floor_mats) >= 4, "floors differ per room"


def test_floor_and_ceiling_heights(house_dir: Path) -> None:
    model = mujoco.MjModel.from_xml_path(str(house_dir / f"house_{SEEDS[1]}.xml"))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    for g in range(model.ngeom):
        name = model.geom(g).name
        top = data.geom_xpos[g, 2] + model.geom_size[g, 2]
        bottom = data.geom_xpos[g, 2] - model.geom_size[g, 2]
        if name.startswith("floor_"):
            assert abs(top) < 1e-6
        elif name.startswith("ceiling_"):
            assert 2.4 <= bottom <= 2.8


def test_byte_identical_regeneration(tmp_path: Path, house_dir: Path) -> None:
    for seed in SEEDS[:2]:
        gen.write_house(seed, tmp_path)
        for suffix in (".xml", ".json"):
            a = (tmp_path / f"house_{seed}{suffix}").read_bytes()
            b = (house_dir / f"house_{seed}{suffix}").read_bytes()
            assert a == b, f"house_{seed}{suffix} differs between runs"


def test_different_seeds_differ(house_dir: Path) -> None:
    texts = {(house_dir / f"house_{s}.xml").read_text() for s in SEEDS}
    assert len(texts) == len(SEEDS)


def test_invalid_sample_is_redrawn_deterministically(monkeypatch: pytest.MonkeyPatch) -> None:
    recipe = GENERATORS[1]
    real = recipe.validate
    calls: list[str] = []

    def fail_first(model, meta, label):
        report = real(model, meta, label)
        calls.append(label)
        if label.endswith("attempt 0"):
            report.problems.append("forced failure")
        return report

    monkeypatch.setitem(GENERATORS, 1, dataclasses.replace(recipe, validate=fail_first))
    xml, meta = gen.generate_house(2)
    assert calls == ["house_2 attempt 0", "house_2 attempt 1"]
    monkeypatch.setitem(GENERATORS, 1, recipe)
    first, _ = gen.attempt_house(recipe, 2, 0)[:2]
    second = gen.attempt_house(recipe, 2, 1)[0]
    assert xml == second and xml != first
    again, _ = gen.generate_house(2)
    assert again == first, "without the forced failure attempt 0 is used"


def test_unrecoverable_seed_raises(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(gen, "MAX_ATTEMPTS", 2)
    monkeypatch.setattr(gen, "attempt_house", lambda recipe, seed, attempt: ("", None, ["broken"]))
    with pytest.raises(gen.GenerationError, match="seed 9"):
        gen.generate_house(9)


@pytest.mark.slow
def test_acceptance_target_presence_over_seeds() -> None:
    """Each target category in >= 80% of houses 0-29 (the benchmark script covers 0-49)."""
    seeds = range(30)
    counts = dict.fromkeys(TARGET_CATEGORIES, 0)
    for s in seeds:
        _, meta = gen.generate_house(s)
        cats = {o.category for o in meta.objects}
        for c in counts:
            counts[c] += c in cats
        if len(meta.rooms) >= 6:
            assert "corridor" in {r.type for r in meta.rooms}
    for c, n in counts.items():
        assert n / len(seeds) >= 0.8, (c, n)


def test_metadata_json_is_sorted_and_stable(house_dir: Path) -> None:
    raw = json.loads((house_dir / f"house_{SEEDS[0]}.json").read_text())
    assert list(raw) == sorted(raw)


def test_metadata_aabb_matches_geoms(house_dir: Path) -> None:
    from objnav_mj.scenes.validate import geom_names, geom_world_aabbs

    for seed in SEEDS:
        xml = house_dir / f"house_{seed}.xml"
        model = mujoco.MjModel.from_xml_path(str(xml))
        meta = load_metadata(xml.with_suffix(".json"))
        boxes = geom_world_aabbs(model)
        per: dict[int, list[int]] = {}
        for g, name in enumerate(geom_names(model)):
            parsed = parse_object_geom_name(name, set(BUILDERS))
            if parsed is not None:
                per.setdefault(parsed[0], []).append(g)
        for obj in meta.objects:
            lo = boxes[per[obj.instance_id], 0].min(axis=0)
            hi = boxes[per[obj.instance_id], 1].max(axis=0)
            assert np.allclose(lo, obj.aabb_min, atol=1e-3), obj
            assert np.allclose(hi, obj.aabb_max, atol=1e-3), obj
