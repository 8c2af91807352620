"""Bring-your-own scenes: no sidecar needed anywhere, and each hand-made mistake is reported.

The scene is examples/byo_scene/flat.xml (a mesh chair, untagged clutter, no sidecar); every
broken case is a one-line edit of it.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from objnav_mj.cli import main
from objnav_mj.scenes.validate import validate_scene
from tests.testkit import cli

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "byo_scene"


@pytest.fixture()
def scene_dir(tmp_path) -> Path:
    d = tmp_path / "byo"
    shutil.copytree(EXAMPLE, d)
    return d


def edit(scene_dir: Path, old: str, new: str) -> Path:
    xml = scene_dir / "flat.xml"
    text = xml.read_text()
    assert old in text
    xml.write_text(text.replace(old, new))
    return xml


def test_example_scene_is_valid_without_a_sidecar(scene_dir):
    rep = validate_scene(scene_dir / "flat.xml")
    assert rep.ok, rep.problems
    assert rep.derived and any("no sidecar" in w for w in rep.warnings)
    assert (
        rep.category_counts == {c: 1 for c in rep.category_counts} and len(rep.category_counts) == 6
    )
    assert not (scene_dir / "flat.json").exists()


def test_no_walkable_floor_is_an_error(scene_dir):
    xml = edit(scene_dir, 'name="floor_0"', 'name="ground"')
    rep = validate_scene(xml)
    assert not rep.ok and "no walkable floor" in rep.problems[0]


def test_object_names_that_do_not_parse_are_errors(scene_dir):
    xml = edit(scene_dir, 'name="obj1_chair_mesh"', 'name="obj_chair_seat"')
    rep = validate_scene(xml)
    assert any("geom 'obj_chair_seat' looks like an object" in p for p in rep.problems)


def test_unnamed_geom_of_an_object_body_is_a_warning(scene_dir):
    xml = edit(scene_dir, 'name="obj3_bed_mattress" ', "")
    rep = validate_scene(xml)
    assert any("of body 'obj3_bed' has no name" in w for w in rep.warnings), rep.warnings


def test_sidecar_that_disagrees_with_the_xml_is_an_error(scene_dir):
    xml = scene_dir / "flat.xml"
    assert cli("scene-metadata", str(xml)).exit_code == 0
    sidecar = json.loads(xml.with_suffix(".json").read_text())
    k = next(i for i, o in enumerate(sidecar["objects"]) if o["category"] == "sofa")
    sidecar["objects"][k]["position"][0] += 1.9
    xml.with_suffix(".json").write_text(json.dumps(sidecar))
    rep = validate_scene(xml)
    assert any(f"objects[{k}] (instance 2, sofa): position" in p for p in rep.problems)


def test_unknown_room_type_is_a_warning_with_a_suggestion(scene_dir):
    xml = scene_dir / "flat.xml"
    cli("scene-metadata", str(xml))
    sidecar = json.loads(xml.with_suffix(".json").read_text())
    sidecar["rooms"][0]["type"] = "bathrom"
    xml.with_suffix(".json").write_text(json.dumps(sidecar))
    rep = validate_scene(xml)
    assert rep.ok and not rep.derived
    assert any("rooms[0].type 'bathrom'" in w and "'bathroom'?" in w for w in rep.warnings)


def test_absent_goal_categories_warn_and_none_at_all_is_an_error(scene_dir):
    xml = edit(scene_dir, 'name="obj5_toilet_', 'name="obj5_sink_')
    rep = validate_scene(xml)
    assert rep.ok and any("goal categories absent" in w and "toilet" in w for w in rep.warnings)
    text = xml.read_text()
    for cat in ("chair", "sofa", "bed", "plant", "tv_monitor"):
        text = text.replace(f"_{cat}_", "_cabinet_").replace(f'"obj1_{cat}"', '"obj1_cabinet"')
    xml.write_text(text)
    rep = validate_scene(xml)
    assert any("no object of any goal category" in p for p in rep.problems), rep.problems


def test_unreachable_object_is_an_error(scene_dir):
    walls = (
        '<geom name="wall_box_a" type="box" pos="0.75 1.45 1.3" size="0.75 0.05 1.3"/>\n'
        '    <geom name="wall_box_b" type="box" pos="1.45 0.75 1.3" size="0.05 0.75 1.3"/>\n'
        "  </worldbody>"
    )
    xml = edit(scene_dir, "  </worldbody>", walls)
    rep = validate_scene(xml)
    assert any("object 4 (plant) is not approachable" in p for p in rep.problems), rep.problems


def test_validate_command_names_errors_and_warnings(scene_dir):
    edit(scene_dir, 'name="obj1_chair_mesh"', 'name="obj_chair_seat"')
    res = CliRunner().invoke(main, ["validate", str(scene_dir)])
    assert res.exit_code == 2
    assert "FAIL" in res.stderr and "obj_chair_seat" in res.stderr
    assert "WARN" in res.stderr and "0/1 scenes valid" in res.stdout


def test_generate_episodes_refuses_a_broken_scene_before_writing(scene_dir, tmp_path):
    edit(scene_dir, 'name="floor_0"', 'name="ground"')
    out = tmp_path / "eps.json.gz"
    res = CliRunner().invoke(
        main, ["generate", "episodes", "--scenes", str(scene_dir), "--out", str(out)]
    )
    assert res.exit_code == 2 and "no walkable floor" in res.output
    assert not out.exists()


def test_scene_metadata_writes_an_editable_sidecar_and_keeps_an_existing_one(scene_dir):
    xml = scene_dir / "flat.xml"
    res = cli("scene-metadata", str(xml))
    assert res.exit_code == 0 and "1 rooms (type 'unknown'" in res.output
    sidecar = json.loads(xml.with_suffix(".json").read_text())
    assert [r["type"] for r in sidecar["rooms"]] == ["unknown"]
    assert {o["category"] for o in sidecar["objects"]} >= {"chair", "bed"}
    res = CliRunner().invoke(main, ["scene-metadata", str(xml)])
    assert res.exit_code == 2 and "exists; pass --force" in res.output


@pytest.mark.slow
def test_hand_written_scene_goes_through_every_command_without_metadata(scene_dir, monkeypatch):
    root = scene_dir.parent
    monkeypatch.chdir(root)
    res = cli("validate", "byo")
    assert res.exit_code == 0, res.output
    res = cli("generate", "episodes", "--scenes", "byo", "--per-scene", "3", "--out", "eps.json.gz")
    assert res.exit_code == 0, res.output
    assert "wrote 3 episodes to eps.json.gz (" in res.output
    assert "objnav-bench run --episodes eps.json.gz --scenes ." in res.output
    res = cli(
        "run", "--episodes", "eps.json.gz", "--agent", "oracle", "--workers", "1", "--no-progress"
    )
    assert res.exit_code == 0, res.output
    run_dir = root / "runs" / "eps-oracle"
    assert "3/3 episodes" in res.output and run_dir.is_dir()
    res = cli("report", str(run_dir))
    assert res.exit_code == 0 and "eps-oracle on eps.json.gz (3 episodes)" in res.output
    episode_id = json.loads((run_dir / "episodes.jsonl").read_text().splitlines()[0])["episode_id"]
    res = cli("show", "episode", str(run_dir), episode_id, "--out", "ep.png")
    assert res.exit_code == 0, res.output
    assert (root / "ep.png").stat().st_size > 10_000
    res = cli("show", "scene", "byo/flat.xml", "--out", "plan.png")
    assert res.exit_code == 0 and (root / "plan.png").is_file()
    assert not (scene_dir / "flat.json").exists()  # nothing wrote a sidecar behind our back


PLANE = '<geom name="{name}" type="plane" size="{size}" material="floor"/>'
FLOOR_BOX = '<geom name="floor_0" type="box" pos="3 2 -0.05" size="3 2 0.05" material="floor"/>'
WALLS = (-0.1, -0.1, 6.1, 4.1)  # x/y box of the outer faces of the flat's walls


@pytest.mark.parametrize(
    ("name", "size"),
    [("floor", "0 0 0.1"), ("floor_0", "0 0 0.1"), ("ground", "400 400 0.1"), ("", "0 0 1")],
)
def test_a_ground_plane_is_the_floor_bounded_by_the_walls(scene_dir, name, size):
    from objnav_mj.scenes.derive import derive_metadata
    from objnav_mj.scenes.validate import load_model

    xml = edit(scene_dir, FLOOR_BOX, PLANE.format(name=name, size=size).replace('name=""', ""))
    rep = validate_scene(xml)
    assert rep.ok, rep.problems
    meta = derive_metadata(load_model(xml))
    assert (*meta.bounds_min, *meta.bounds_max) == pytest.approx(WALLS, abs=1e-6)
    assert len(meta.rooms) == 1 and meta.floor_z == 0.0


def test_a_plane_floor_gives_the_box_floors_grid(scene_dir, tmp_path):
    from objnav_mj.sim.config import SimConfig
    from objnav_mj.sim.world import World

    boxed = World(scene_dir / "flat.xml", SimConfig()).grid
    planed_dir = tmp_path / "planed"
    shutil.copytree(scene_dir, planed_dir)
    xml = edit(planed_dir, FLOOR_BOX, PLANE.format(name="floor", size="0 0 0.1"))
    planed = World(xml, SimConfig()).grid
    assert planed.shape[0] < 200 and planed.shape[1] < 200  # sized by the walls, not the plane
    inside = boxed.navigable.sum()
    assert abs(int(planed.navigable.sum()) - int(inside)) <= 0.05 * inside


def test_scenes_in_subfolders_are_found_and_includes_are_not_scenes(scene_dir, tmp_path):
    tree = tmp_path / "tree"
    shutil.copytree(scene_dir, tree / "site_a" / "flat_a")
    (tree / "site_a" / "flat_a" / "flat.xml").rename(tree / "site_a" / "flat_a" / "a.xml")
    shutil.copytree(scene_dir, tree / "site_b")
    part = tree / "site_b" / "parts" / "crate.xml"
    part.parent.mkdir()
    part.write_text(
        '<mujoco><geom name="crate2" type="box" pos="4.5 1.5 .2" size=".2 .2 .2"/></mujoco>'
    )
    xml = tree / "site_b" / "flat.xml"
    xml.write_text(
        xml.read_text().replace(
            "<worldbody>", '<worldbody>\n    <include file="parts/crate.xml"/>', 1
        )
    )
    res = cli("validate", str(tree))
    assert res.exit_code == 0, res.output
    assert "2/2 scenes valid" in res.output and "crate.xml" not in res.output
    out = tmp_path / "eps.json.gz"
    res = cli("generate", "episodes", "--scenes", str(tree), "--per-scene", "2", "--out", str(out))
    assert res.exit_code == 0, res.output
    from objnav_mj.episodes.schema import load_episodes

    ids = sorted({e.scene_id for e in load_episodes(out)})
    assert ids == ["tree/site_a/flat_a/a.xml", "tree/site_b/flat.xml"]
