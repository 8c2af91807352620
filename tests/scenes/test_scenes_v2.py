"""Generator version 2: conventions of the files, stairs, storeys, plan rules, determinism."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from objnav_mj.cli import main as cli
from objnav_mj.constants import MAX_STEP_UP, STOREY_HEIGHT
from objnav_mj.mj import mujoco
from objnav_mj.scenes.generate import GeneratorVersionError, generate_house, write_house
from objnav_mj.scenes.metadata import load_metadata
from objnav_mj.scenes.plan_rules import check_plan_v2
from objnav_mj.scenes.plan_v2 import generate_plan_v2, two_storey_seed
from objnav_mj.scenes.validate import geom_names, geom_world_aabbs, validate_scene
from objnav_mj.scenes.version import GENERATOR_VERSIONS

TWO_STOREY_SEED = 3  # seeds s with s % 5 in (1, 3) are two-storey houses
ONE_STOREY_SEED = 0


@pytest.fixture(scope="module")
def v2_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("houses_v2")
    for seed in (ONE_STOREY_SEED, TWO_STOREY_SEED):
        write_house(seed, out, generator_version=2)
    return out


def test_v2_houses_validate_from_disk(v2_dir: Path) -> None:
    for xml in sorted(v2_dir.glob("*.xml")):
        report = validate_scene(xml)
        assert report.ok, report.problems


def test_v2_sidecar_has_storeys_stairs_and_storey_per_item(v2_dir: Path) -> None:
    meta = load_metadata(v2_dir / f"house_{TWO_STOREY_SEED}.json")
    assert meta.generator_version == GENERATOR_VERSIONS[2]
    assert [(s.index, s.floor_z) for s in meta.storeys] == [(0, 0.0), (1, STOREY_HEIGHT)]
    assert len(meta.stairs) == 1 and meta.stairs[0].bottom_storey == 0
    assert meta.stairs[0].top_storey == 1 and len(meta.stairs[0].footprint) == 4
    assert {r.storey for r in meta.rooms} == {0, 1}
    rooms = meta.room_by_id()
    for obj in meta.objects:
        assert obj.storey == rooms[obj.room_id].storey
        assert obj.aabb_min[2] >= obj.storey * STOREY_HEIGHT - 1e-6
    # bedrooms upstairs, kitchen and living room downstairs
    types = {(r.type, r.storey) for r in meta.rooms}
    assert ("kitchen", 0) in types and ("living_room", 0) in types
    assert ("bedroom", 1) in types and ("kitchen", 1) not in types
    one = json.loads((v2_dir / f"house_{ONE_STOREY_SEED}.json").read_text())
    assert one["storeys"] == [{"floor_z": 0.0, "index": 0}] and one["stairs"] == []


def test_v2_geom_names_follow_the_conventions(v2_dir: Path) -> None:
    model = mujoco.MjModel.from_xml_path(str(v2_dir / f"house_{TWO_STOREY_SEED}.xml"))
    names = geom_names(model)
    pattern = re.compile(
        r"^(floor_s\d+_|ceiling_s\d+_|wall_|door_\d+_leaf$|stairs_\d+_(tread_\d+|landing|rail_\d+)$"
        r"|obj\d+_[a-z])"
    )
    bad = [n for n in names if not pattern.match(n)]
    assert not bad, bad[:5]
    assert any(n.startswith("floor_s1_") for n in names)
    assert sum(n.startswith("door_") for n in names) >= 5
    aabbs = geom_world_aabbs(model)
    upper = [aabbs[i] for i, n in enumerate(names) if n.startswith("floor_s1_")]
    assert all(abs(b[1, 2] - STOREY_HEIGHT) < 1e-6 for b in upper)


def test_stairs_are_climbable_and_railed(v2_dir: Path) -> None:
    model = mujoco.MjModel.from_xml_path(str(v2_dir / f"house_{TWO_STOREY_SEED}.xml"))
    names = geom_names(model)
    aabbs = geom_world_aabbs(model)
    steps = sorted(
        (aabbs[i] for i, n in enumerate(names) if re.match(r"stairs_0_(tread_\d+|landing)$", n)),
        key=lambda b: b[1, 2],
    )
    tops = [0.0] + [float(b[1, 2]) for b in steps] + [STOREY_HEIGHT]
    risers = np.diff(tops)
    assert risers.max() <= 0.18 + 1e-6 and risers.max() <= MAX_STEP_UP and risers.min() > 0.1
    extents = np.array([b[1, :2] - b[0, :2] for b in steps])
    assert extents.min(axis=1).min() >= 0.28 - 1e-6  # tread depth
    assert extents.max(axis=1).min() >= 0.9  # width
    assert sum(n.startswith("stairs_0_rail") for n in names) >= 3
    # the upper slab is open over the flight: no floor_s1 geom covers the stairs' middle
    mid = (steps[len(steps) // 2][0] + steps[len(steps) // 2][1]) / 2
    for i, n in enumerate(names):
        if n.startswith(("floor_s1_", "ceiling_s0_")):
            lo, hi = aabbs[i]
            assert not (lo[0] < mid[0] < hi[0] and lo[1] < mid[1] < hi[1]), n


def test_validate_reports_a_riser_too_high(v2_dir: Path, tmp_path: Path) -> None:
    src = v2_dir / f"house_{TWO_STOREY_SEED}.xml"
    spec = mujoco.MjSpec.from_file(str(src))
    tread = spec.geom("stairs_0_tread_3")
    tread.size = [tread.size[0], tread.size[1], tread.size[2] + 0.15]
    tread.pos = [tread.pos[0], tread.pos[1], tread.pos[2] + 0.15]
    broken = tmp_path / "house_broken.xml"
    broken.write_text(spec.to_xml())
    broken.with_suffix(".json").write_bytes(src.with_suffix(".json").read_bytes())
    report = validate_scene(broken)
    assert any("riser" in p for p in report.problems), report.problems


def test_v2_generation_is_deterministic_and_v1_is_the_default() -> None:
    xml_a, meta_a = generate_house(TWO_STOREY_SEED, generator_version=2)
    xml_b, meta_b = generate_house(TWO_STOREY_SEED, generator_version=2)
    assert xml_a == xml_b and meta_a == meta_b
    _, meta_v1 = generate_house(TWO_STOREY_SEED)
    assert meta_v1.generator_version == GENERATOR_VERSIONS[1] and meta_v1.storeys is None


def test_two_storey_share_is_stratified_by_seed() -> None:
    assert [two_storey_seed(s) for s in range(10)] == [False, True, False, True, False] * 2
    assert sum(two_storey_seed(s) for s in range(1000, 1063)) / 63 == pytest.approx(0.4, abs=0.02)
    for seed in (1, 2):
        plan = generate_plan_v2(np.random.default_rng([seed, 0]), two_storey_seed(seed))
        assert plan.n_storeys == (2 if two_storey_seed(seed) else 1)


def test_unknown_generator_version_is_a_one_line_error(tmp_path: Path) -> None:
    with pytest.raises(GeneratorVersionError, match="does not exist"):
        generate_house(0, generator_version=4)
    res = CliRunner().invoke(
        cli,
        ["generate", "scenes", "--seeds", "0", "--out", str(tmp_path), "--generator-version", "4"],
    )
    assert res.exit_code == 2 and "generator-version" in res.output
    assert not list(tmp_path.glob("*.xml"))


@pytest.mark.parametrize("seed", range(30))
def test_v2_plans_keep_the_house_rules(seed: int) -> None:
    plan = generate_plan_v2(np.random.default_rng([seed, 0]))
    check_plan_v2(plan)
    assert 10 <= len(plan.rooms) <= 16
    assert all(d.width >= 0.8 - 1e-6 for d in plan.doors)
    halls = [r for r in plan.rooms if r.type in ("corridor", "entrance_hall")]
    assert max(len(plan.neighbours(h.id)) for h in halls) >= 3
    assert sum(r.type == "entrance_hall" for r in plan.rooms) == 1
    if plan.n_storeys == 2:
        beds = [r.storey for r in plan.rooms if r.type in ("bedroom", "bathroom")]
        assert sum(beds) > len(beds) / 2  # mostly upstairs
        assert len(plan.stairs) == 1


def test_v2_plans_have_l_shapes_open_plan_and_leaves() -> None:
    plans = [generate_plan_v2(np.random.default_rng([s, 0])) for s in range(20)]
    assert sum(any(r.extra and r.type not in ("corridor",) for r in p.rooms) for p in plans) >= 5
    assert sum(any(d.open_plan for d in p.doors) for p in plans) >= 10
    assert all(sum(d.leaf is not None for d in p.doors) >= 4 for p in plans)
    angles = [abs(d.leaf.direction) for p in plans for d in p.doors if d.leaf is not None]
    assert np.std(np.mod(angles, np.pi / 2)) > 0.2  # leaves stand at varied angles
    polys = [r.polygon() for p in plans for r in p.rooms if r.extra]
    assert any(len(poly) == 6 for poly in polys)  # L-shaped outlines


def test_v2_has_tucked_chairs_look_alikes_and_revolved_meshes(v2_dir: Path) -> None:
    xml = v2_dir / f"house_{TWO_STOREY_SEED}.xml"
    meta = load_metadata(xml.with_suffix(".json"))
    cats = {o.category for o in meta.objects}
    assert {"armchair", "picture_frame", "mirror", "sink"} <= cats
    assert len(meta.objects) >= 80

    def overlap(a: object, b: object) -> float:
        return min(
            min(a.aabb_max[k], b.aabb_max[k]) - max(a.aabb_min[k], b.aabb_min[k]) for k in (0, 1)
        )

    tables = [o for o in meta.objects if o.category == "table"]
    tucked = [
        c
        for c in meta.objects
        if c.category == "chair" and any(overlap(c, t) > 0.05 for t in tables)
    ]
    assert tucked, "some chairs stand partly under a table"
    model = mujoco.MjModel.from_xml_path(str(xml))
    assert model.nmesh >= 3
    names = geom_names(model)
    aabbs = geom_world_aabbs(model)
    by_id = meta.object_by_id()
    for g in range(model.ngeom):
        if model.geom_type[g] != mujoco.mjtGeom.mjGEOM_MESH:
            continue
        iid = int(re.match(r"obj(\d+)_", names[g]).group(1))
        obj = by_id[iid]
        assert np.all(aabbs[g, 0] >= np.array(obj.aabb_min) - 1e-3), names[g]
        assert np.all(aabbs[g, 1] <= np.array(obj.aabb_max) + 1e-3), names[g]
