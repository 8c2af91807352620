"""scripts/check_hard_tier.py computes the hard tier's layout figures from sidecars on its own;
on generated v3 houses they agree with the package's (scenes/layout_stats.py), its navigable
area estimate stays near the validation grid's, and missed bars exit 1."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from objnav_mj.scenes.generate import write_house
from objnav_mj.scenes.layout_stats import house_layout
from objnav_mj.scenes.metadata import load_metadata
from objnav_mj.scenes.scene_model import load_model
from objnav_mj.scenes.stats import house_stats
from tests.testkit import SCRIPTS, load_script

SCRIPT = SCRIPTS / "check_hard_tier.py"


@pytest.fixture(scope="module")
def houses(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("v3")
    for seed in (4101, 4106):  # a central-hall house with a basement, a courtyard house
        write_house(seed, out, generator_version=3)
    return out


def test_the_script_agrees_with_the_package_figures(houses: Path):
    check = load_script("check_hard_tier")
    for sidecar in sorted(houses.glob("*.json")):
        mine = check.house_figures(json.loads(sidecar.read_text()))
        meta = load_metadata(sidecar)
        theirs = house_layout(meta)
        assert mine["through"] == theirs.through_rooms
        assert mine["loop"] == theirs.has_loop
        assert mine["depth"] == theirs.entrance_depth
        assert mine["non_rect"] == theirs.non_rect_storeys
        assert mine["family"] == meta.layout.family
        grid = house_stats(load_model(sidecar.with_suffix(".xml")), meta).navigable_m2
        assert abs(mine["area"] - grid) < 0.15 * grid  # an estimate without the MJCF


def test_missed_bars_exit_1_and_a_missing_dir_exits_2(houses: Path, tmp_path: Path):
    res = subprocess.run(
        [sys.executable, str(SCRIPT), str(houses)], capture_output=True, text=True, check=False
    )
    assert res.returncode == 1, res.stdout + res.stderr
    assert "MISS  plan families: 2" in res.stdout and "PASS  three-storey" not in res.stdout
    res = subprocess.run(
        [sys.executable, str(SCRIPT), str(tmp_path)], capture_output=True, text=True, check=False
    )
    assert res.returncode == 2 and "no house_*.json sidecars" in res.stderr
