"""Scene files as an attacker would write them: non-finite or huge sidecar numbers, too many
rooms, deep JSON nesting, MJCFs declaring huge height fields or textures, FIFOs among the files
an MJCF names, and includes or assets that change under a resumed run. Each is one
SceneFileError line before MuJoCo allocates anything; the scene digest covers every file."""

from __future__ import annotations

import json
import math
import os
import shutil
import struct
import time
import zlib
from pathlib import Path

import pytest

from objnav_mj.bench.config import RunConfig
from objnav_mj.bench.rundir import RunDirError, prepare_run_dir, release_run_dir, scenes_sha256
from objnav_mj.scenes.metadata import MAX_ROOMS, MAX_SPAN_M, SceneFileError, load_metadata
from objnav_mj.scenes.mjcf_files import check_mjcf_limits, mjcf_files
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.scene import load_scene

ROOT = Path(__file__).resolve().parents[2]
SIDECAR = ROOT / "scenes" / "mini" / "house_9100.json"
EXAMPLE = ROOT / "examples" / "byo_scene"


def _sidecar(tmp_path: Path, edit) -> Path:  # noqa: ANN001 - edit(doc) -> None
    doc = json.loads(SIDECAR.read_text())
    edit(doc)
    path = tmp_path / "house.json"
    path.write_text(json.dumps(doc, allow_nan=True))
    return path


def _one_line(exc: pytest.ExceptionInfo) -> str:
    msg = str(exc.value)
    assert "\n" not in msg and len(msg) < 600, msg
    return msg


@pytest.mark.parametrize("bad", [math.nan, math.inf])
@pytest.mark.parametrize(
    ("where", "set_it"),
    [
        ("floor_z", lambda d, v: d.__setitem__("floor_z", v)),
        ("bounds_min", lambda d, v: d["bounds_min"].__setitem__(0, v)),
        ("rooms.0.polygon", lambda d, v: d["rooms"][0]["polygon"][0].__setitem__(1, v)),
        ("objects.0.yaw", lambda d, v: d["objects"][0].__setitem__("yaw", v)),
        ("storeys.0.floor_z", lambda d, v: d["storeys"][0].__setitem__("floor_z", v)),
    ],
)
def test_sidecar_numbers_must_be_finite(tmp_path, bad, where, set_it):
    path = _sidecar(tmp_path, lambda d: set_it(d, bad))
    with pytest.raises(SceneFileError) as err:
        load_metadata(path)
    msg = _one_line(err)
    assert f"field '{where}" in msg and str(path) in msg


def test_a_house_three_kilometres_wide_is_refused(tmp_path):
    path = _sidecar(tmp_path, lambda d: d.__setitem__("bounds_max", [3000.0, 10.0]))
    with pytest.raises(SceneFileError, match="less than or equal to 1000"):
        load_metadata(path)
    path = _sidecar(tmp_path, lambda d: d.__setitem__("bounds_max", [d["bounds_min"][0] + 500, 9]))
    with pytest.raises(SceneFileError, match=f"must span 0 to {MAX_SPAN_M:g} m"):
        load_metadata(path)


def test_too_many_rooms_are_refused(tmp_path):
    path = _sidecar(tmp_path, lambda d: d.__setitem__("rooms", d["rooms"][:1] * (MAX_ROOMS + 1)))
    with pytest.raises(SceneFileError, match="field 'rooms'") as err:
        load_metadata(path)
    assert "at most 1000 items" in _one_line(err)


def test_deeply_nested_sidecar_is_one_line(tmp_path):
    path = tmp_path / "deep.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(SceneFileError, match="nested too deeply"):
        load_metadata(path)


@pytest.mark.timeout(30)
def test_a_fifo_sidecar_never_hangs(tmp_path):
    os.mkfifo(tmp_path / "house.json")
    with pytest.raises(SceneFileError, match="is a FIFO"):
        load_metadata(tmp_path / "house.json")


@pytest.mark.timeout(30)
def test_a_fifo_sidecar_next_to_a_scene_is_an_error_not_absent(tmp_path):
    shutil.copytree(EXAMPLE, tmp_path / "byo")
    os.mkfifo(tmp_path / "byo" / "flat.json")
    with pytest.raises(SceneFileError, match="flat.json: scene metadata is a FIFO"):
        load_scene(tmp_path / "byo" / "flat.xml", SimConfig())


def test_a_sidecar_less_scene_kilometres_wide_is_one_line(tmp_path):
    """Derived metadata (no sidecar) meets the same limits as a sidecar file."""
    shutil.copytree(EXAMPLE, tmp_path / "byo")
    xml = tmp_path / "byo" / "flat.xml"
    text = xml.read_text()
    old = 'name="floor_0" type="box" pos="3 2 -0.05" size="3 2 0.05"'
    assert old in text
    xml.write_text(text.replace(old, old.replace('size="3 2 0.05"', 'size="1500 1500 0.05"')))
    with pytest.raises(SceneFileError, match="derived metadata: field") as err:
        load_scene(xml, SimConfig())
    assert str(xml) in _one_line(err)


# ---- MJCF limits, checked before MuJoCo compiles -------------------------------------------

_MJCF = """<mujoco>
  <asset>{asset}</asset>
  <worldbody>
    <geom name="floor_0" type="box" size="2 2 0.05"/>
    {body}
  </worldbody>
</mujoco>
"""


def _mjcf(tmp_path: Path, asset: str = "", body: str = "", name: str = "s.xml") -> Path:
    path = tmp_path / name
    path.write_text(_MJCF.format(asset=asset, body=body))
    return path


def test_a_hundred_million_cell_height_field_is_refused_before_compiling(tmp_path):
    xml = _mjcf(tmp_path, '<hfield name="h" nrow="10000" ncol="10000" size="1 1 1 0.1"/>')
    t0 = time.process_time()
    with pytest.raises(SceneFileError, match="100000000 height-field cells") as err:
        load_scene(xml, SimConfig())
    assert time.process_time() - t0 < 2  # MuJoCo never allocated the 400 MB
    assert str(xml) in _one_line(err)


def test_a_huge_builtin_texture_is_refused(tmp_path):
    tex = '<texture name="t" type="2d" builtin="checker" width="40000" height="40000"/>'
    with pytest.raises(SceneFileError, match="texture pixels"):
        check_mjcf_limits(_mjcf(tmp_path, tex))


def _png_header(path: Path, width: int, height: int) -> None:
    """The first chunk of a PNG (what the size check reads); the rest need not exist."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    path.write_bytes(
        b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + chunk + struct.pack(">I", zlib.crc32(chunk))
    )


def test_a_png_texture_declaring_a_billion_pixels_is_refused(tmp_path):
    _png_header(tmp_path / "big.png", 40000, 40000)
    xml = _mjcf(tmp_path, '<texture name="t" type="2d" file="big.png"/>')
    with pytest.raises(SceneFileError, match="40000 x 40000 pixels"):
        check_mjcf_limits(xml)


def test_replicated_geoms_are_counted(tmp_path):
    body = '<replicate count="1000" offset="0.01 0 0"><replicate count="1000" offset="0 0.01 0">'
    body += '<geom type="sphere" size="0.01"/></replicate></replicate>'
    with pytest.raises(SceneFileError, match="more than 100000 geoms"):
        check_mjcf_limits(_mjcf(tmp_path, body=body))


@pytest.mark.timeout(30)
def test_a_fifo_mesh_or_include_never_hangs(tmp_path):
    os.mkfifo(tmp_path / "m.obj")
    xml = _mjcf(tmp_path, '<mesh name="m" file="m.obj"/>')
    with pytest.raises(SceneFileError, match="is a FIFO"):
        load_scene(xml, SimConfig())
    os.mkfifo(tmp_path / "inc.xml")
    xml = _mjcf(tmp_path, body='<include file="inc.xml"/>', name="t.xml")
    with pytest.raises(SceneFileError, match="is a FIFO"):
        load_scene(xml, SimConfig())


def test_a_broken_xml_is_one_line(tmp_path):
    xml = tmp_path / "bad.xml"
    xml.write_text("<mujoco><worldbody>")
    with pytest.raises(SceneFileError, match="not a valid MJCF") as err:
        load_scene(xml, SimConfig())
    _one_line(err)


# ---- the scene digest covers includes and assets --------------------------------------------


def _with_include_and_texture(scenes: Path) -> Path:
    """The BYO example plus an included file and a PNG texture (its mesh is already a file)."""
    from PIL import Image

    shutil.copytree(EXAMPLE, scenes)
    xml = scenes / "flat.xml"
    (scenes / "extra.xml").write_text(
        '<mujoco><geom name="obj9_plant_pot" type="box" size="0.1 0.1 0.1" pos="1 1 0.1"/></mujoco>'
    )
    Image.new("RGB", (8, 8), (200, 100, 50)).save(scenes / "wood.png")
    text = xml.read_text().replace("</worldbody>", '<include file="extra.xml"/></worldbody>')
    text = text.replace("<asset>", '<asset><texture name="wood" type="2d" file="wood.png"/>')
    xml.write_text(text)
    return xml


def test_the_digest_covers_includes_meshes_and_textures(tmp_path):
    scenes = tmp_path / "scenes"
    xml = _with_include_and_texture(scenes)
    assert [p.name for p in mjcf_files(xml)] == ["extra.xml", "wood.png", "chair.obj"]
    load_scene(xml, SimConfig())  # the example with its include and texture still compiles
    digests = [scenes_sha256(scenes, ["flat.xml"])]
    for name in ("extra.xml", "assets/chair.obj", "wood.png"):
        with open(scenes / name, "ab") as fh:
            fh.write(b"\n" if name != "wood.png" else b"\0")
        digests.append(scenes_sha256(scenes, ["flat.xml"]))
    assert len(set(digests)) == 4


def test_a_resumed_run_with_a_changed_include_is_refused(tmp_path):
    scenes = tmp_path / "scenes"
    _with_include_and_texture(scenes)
    episodes = tmp_path / "eps.json.gz"
    episodes.write_bytes(b"x")
    run = tmp_path / "run"
    prepare_run_dir(run, RunConfig(), episodes, scenes_sha256(scenes, ["flat.xml"]))
    release_run_dir(run)
    (scenes / "extra.xml").write_text("<mujoco/>")
    with pytest.raises(RunDirError, match="different scene files"):
        prepare_run_dir(run, RunConfig(), episodes, scenes_sha256(scenes, ["flat.xml"]))


def test_shipped_scene_digests_are_unchanged():
    """Scenes that pull in no files keep the digest their reference runs recorded."""
    import yaml

    from objnav_mj.episodes.schema import load_episodes

    doc = yaml.safe_load((ROOT / "results" / "mini_v1" / "full" / "config.yaml").read_text())
    eps = load_episodes(ROOT / doc["data"]["episodes_file"])
    assert scenes_sha256(ROOT / "scenes", [e.scene_id for e in eps]) == doc["data"]["scenes_sha256"]
