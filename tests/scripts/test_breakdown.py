"""scripts/breakdown.py groups a run's records by where the goal is (mini: one two-storey and
one one-storey house) or by d0 bin."""

import json

from objnav_mj.episodes.schema import load_episodes
from objnav_mj.paths import data_root
from tests.testkit import load_script


def test_groups_follow_the_episode_info_and_house_storeys(tmp_path):
    root = data_root()
    episodes = load_episodes(root / "episodes" / "mini.json.gz")
    run = tmp_path / "frontier"
    run.mkdir()
    # succeed exactly on the same-storey episodes of the two-storey house
    two = {e.scene_id for e in episodes if e.info["cross_storey"]}
    records = [
        {
            "episode_id": e.episode_id,
            "scene_id": e.scene_id,
            "success": e.scene_id in two and not e.info["cross_storey"],
            "spl": 0.5 if e.scene_id in two and not e.info["cross_storey"] else 0.0,
        }
        for e in episodes
    ]
    (run / "episodes.jsonl").write_text("".join(json.dumps(r) + "\n" for r in records))
    table = load_script("breakdown").breakdown(
        [run], root / "episodes" / "mini.json.gz", root / "scenes"
    )
    rows = {r["goal"]: r for r in table.to_dict("records")}
    n_cross = sum(bool(e.info["cross_storey"]) for e in episodes)
    assert rows["multi-storey, other storey"]["N"] == n_cross
    assert rows["multi-storey, other storey"]["SR (%)"] == "0.0"
    assert rows["multi-storey, same storey"]["SR (%)"] == "100.0"
    assert rows["multi-storey, same storey"]["SPL (%)"] == "50.0"
    assert rows["one-storey house"]["N"] == sum(e.scene_id not in two for e in episodes)


def test_d0_groups_follow_the_episodes_geodesic_distance(tmp_path):
    from objnav_mj.episodes.stats import d0_stratum_label

    root = data_root()
    episodes = load_episodes(root / "episodes" / "mini.json.gz")
    run = tmp_path / "random"
    run.mkdir()
    # succeed exactly on the episodes shorter than 9 m
    short = {e.episode_id for e in episodes if e.info["geodesic_distance"] < 9.0}
    records = [
        {
            "episode_id": e.episode_id,
            "scene_id": e.scene_id,
            "success": e.episode_id in short,
            "spl": float(e.episode_id in short),
        }
        for e in episodes
    ]
    (run / "episodes.jsonl").write_text("".join(json.dumps(r) + "\n" for r in records))
    table = load_script("breakdown").breakdown(
        [run], root / "episodes" / "mini.json.gz", root / "scenes", "d0"
    )
    rows = table.to_dict("records")
    assert sum(r["N"] for r in rows) == len(episodes)
    for r in rows:
        lo = float(r["d0 (m)"].split("-")[0].lstrip("<>="))
        assert r["SR (%)"] == ("100.0" if lo < 9.0 else "0.0")
        assert r["d0 (m)"] in {d0_stratum_label(e.info["geodesic_distance"]) for e in episodes}
