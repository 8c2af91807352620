"""Generator 3 (the hard tier): layout families from a grammar, 1-3 storeys, stairs at either
end of the main bar, rooms through rooms and loops; houses that compile fast and validate."""

from __future__ import annotations

import time
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import box
from shapely.ops import unary_union

from objnav_mj.scenes.generate import generate_house, write_house
from objnav_mj.scenes.layout_stats import house_layout, layout_summary
from objnav_mj.scenes.metadata import (
    Door,
    Layout,
    Room,
    SceneFileError,
    SceneMetadata,
    load_metadata,
)
from objnav_mj.scenes.plan_rules import HALL_TYPES, check_storeyed_plan
from objnav_mj.scenes.plan_v3 import (
    FAMILIES,
    V3_ROOMS,
    family_of,
    generate_plan_v3,
    storeys_of,
)
from objnav_mj.scenes.priors import PRIORS_V2_PATH, PRIORS_V3_PATH, load_priors
from objnav_mj.scenes.validate import validate_scene
from objnav_mj.scenes.version import GENERATOR_VERSIONS

SEEDS = range(4100, 4114)  # two of every family


@pytest.fixture(scope="module")
def plans() -> dict[int, object]:
    return {s: generate_plan_v3(s, np.random.default_rng([s, 0])) for s in SEEDS}


def test_families_and_storeys_follow_the_seed_in_fixed_shares():
    seeds = range(35)  # 7 families x 5 storey residues
    assert Counter(family_of(s) for s in seeds) == {f: 5 for f in FAMILIES}
    assert Counter(storeys_of(s) for s in seeds) == {1: 14, 2: 14, 3: 7}


def test_plans_keep_the_house_rules_and_their_recorded_layout(plans):
    for seed, plan in plans.items():
        check_storeyed_plan(plan, V3_ROOMS)
        info = plan.layout
        assert info.family == family_of(seed)
        assert plan.n_storeys == storeys_of(seed) == len(info.outlines)
        assert len(plan.stairs) == plan.n_storeys - 1
        assert plan.room(info.entrance_room).type == "entrance_hall"
        assert plan.room(info.entrance_room).storey == (1 if info.basement else 0)
        for k, outline in enumerate(info.outlines):
            shape = unary_union(
                [
                    box(r.rect.x0, r.rect.y0, r.rect.x1, r.rect.y1)
                    for r in plan.rooms
                    if r.storey == k
                ]
            )
            rect = shape.envelope.area - shape.area < 0.5
            assert rect == (outline == "rect"), (seed, k, outline)
            if outline == "courtyard":
                assert len(shape.interiors) == 1  # the court is a hole in the outline


def test_flights_stand_in_a_hall_or_living_room_and_arrive_on_a_landing(plans):
    for plan in plans.values():
        for st in plan.stairs:
            low = [r for r in plan.rooms if r.storey == st.bottom and _inside(st.rect, r.rect)]
            high = [r for r in plan.rooms if r.storey == st.bottom + 1 and _inside(st.rect, r.rect)]
            assert [r.type for r in low] in (["entrance_hall"], ["corridor"], ["living_room"])
            assert [r.type for r in high] in (["entrance_hall"], ["corridor"])
        ends = {(round(s.rect.x0 + s.rect.x1), round(s.rect.y0 + s.rect.y1)) for s in plan.stairs}
        assert len(ends) == len(plan.stairs)  # consecutive flights stand in different places


def _inside(inner, outer) -> bool:
    return (
        outer.x0 <= inner.x0
        and outer.y0 <= inner.y0
        and inner.x1 <= outer.x1
        and inner.y1 <= outer.y1
    )


def test_through_rooms_have_no_hall_door_and_some_rooms_are_through(plans):
    through = 0
    for plan in plans.values():
        for r in plan.rooms:
            n = {plan.room(i).type for i in plan.neighbours(r.id)}
            if r.type not in HALL_TYPES and not n & set(HALL_TYPES):
                through += 1
                assert n, f"room {r.id} has no door"
    assert through >= 0.2 * sum(len(p.rooms) for p in plans.values())


def test_a_house_is_deterministic_compiles_fast_and_validates(tmp_path: Path):
    seed = 4106  # a courtyard house
    t0 = time.perf_counter()
    xml = write_house(seed, tmp_path, generator_version=3)
    assert time.perf_counter() - t0 < 5.0 * 4  # generation with retries; compiling alone below
    import mujoco

    t0 = time.perf_counter()
    mujoco.MjModel.from_xml_path(str(xml))
    assert time.perf_counter() - t0 < 5.0
    report = validate_scene(xml)
    assert report.ok, report.problems
    meta = load_metadata(xml.with_suffix(".json"))
    assert meta.generator_version == GENERATOR_VERSIONS[3] and meta.layout is not None
    assert meta.layout.family == "courtyard"
    again, again_meta = generate_house(seed, 3)
    assert again == xml.read_text() and again_meta == meta
    assert {r.type for r in meta.rooms} <= {
        "living_room",
        "kitchen",
        "dining_room",
        "bedroom",
        "bathroom",
        "office",
        "corridor",
        "entrance_hall",
    }


def test_v2_sidecars_carry_no_layout(tmp_path: Path):
    xml = write_house(0, tmp_path, generator_version=2)
    assert '"layout"' not in xml.with_suffix(".json").read_text()


def _meta(rooms, doors, layout=None) -> SceneMetadata:
    return SceneMetadata(
        bounds_min=(0.0, 0.0),
        bounds_max=(12.0, 4.0),
        rooms=[
            Room(id=i, type=t, polygon=box(*r).exterior.coords[:-1])
            for i, (t, r) in enumerate(rooms)
        ],
        doors=[
            Door(id=k, room_a=a, room_b=b, p0=(0, 0), p1=(1, 0), width=1.0)
            for k, (a, b) in enumerate(doors)
        ],
        objects=[],
        layout=layout,
    )


def test_layout_figures_of_a_hand_made_house():
    # hall - bedroom - bathroom (en-suite) and hall - kitchen - dining - hall (a loop)
    rooms = [
        ("entrance_hall", (0, 0, 2, 4)),
        ("bedroom", (2, 0, 5, 4)),
        ("bathroom", (5, 0, 7, 4)),
        ("kitchen", (7, 0, 9, 4)),
        ("dining_room", (9, 0, 12, 4)),
    ]
    meta = _meta(rooms, [(0, 1), (1, 2), (0, 3), (3, 4), (4, 0)])
    h = house_layout(meta)
    assert (h.through_rooms, h.has_loop, h.entrance_depth, h.storeys) == (1, True, 2, 1)
    assert h.non_rect_storeys == 0
    tree = house_layout(
        _meta(
            rooms,
            [(0, 1), (1, 2), (2, 3), (3, 4)],
            Layout(family="x", outlines=["rect"], basement=False, entrance_room=0),
        )
    )
    assert (tree.through_rooms, tree.has_loop, tree.entrance_depth) == (3, False, 4)
    s = layout_summary([h, tree])
    assert s["loop_house_share"] == 0.5 and s["through_room_share"] == pytest.approx(4 / 10)
    assert s["plan_families"] == {"unrecorded": 1, "x": 1}
    ell = _meta([("entrance_hall", (0, 0, 4, 4)), ("bedroom", (0, 4, 2, 8))], [(0, 1)])
    assert house_layout(ell).non_rect_storeys == 1


def test_v3_priors_extend_v2s_lists(tmp_path: Path):
    v2, v3 = load_priors(PRIORS_V2_PATH), load_priors(PRIORS_V3_PATH)
    assert set(v3) == set(v2)
    rarer = {"plant", "chair", "tv_monitor"}  # v3's scale_prob: rarer goals, same rooms
    for room, prior in v2.items():
        head = v3[room].objects[: len(prior.objects)]
        for a, b in zip(head, prior.objects, strict=True):
            assert a.model_copy(update={"prob": b.prob}) == b
            assert a.prob < b.prob if a.category in rarer else a.prob == b.prob
        assert len(v3[room].objects) > len(prior.objects)
    bad = tmp_path / "p.yaml"
    bad.write_text("extends: ../priors_v2.yaml\n")
    with pytest.raises(SceneFileError, match="is not a file name"):
        load_priors(bad)
    for scale, match in (
        ("{nope: 0.5}", "unknown category 'nope'"),
        ("{plant: 1.5}", "plant: 1.5 is not in"),
        ("{plant: yes}", "plant: True is not a number"),
        ("[plant]", "must map category"),
    ):
        bad.write_text(f"scale_prob: {scale}\noffice:\n  objects: []\n")
        with pytest.raises(SceneFileError, match=match):
            load_priors(bad)
    dangling = tmp_path / "q.yaml"
    (tmp_path / "base.yaml").write_text("office:\n  objects: []\n")
    entry = "{category: books, place: ontop, anchor: desk}"
    dangling.write_text(f"extends: base.yaml\noffice:\n  objects:\n    - {entry}\n")
    with pytest.raises(SceneFileError, match="anchor 'desk'"):
        load_priors(dangling)


def test_a_side_flight_keeps_clear_of_the_walls_doorways():
    from objnav_mj.scenes.plan_model import FloorPlanError, Rect
    from objnav_mj.scenes.stairs import DOORWAY_GAP, side_flight

    hall = Rect(0.0, 0.0, 3.0, 14.0)
    for seed in range(20):
        f = side_flight(hall, "e", "+y", np.random.default_rng(seed), 0, 0, [(4.0, 4.8)])
        assert f.rect.x1 == pytest.approx(3.0 - 0.07) and f.rail_side == "w"
        assert f.rect.y0 >= 4.8 + DOORWAY_GAP - 1e-6  # the only room is beyond the doorway
        assert f.rect.y1 <= 14.0 - 1.4 + 1e-6
    with pytest.raises(FloorPlanError, match="meets a doorway"):
        side_flight(hall, "w", "-y", np.random.default_rng(0), 0, 0, [(2.0, 2.8), (6.5, 7.3)])
