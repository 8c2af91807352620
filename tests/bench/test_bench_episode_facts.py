"""Ground-truth facts the runner derives from scene metadata: nearest object, goal room, seeds."""

from __future__ import annotations

from objnav_mj.bench.episode import episode_seed, goal_room_type, nearest_standing_object
from objnav_mj.episodes.schema import Episode, Goal
from objnav_mj.scenes.metadata import Room, SceneMetadata, SceneObject


def obj(iid: int, cat: str, room: int, lo: tuple, hi: tuple) -> SceneObject:
    centre = tuple((a + b) / 2 for a, b in zip(lo, hi, strict=True))
    return SceneObject(
        instance_id=iid,
        category=cat,
        room_id=room,
        position=centre,
        yaw=0.0,
        aabb_min=lo,
        aabb_max=hi,
    )


META = SceneMetadata(
    bounds_min=(0, 0),
    bounds_max=(10, 5),
    rooms=[
        Room(id=0, type="bedroom", polygon=[(0, 0), (5, 0), (5, 5), (0, 5)]),
        Room(id=1, type="living_room", polygon=[(5, 0), (10, 0), (10, 5), (5, 5)]),
    ],
    objects=[
        obj(1, "rug", 0, (1.0, 1.0, 0.0), (3.0, 3.0, 0.02)),
        obj(2, "chair", 0, (3.5, 1.5, 0.0), (4.0, 2.0, 0.9)),
        obj(3, "chair", 1, (8.0, 1.0, 0.0), (8.5, 1.5, 0.9)),
    ],
)


def test_nearest_object_skips_flat_floor_objects():
    got = nearest_standing_object(META, (2.0, 2.0), min_height=0.15)
    assert got is not None and got[0] == "chair" and abs(got[1] - 1.5) < 1e-9
    rug = nearest_standing_object(META, (2.0, 2.0), min_height=0.0)
    assert rug == ("rug", 0.0)


def test_goal_room_is_the_room_of_the_goal_nearest_to_the_start():
    ep = Episode(
        episode_id="e",
        scene_id="s.xml",
        start_position=(9.0, 4.0, 0.0),
        start_rotation=(1.0, 0.0, 0.0, 0.0),
        object_category="chair",
        goals=[
            Goal(
                instance_id=2,
                object_category="chair",
                position=(3.7, 1.7, 0.4),
                view_points=[(3.0, 1.7, 0.0)],
            ),
            Goal(
                instance_id=3,
                object_category="chair",
                position=(8.2, 1.2, 0.4),
                view_points=[(8.2, 2.0, 0.0)],
            ),
        ],
    )
    assert goal_room_type(ep, META) == "living_room"
    moved = ep.model_copy(update={"start_position": (1.0, 4.0, 0.0)})
    assert goal_room_type(moved, META) == "bedroom"


def test_episode_seed_depends_only_on_run_seed_and_id():
    assert episode_seed(0, "house_1_000") == episode_seed(0, "house_1_000")
    seeds = {episode_seed(s, e) for s in (0, 1) for e in ("a", "b", "c")}
    assert len(seeds) == 6
