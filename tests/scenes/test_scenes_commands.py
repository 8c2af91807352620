"""The scenes layer's commands through the real objnav-bench CLI."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import click
import pytest
from click.testing import CliRunner
from PIL import Image

from objnav_mj.cli import main
from objnav_mj.scenes.commands import parse_seeds


def test_parse_seeds() -> None:
    assert parse_seeds("0-3,7, 9-9") == [0, 1, 2, 3, 7, 9]
    for bad in ("a-b", "5-2", "", "-3"):
        with pytest.raises(click.BadParameter):
            parse_seeds(bad)


def test_generate_validate_show(tmp_path: Path) -> None:
    runner = CliRunner()
    out = tmp_path / "scenes"
    res = runner.invoke(main, ["generate", "scenes", "--seeds", "5-6", "--out", str(out)])
    assert res.exit_code == 0, res.output
    assert sorted(p.name for p in out.iterdir()) == [
        "house_5.json",
        "house_5.xml",
        "house_6.json",
        "house_6.xml",
    ]
    res = runner.invoke(main, ["validate", str(out)])
    assert res.exit_code == 0, res.output
    assert "2/2 scenes valid" in res.output
    png = tmp_path / "plan.png"
    res = runner.invoke(main, ["show", "scene", str(out / "house_5.xml"), "--out", str(png)])
    assert res.exit_code == 0, res.output
    with Image.open(png) as im:
        assert im.size[0] > 400 and im.size[1] > 400


def test_validate_fails_naming_file(tmp_path: Path, house_dir: Path) -> None:
    for suffix in (".xml", ".json"):
        (tmp_path / f"house_0{suffix}").write_bytes((house_dir / f"house_0{suffix}").read_bytes())
    xml = tmp_path / "house_0.xml"
    xml.write_text(xml.read_text()[:3000])
    res = CliRunner().invoke(main, ["validate", str(tmp_path)])
    assert res.exit_code == 2
    assert "house_0.xml" in res.output and "0/1 scenes valid" in res.output
    assert "Traceback" not in res.output


def test_show_scene_bad_file(tmp_path: Path) -> None:
    bad = tmp_path / "house_9.xml"
    bad.write_text("<mujoco><worldbody>")
    res = CliRunner().invoke(main, ["show", "scene", str(bad), "--out", str(tmp_path / "x.png")])
    assert res.exit_code == 2 and "house_9.xml" in res.output
    assert len(res.output.strip().splitlines()) == 1 and "Traceback" not in res.output
    assert not isinstance(res.exception, ValueError)


@pytest.mark.slow
def test_show_scene_ego_renders_views(tmp_path: Path, house_dir: Path) -> None:
    env = dict(os.environ, MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    png = tmp_path / "h.png"
    cmd = [
        sys.executable,
        "-m",
        "objnav_mj.cli",
        "show",
        "scene",
        str(house_dir / "house_11.xml"),
        "--out",
        str(png),
        "--ego",
        "--per-room",
        "1",
    ]
    subprocess.run(cmd, check=True, env=env, capture_output=True, timeout=120)
    with Image.open(tmp_path / "h_ego.png") as im:
        w, h = im.size
        assert w % 640 == 0 and h % 480 == 0 and w * h >= 4 * 640 * 480  # 4 rooms
        colours = im.convert("RGB").resize((64, 48)).getcolors(64 * 48)
        assert colours is not None and len(colours) > 50, "frames are not blank"
