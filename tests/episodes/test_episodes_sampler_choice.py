"""`generate episodes` follows the scenes' generator version; a contradicting --sampler, mixed
generators and a one-storey sampler on two storeys are one-line errors (exit 2)."""

from __future__ import annotations

import gzip
import json
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from objnav_mj.cli import main
from objnav_mj.episodes.sampler_choice import (
    SamplerChoiceError,
    SceneSampling,
    choose_sampler,
    scene_sampling,
)
from objnav_mj.episodes.version import EPISODE_GENERATOR_VERSIONS
from objnav_mj.scenes.generate import write_house

DATA = Path(__file__).parents[1] / "sim" / "data"
TWO_STOREY_SEED = 1  # generator 2 builds house 1 with two storeys


def scene(name: str, version: str, storeys: int = 1) -> SceneSampling:
    return SceneSampling(Path(name), version, storeys)


def test_the_generator_version_picks_the_sampler():
    assert choose_sampler([scene("a.xml", "1.1.0"), scene("b.xml", "1.1.0")]) == 1
    assert choose_sampler([scene("a.xml", "2.1.0", 2), scene("b.xml", "2.1.0")]) == 2
    assert choose_sampler([scene("a.xml", "2.1.0"), scene("byo.xml", "derived from the MJCF")]) == 2
    assert choose_sampler([scene("byo.xml", "derived from the MJCF")]) == 1
    assert choose_sampler([scene("byo.xml", "hand-written", storeys=2)]) == 2
    assert choose_sampler([scene("a.xml", "2.1.0")], requested=2) == 2
    # the hard tier (generator 3) has sampler 3: the v2 rules, a farther visibility check
    assert choose_sampler([scene("a.xml", "3.0.0"), scene("b.xml", "3.0.0", 3)]) == 3
    assert choose_sampler([scene("a.xml", "3.0.0")]) == 3
    with pytest.raises(SamplerChoiceError, match="--sampler 1 contradicts the scenes: v3.xml"):
        choose_sampler([scene("v3.xml", "3.0.0")], requested=1)


@pytest.mark.parametrize(
    ("scenes", "requested", "message"),
    [
        ([scene("v2.xml", "2.1.0", 2)], 1, "--sampler 1 contradicts the scenes: v2.xml"),
        ([scene("v1.xml", "1.1.0")], 2, "--sampler 2 contradicts the scenes: v1.xml"),
        ([scene("a.xml", "1.1.0"), scene("b.xml", "2.1.0")], None, "different scene generators"),
        ([scene("tall.xml", "", storeys=2)], 1, "sampler 1 samples one storey, but tall.xml"),
    ],
)
def test_contradictions_are_refused(scenes, requested, message):
    with pytest.raises(SamplerChoiceError, match=message):
        choose_sampler(scenes, requested)


def test_the_sidecar_and_derived_metadata_are_read():
    hand = scene_sampling(DATA / "house_two_storey.xml")
    assert (hand.storeys, hand.sampler) == (2, None)
    derived = scene_sampling(DATA / "two_rooms.xml")
    assert derived.sampler is None and derived.storeys == 1


@pytest.fixture(scope="module")
def v2_house_dir(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("v2") / "houses"
    write_house(TWO_STOREY_SEED, d, generator_version=2)
    assert scene_sampling(d / f"house_{TWO_STOREY_SEED}.xml").storeys == 2
    return d


def _generate(*args: str):
    return CliRunner().invoke(main, ["generate", "episodes", *args])


def test_the_readme_command_samples_a_two_storey_v2_house(v2_house_dir, tmp_path):
    out = tmp_path / "E.json.gz"
    res = _generate("--scenes", str(v2_house_dir), "--per-scene", "4", "--seed", "0")
    assert res.exit_code == 2  # --out is required: click's usage error, not a traceback
    res = _generate(
        "--scenes", str(v2_house_dir), "--per-scene", "4", "--seed", "0", "--out", str(out)
    )
    assert res.exit_code == 0, res.output
    assert "sampler 2" in res.output
    doc = json.loads(gzip.decompress(out.read_bytes()))
    assert doc["episode_generator_version"] == EPISODE_GENERATOR_VERSIONS[2]
    assert len(doc["episodes"]) == 4


def test_a_contradicting_sampler_is_one_line_exit_2(v2_house_dir, tmp_path):
    out = tmp_path / "E.json.gz"
    res = _generate("--scenes", str(v2_house_dir), "--sampler", "1", "--out", str(out))
    assert res.exit_code == 2
    assert res.output.count("\n") == 1 and "--sampler 1 contradicts the scenes" in res.output
    assert "Traceback" not in res.output and not out.exists()
    res = _generate("--scenes", str(v2_house_dir), "--min-geodesic", "2", "--out", str(out))
    assert res.exit_code == 2 and "--min-geodesic set sampler 1's d0 range" in res.output


def test_mixed_generators_and_duplicate_names_are_one_line(v2_house_dir, tmp_path):
    mixed = tmp_path / "mixed"
    shutil.copytree(v2_house_dir, mixed / "v2")
    write_house(7, mixed / "v1", generator_version=1)
    res = _generate("--scenes", str(mixed), "--out", str(tmp_path / "E.json.gz"))
    assert res.exit_code == 2 and "different scene generators" in res.output
    twins = tmp_path / "twins"
    shutil.copytree(v2_house_dir, twins / "a")
    shutil.copytree(v2_house_dir, twins / "b")
    res = _generate("--scenes", str(twins), "--no-validate", "--out", str(tmp_path / "E.json.gz"))
    assert res.exit_code == 2 and "two scenes are named house_1.xml" in res.output
