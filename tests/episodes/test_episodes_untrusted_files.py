"""Episode files and split manifests as an attacker would write them: a FIFO, a gzip bomb, a
million episodes sharing one goal list, manifest keys that climb out of the data root. Each is a
one-line error within seconds, with bounded memory, before anything is written."""

from __future__ import annotations

import gzip
import hashlib
import json
import os
import tracemalloc

import pytest

from objnav_mj.episodes import schema, splits
from objnav_mj.episodes.schema import EpisodeFileError, load_episodes
from objnav_mj.episodes.splits import SplitError, materialise_scene, read_manifest
from objnav_mj.safe_io import read_regular


def _goal() -> dict:
    return {"instance_id": 3, "object_category": "chair", "position": [1, 2, 0],
            "view_points": [[1, 2, 0]]}  # fmt: skip


def _episode(i: int) -> dict:
    return {"episode_id": f"e{i}", "scene_id": "val/h.xml", "start_position": [4, 1, 0],
            "start_rotation": [1, 0, 0, 0], "object_category": "chair"}  # fmt: skip


def _shared_doc(n: int) -> dict:
    return {
        "schema_version": 1,
        "goals_by_category": {"val/h.xml_chair": [_goal()]},
        "episodes": [_episode(i) for i in range(n)],
    }


def _gzip_stream(path, chunks) -> None:
    """Write a gzip file from byte chunks without holding the whole payload."""
    with gzip.open(path, "wb", compresslevel=9) as gz:
        for chunk in chunks:
            gz.write(chunk)


def _peak_mb(fn, *args, **kwargs) -> float:
    """Peak Python-allocated memory (MB) while fn runs; fn must raise EpisodeFileError."""
    tracemalloc.start()
    try:
        with pytest.raises(EpisodeFileError, match="more than"):
            fn(*args, **kwargs)
        return tracemalloc.get_traced_memory()[1] / 1e6
    finally:
        tracemalloc.stop()


@pytest.mark.timeout(30)
@pytest.mark.parametrize("name", ["eps.json.gz", "eps.json"])
def test_a_fifo_is_refused_at_once(tmp_path, name):
    fifo = tmp_path / name
    os.mkfifo(fifo)
    with pytest.raises(EpisodeFileError, match="is a FIFO, not a regular file") as err:
        load_episodes(fifo)
    assert str(fifo) in str(err.value) and "\n" not in str(err.value)


def test_a_directory_is_refused(tmp_path):
    with pytest.raises(EpisodeFileError, match="is a directory"):
        load_episodes(tmp_path)


def test_a_gzip_bomb_stops_at_the_cap(tmp_path, monkeypatch):
    """Whitespace inside valid JSON compresses about 1000:1 (1 GiB in 1 MB): refused once the
    decompressed bytes pass the cap, never inflated whole. 256 MiB under a 16 MiB cap here."""
    path = tmp_path / "bomb.json.gz"
    head = json.dumps(_shared_doc(1))[:-1].encode()
    _gzip_stream(path, [head, *([b" " * (1 << 24)] * 16), b"}"])
    assert path.stat().st_size < 1024 * 1024
    monkeypatch.setattr(schema, "MAX_EPISODE_FILE_BYTES", 16 * 1024 * 1024)
    assert _peak_mb(load_episodes, path) < 40  # the cap plus a chunk, not 256 MiB


def test_the_real_cap_refuses_a_bomb_just_over_it(tmp_path):
    path = tmp_path / "bomb.json.gz"
    cap = schema.MAX_EPISODE_FILE_BYTES
    _gzip_stream(path, [b" " * (1 << 20)] * (cap // (1 << 20) + 1))
    with pytest.raises(EpisodeFileError, match="decompresses to more than"):
        load_episodes(path)


def test_an_oversized_plain_file_is_refused_unread(tmp_path):
    path = tmp_path / "big.json"
    with open(path, "wb") as fh:
        fh.truncate(schema.MAX_EPISODE_FILE_BYTES + 1)  # sparse: no disk, no time
    with pytest.raises(EpisodeFileError, match="larger than"):
        load_episodes(path)


def test_truncated_and_corrupt_gzip_are_one_line(tmp_path):
    good = gzip.compress(json.dumps(_shared_doc(3)).encode())
    for name, data in (
        ("cut.json.gz", good[: len(good) // 2]),
        ("bad.json.gz", good[:10] + b"x" * 50),
    ):
        path = tmp_path / name
        path.write_bytes(data)
        with pytest.raises(EpisodeFileError, match="not a valid gzip file") as err:
            load_episodes(path)
        assert name in str(err.value) and "\n" not in str(err.value)


def test_concatenated_gzip_members_still_load(tmp_path):
    text = json.dumps(_shared_doc(2)).encode()
    path = tmp_path / "two.json.gz"
    path.write_bytes(gzip.compress(text[:20]) + gzip.compress(text[20:]))
    assert [e.episode_id for e in load_episodes(path)] == ["e0", "e1"]


def test_shared_goals_are_validated_once_and_shared(tmp_path):
    path = tmp_path / "eps.json.gz"
    path.write_bytes(gzip.compress(json.dumps(_shared_doc(50)).encode()))
    eps = load_episodes(path)
    assert len(eps) == 50
    assert len({id(g) for e in eps for g in e.goals}) == 1  # one Goal object, not 50 copies


def test_a_bad_shared_goal_names_its_key(tmp_path):
    doc = _shared_doc(3)
    doc["goals_by_category"]["val/h.xml_chair"][0]["position"][0] = float("nan")
    path = tmp_path / "eps.json.gz"
    path.write_bytes(gzip.compress(json.dumps(doc, allow_nan=True).encode()))
    with pytest.raises(EpisodeFileError, match=r"goals_by_category\['val/h.xml_chair'\]"):
        load_episodes(path)


def test_max_episodes_validates_only_the_first_k(tmp_path):
    doc = _shared_doc(5)
    doc["episodes"][4]["start_position"] = [float("nan"), 0, 0]
    path = tmp_path / "eps.json.gz"
    path.write_bytes(gzip.compress(json.dumps(doc, allow_nan=True).encode()))
    assert [e.episode_id for e in load_episodes(path, max_episodes=4)] == [
        "e0", "e1", "e2", "e3"
    ]  # fmt: skip
    with pytest.raises(EpisodeFileError, match="episode 'e4'"):
        load_episodes(path)


def test_a_million_episodes_sharing_goals_are_refused_small(tmp_path, monkeypatch):
    """The issue's file of 10^6 episodes sharing one goal list (scaled down with the cap):
    refused by the byte cap in bounded memory, even with --max-episodes."""
    path = tmp_path / "million.json.gz"
    row = json.dumps(_episode(0)).encode()
    goal = json.dumps(_goal()).encode()
    head = b'{"schema_version":1,"goals_by_category":{"val/h.xml_chair":[' + goal + b"]},"
    _gzip_stream(
        path, [head + b'"episodes":[', *((row + b",") * 10_000 for _ in range(10)), row, b"]}"]
    )
    monkeypatch.setattr(schema, "MAX_EPISODE_FILE_BYTES", 8 * 1024 * 1024)
    assert _peak_mb(load_episodes, path, max_episodes=5) < 30


def test_too_many_episodes_are_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(schema, "MAX_EPISODES", 10)
    path = tmp_path / "eps.json.gz"
    path.write_bytes(gzip.compress(json.dumps(_shared_doc(11)).encode()))
    with pytest.raises(EpisodeFileError, match="11 episodes, more than 10"):
        load_episodes(path)


def test_read_regular_refuses_a_symlink_when_asked(tmp_path):
    target = tmp_path / "t.txt"
    target.write_text("x")
    link = tmp_path / "l.txt"
    link.symlink_to(target)
    assert read_regular(link, 10, EpisodeFileError) == b"x"
    with pytest.raises(EpisodeFileError, match="is a symlink"):
        read_regular(link, 10, EpisodeFileError, follow_symlinks=False)


# ---- split manifests ------------------------------------------------------------------------


def _manifest(root, name: str, files: dict[str, str]) -> None:
    path = splits.manifest_path(root, name)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"manifest_version": 1, "files": files}))


@pytest.mark.parametrize(
    "key",
    [
        "scenes/val/../../../outside/house_5.xml",
        "scenes/val/../../house_5.xml",
        "/etc/house_5.xml",
        "scenes//val/house_5.xml",
        "scenes/val/.house_5.xml",
        "scenes\\val\\house_5.xml",
    ],
)
def test_manifest_keys_cannot_leave_the_data_root(tmp_path, key):
    root = tmp_path / "data"
    _manifest(root, "val", {key: hashlib.sha256(b"x").hexdigest()})
    with pytest.raises(SplitError, match="files key") as err:
        read_manifest(root, "val")
    assert "\n" not in str(err.value)
    with pytest.raises(SplitError, match="files key"):
        materialise_scene("val", root, "house_5.xml")
    assert sorted(p.name for p in tmp_path.rglob("*") if p.is_file()) == ["val.manifest.json"]


def test_a_manifest_with_bad_digests_or_json_is_one_line(tmp_path):
    root = tmp_path / "data"
    _manifest(root, "val", {"scenes/val/house_5.xml": "abc"})
    with pytest.raises(SplitError, match="sha256"):
        read_manifest(root, "val")
    splits.manifest_path(root, "val").write_text("[" * 100_000)
    with pytest.raises(SplitError, match="nested too deeply"):
        read_manifest(root, "val")


def test_worker_payloads_share_one_dumped_goal_list(tmp_path):
    from objnav_mj.bench.runner import worker_payloads

    path = tmp_path / "eps.json.gz"
    path.write_bytes(gzip.compress(json.dumps(_shared_doc(20)).encode()))
    eps = load_episodes(path)
    payloads = worker_payloads(eps)
    assert len({id(p["goals"]) for p in payloads}) == 1
    assert payloads[3] == eps[3].model_dump(mode="json")  # the same content as a plain dump
