"""Frozen splits: the committed mini split regenerates byte for byte; tampering is caught."""

import json
import shutil

import pytest
from click.testing import CliRunner

from objnav_mj.cli import main
from objnav_mj.episodes.splits import (
    SplitError,
    build_split,
    load_specs,
    materialise_scene,
    parse_seeds,
    resolve_scene_path,
    sha256_file,
    split_files,
    verify_split_files,
)
from objnav_mj.episodes.version import EPISODE_GENERATOR_VERSIONS
from objnav_mj.paths import data_root
from objnav_mj.scenes.version import GENERATOR_VERSIONS


def test_specs_have_disjoint_seeds_and_expected_sizes():
    specs = load_specs()
    assert {"mini_v1", "val_v1", "test_v1", "mini", "val", "test", "train"} <= set(specs)
    seeds = [set(s.seeds()) for s in specs.values()]
    assert sum(len(s) for s in seeds) == len(set().union(*seeds))
    assert len(specs["mini_v1"].seeds()) == 2 and len(specs["val_v1"].seeds()) == 10
    assert len(specs["test_v1"].seeds()) == 30 and not specs["train"].frozen
    hard = specs["train_hard"]  # tuning houses of the hard tier, made like val_hard's
    assert not hard.frozen and (hard.scene_generator, hard.episode_sampler) == (3, 3)
    # v1 splits keep the v1 generators; v2 sizes are the minimums
    assert all(specs[f"{n}_v1"].scene_generator == 1 for n in ("mini", "val", "test"))
    assert all(specs[f"{n}_v1"].episode_sampler == 1 for n in ("mini", "val", "test"))
    v2 = {n: specs[n] for n in ("mini", "val", "test")}
    assert all(s.scene_generator == 2 and s.episode_sampler == 2 for s in v2.values())
    assert len(v2["mini"].seeds()) * v2["mini"].episodes_per_scene == 10
    assert len(v2["val"].seeds()) >= 60 and v2["val"].episodes_per_scene <= 5
    assert len(v2["val"].seeds()) * v2["val"].episodes_per_scene >= 300
    assert len(v2["test"].seeds()) >= 200
    assert len(v2["test"].seeds()) * v2["test"].episodes_per_scene >= 1000
    hard = {n: specs[n] for n in ("val_hard", "test_hard")}  # the hard tier: generator 3
    assert all(s.scene_generator == 3 and s.episode_sampler == 3 for s in hard.values())
    assert all(s.scenes == "materialise" and s.frozen for s in hard.values())
    assert len(hard["val_hard"].seeds()) >= 60
    assert len(hard["val_hard"].seeds()) * hard["val_hard"].episodes_per_scene >= 300
    assert len(hard["test_hard"].seeds()) * hard["test_hard"].episodes_per_scene >= 1000
    assert parse_seeds("3,5-7") == [3, 5, 6, 7]
    with pytest.raises(ValueError, match="bad seed range"):
        parse_seeds("9-2")


@pytest.mark.slow
def test_mini_v1_regenerates_byte_for_byte(tmp_path):
    """The renamed v1 split still comes out of the v1 generators bit for bit (old scene ids)."""
    root = data_root()
    assert (root / "episodes" / "mini_v1.manifest.json").is_file(), "mini_v1 split not committed"
    build_split("mini_v1", tmp_path)
    committed = {
        p.relative_to(root).as_posix(): p.read_bytes() for p in split_files(root, "mini_v1")
    }
    fresh = {
        p.relative_to(tmp_path).as_posix(): p.read_bytes() for p in split_files(tmp_path, "mini_v1")
    }
    assert sorted(fresh) == sorted(committed)
    for rel in committed:
        assert fresh[rel] == committed[rel], f"{rel} differs from the committed split"
    manifest = (root / "episodes" / "mini_v1.manifest.json").read_bytes()
    assert (tmp_path / "episodes" / "mini_v1.manifest.json").read_bytes() == manifest


@pytest.mark.parametrize("split", ["mini_v1", "val_v1", "test_v1", "mini"])
def test_committed_splits_match_their_manifests(split):
    assert verify_split_files(split, data_root()) == []


@pytest.mark.parametrize(("split", "seed"), [("val_hard", 4100), ("test_hard", 5102)])
def test_hard_tier_houses_regenerate_from_their_seeds(split, seed, tmp_path):
    """A hard-tier house made today has the sha256 its committed manifest froze (one house
    each: `verify-split` checks them all)."""
    manifest = json.loads((data_root() / "episodes" / f"{split}.manifest.json").read_text())
    assert manifest["scene_generator_version"] == GENERATOR_VERSIONS[3]
    assert manifest["episode_generator_version"] == EPISODE_GENERATOR_VERSIONS[3]
    assert (
        manifest["num_scenes"] == len(manifest["scene_seeds"]) and seed in manifest["scene_seeds"]
    )
    (tmp_path / "episodes").mkdir()
    shutil.copy(data_root() / "episodes" / f"{split}.manifest.json", tmp_path / "episodes")
    materialise_scene(split, tmp_path, f"house_{seed}.xml")
    made = tmp_path / "scenes" / split / f"house_{seed}.json"
    assert sha256_file(made) == manifest["files"][f"scenes/{split}/house_{seed}.json"]


def test_verify_split_reports_a_split_frozen_by_an_older_generator(tmp_path):
    """Files that match their manifest still fail verification when the manifest names an
    episode generator this code no longer runs: a freeze today would give other episodes."""
    root = data_root()
    shutil.copytree(root / "scenes" / "mini", tmp_path / "scenes" / "mini")
    (tmp_path / "episodes").mkdir()
    shutil.copy(root / "episodes" / "mini.json.gz", tmp_path / "episodes")
    manifest = json.loads((root / "episodes" / "mini.manifest.json").read_text())
    assert verify_split_files("mini", root) == []
    manifest["episode_generator_version"] = "2.0.0"
    (tmp_path / "episodes" / "mini.manifest.json").write_text(json.dumps(manifest))
    problems = verify_split_files("mini", tmp_path)
    assert len(problems) == 1
    assert "episode_generator_version: frozen with '2.0.0'" in problems[0]
    assert "freeze-split mini" in problems[0]


def test_v1_scene_ids_resolve_to_the_renamed_directories():
    root = data_root() / "scenes"
    assert resolve_scene_path(root, "val/house_1003.xml") == root / "val_v1" / "house_1003.xml"
    assert resolve_scene_path(root, "mini_v1/house_9000.xml") == root / "mini_v1/house_9000.xml"
    with pytest.raises(SplitError, match="house_4242"):  # v2 val is frozen: not one of its houses
        resolve_scene_path(root, "val/house_4242.xml")


def test_verify_split_fails_on_any_difference(tmp_path):
    root = data_root()
    for sub in ("scenes/mini_v1",):
        shutil.copytree(root / sub, tmp_path / sub)
    (tmp_path / "episodes").mkdir()
    for name in ("mini_v1.json.gz", "mini_v1.manifest.json"):
        shutil.copy(root / "episodes" / name, tmp_path / "episodes" / name)
    runner = CliRunner()
    ok = runner.invoke(main, ["verify-split", "mini_v1", "--root", str(tmp_path)])
    assert ok.exit_code == 0, ok.output
    xml = sorted((tmp_path / "scenes" / "mini_v1").glob("*.xml"))[0]
    xml.write_bytes(xml.read_bytes().replace(b"<worldbody>", b"<worldbody> "))
    (tmp_path / "scenes" / "mini_v1" / "extra.txt").write_text("x")
    bad = runner.invoke(main, ["verify-split", "mini_v1", "--root", str(tmp_path)])
    assert bad.exit_code != 0
    assert f"{xml.name}: sha256 differs" in bad.output and "extra.txt: not in the manifest" in (
        bad.output
    )


def test_materialised_split_is_generated_on_first_use_and_byte_checked(tmp_path):
    """A `materialise` split keeps only its manifest and episodes: scenes come back on use."""
    from objnav_mj.episodes.splits import SplitError, SplitSpec, materialise_scene

    spec = SplitSpec(scene_seeds="9000", episodes_per_scene=2, episode_seed=5, scenes="materialise")
    build_split("tiny", tmp_path, spec)
    xml = tmp_path / "scenes" / "tiny" / "house_9000.xml"
    original = xml.read_bytes()
    xml.unlink()
    xml.with_suffix(".json").unlink()
    materialise_scene("tiny", tmp_path, "house_9000.xml", spec)
    assert xml.read_bytes() == original and xml.with_suffix(".json").is_file()
    # a manifest the generator cannot reproduce is refused and nothing is left behind
    manifest = tmp_path / "episodes" / "tiny.manifest.json"
    manifest.write_text(manifest.read_text().replace(sha256_file(xml), "0" * 64))
    xml.unlink()
    with pytest.raises(SplitError, match="differs from the manifest"):
        materialise_scene("tiny", tmp_path, "house_9000.xml", spec)
    assert not xml.exists()


def test_split_stats_prints_the_v1_figures():
    res = CliRunner().invoke(main, ["split-stats", "mini_v1", "--json"])
    assert res.exit_code == 0, res.output
    import json

    from objnav_mj.episodes.schema import load_episodes

    stats = json.loads(res.output)
    episodes = load_episodes(data_root() / "episodes" / "mini_v1.json.gz")
    assert stats["houses"] == 2 and stats["episodes"] == len(episodes) == 10
    d0 = [e.info["geodesic_distance"] for e in episodes]
    assert stats["d0"]["mean"] == pytest.approx(sum(d0) / len(d0))
    assert stats["share_d0_under_3m"] == pytest.approx(sum(d < 3 for d in d0) / 10)
    assert stats["multi_storey_houses"] == 0 and 20 < stats["area_m2"]["mean"] < 90
    assert sum(stats["categories"].values()) == 10
    strata = stats["d0_strata"]
    assert sum(strata.values()) == 10
    assert strata["<3"] == sum(d < 3 for d in d0)
    assert strata[">=20"] == sum(d >= 20 for d in d0)
    assert strata["12-15"] == sum(12 <= d < 15 for d in d0)
    text = CliRunner().invoke(main, ["split-stats", "mini_v1"])
    assert "goal visible from start" in text.output and "d0 (m)" in text.output
    # layout figures: v1 houses record no plan family; one storey each, rectangular outlines
    lay = stats["layout"]
    assert lay["houses"] == 2 and lay["plan_families"] == {"unrecorded": 2}
    assert lay["storey_counts"] == {"1": 2} and lay["non_rect_storey_share"] == 0.0
    assert "plan families            unrecorded 2 (100%)" in text.output
    assert "entrance to farthest room median" in text.output


def test_mini_v2_has_a_two_storey_house_and_cross_storey_episodes():
    from objnav_mj.episodes.schema import load_episodes

    root = data_root()
    manifest = json.loads((root / "episodes" / "mini.manifest.json").read_text())
    assert manifest["scene_generator_version"].startswith("2.")
    assert manifest["episode_generator_version"].startswith("2.")
    storeys = [
        len(json.loads((root / "scenes" / "mini" / f"house_{s}.json").read_text())["storeys"])
        for s in manifest["scene_seeds"]
    ]
    assert sorted(storeys) == [1, 2]
    episodes = load_episodes(root / "episodes" / "mini.json.gz")
    assert len(episodes) == 10
    assert all(e.info["geodesic_distance"] >= 3.0 for e in episodes)
    assert sum(e.info["cross_storey"] for e in episodes) >= 1


def test_an_interrupted_freeze_leaves_the_previous_split_whole(tmp_path, monkeypatch):
    """A freeze builds beside the split and swaps it in at the end: a crash in the middle (here
    in the episode sampler) keeps every file of the split frozen before, and no temporary
    directory behind."""
    import objnav_mj.episodes.sampling as sampling
    from objnav_mj.episodes.splits import SplitSpec

    spec = SplitSpec(scene_seeds="9000", episodes_per_scene=2, episode_seed=5)
    build_split("tiny", tmp_path, spec)
    before = {p: p.read_bytes() for p in split_files(tmp_path, "tiny")}
    manifest = (tmp_path / "episodes" / "tiny.manifest.json").read_bytes()

    def crash(*args, **kwargs):
        raise RuntimeError("killed while sampling")

    monkeypatch.setattr(sampling, "generate_episodes_for_dir", crash)
    with pytest.raises(RuntimeError, match="killed while sampling"):
        build_split("tiny", tmp_path, spec.model_copy(update={"episode_seed": 6}))
    assert {p: p.read_bytes() for p in split_files(tmp_path, "tiny")} == before
    assert (tmp_path / "episodes" / "tiny.manifest.json").read_bytes() == manifest
    leftovers = [p.name for p in (tmp_path / "scenes").iterdir() if p.name.startswith(".")]
    assert leftovers == [] and verify_split_files("tiny", tmp_path, materialise=False) == []


def test_a_second_freeze_of_the_same_split_is_refused_while_one_runs(tmp_path):
    import fcntl

    from objnav_mj.episodes.splits import SplitSpec

    (tmp_path / "episodes").mkdir()
    lock = tmp_path / "episodes" / ".tiny.freeze.lock"
    with open(lock, "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX)  # what a running freeze holds
        spec = SplitSpec(scene_seeds="9000", episodes_per_scene=2, episode_seed=5)
        with pytest.raises(SplitError, match="another freeze-split of 'tiny' is running"):
            build_split("tiny", tmp_path, spec)
    assert not (tmp_path / "scenes" / "tiny").exists()
