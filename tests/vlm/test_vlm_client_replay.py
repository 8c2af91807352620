"""VLMClient records and the replay backend answering from them without a server."""

from __future__ import annotations

import gzip
import json

import pytest
from vlm_testkit import make_context, make_rgb

from objnav_mj.vlm import VLMClient, VLMConfig, VLMError, make_backend
from objnav_mj.vlm.backends.prior import PriorBackend
from objnav_mj.vlm.backends.replay import ReplayBackend
from objnav_mj.vlm.images import image_sha256
from objnav_mj.vlm.prompts import build_prompt, prompt_sha256

KEYS = {
    "exchange_id",
    "step",
    "target",
    "prompt_level",
    "with_map",
    "with_history",
    "prompt_sha256",
    "image_sha256",
    "not_built",
    "backend",
    "model",
    "response_text",
    "response_chars",
    "response_truncated",
    "latency_s",
    "prompt_tokens",
    "completion_tokens",
    "attempts",
    "parsed",
    "error",
}


def _run(client: VLMClient, n: int = 5) -> list:
    return [client.ask(make_rgb(s), make_context(s))[0] for s in range(n)]


def test_records_hold_hashes_text_cost_and_parse(tmp_path):
    client = VLMClient(PriorBackend(seed=0), log_path=tmp_path / "log.jsonl")
    answers = _run(client)
    assert len(client.exchanges) == 5
    rec = client.exchanges[3]
    assert set(rec) == KEYS
    json.dumps(client.exchanges)  # JSON-able
    ctx = make_context(3)
    prompt = build_prompt("full", "bed", ctx.action_history, True)
    assert rec["prompt_sha256"] == prompt_sha256(prompt)
    # the prior scorer reads the context, never pixels: no image is built or hashed for it
    assert rec["image_sha256"] == []
    assert rec["not_built"] == ["rgb_image", "map_image", "image_sha256"]
    assert rec["parsed"]["scores"] == answers[3].scores
    assert rec["prompt_tokens"] > 100 and rec["completion_tokens"] > 20
    assert rec["backend"] == "prior-scorer (no VLM)"
    assert len((tmp_path / "log.jsonl").read_text().splitlines()) == 5


def test_no_map_and_no_history_change_what_is_sent():
    client = VLMClient(
        PriorBackend(), send_map=False, send_action_history=False, prompt_level="none"
    )
    client.ask(make_rgb(1), make_context(1))
    rec = client.exchanges[0]
    assert rec["not_built"] == ["rgb_image", "image_sha256"]
    assert rec["prompt_sha256"] == prompt_sha256(build_prompt("none", "bed", None, False))


def test_replay_reproduces_a_run_from_its_log(tmp_path):
    log = tmp_path / "log.jsonl"
    original = VLMClient(PriorBackend(seed=5), log_path=log)
    first = _run(original)
    replayed = VLMClient(make_backend(VLMConfig(backend="replay", replay_log=log)))
    second = _run(replayed)
    assert second == first
    assert [r["response_text"] for r in replayed.exchanges] == [
        r["response_text"] for r in original.exchanges
    ]
    assert replayed.exchanges[0]["backend"] == "replay"


def test_replay_reads_records_nested_in_episode_files(tmp_path):
    original = VLMClient(PriorBackend(seed=1))
    _run(original, 3)
    path = tmp_path / "steps" / "ep1.json.gz"
    path.parent.mkdir()
    with gzip.open(path, "wt") as fh:
        json.dump({"episode_id": "ep1", "vlm_exchanges": original.exchanges}, fh)
    backend = ReplayBackend(tmp_path)
    assert len(backend) == 3
    client = VLMClient(backend)
    assert _run(client, 3)[2].scores == original.exchanges[2]["parsed"]["scores"]


def test_replay_misses_are_clear_errors(tmp_path):
    client = VLMClient(PriorBackend())
    _run(client, 2)
    replay = VLMClient(ReplayBackend(client.exchanges))
    with pytest.raises(VLMError, match=r"no exchange for prompt [0-9a-f]{12} with 2 image"):
        replay.ask(make_rgb(9), make_context(9))
    assert replay.exchanges[-1]["error"]  # the miss is recorded too


def test_replay_log_errors_name_the_file(tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"a": 1}\nnot json\n')
    with pytest.raises(VLMError, match=r"bad\.jsonl line 2"):
        ReplayBackend(bad)
    with pytest.raises(VLMError, match="does not exist"):
        ReplayBackend(tmp_path / "missing.jsonl")
    with pytest.raises(VLMError, match="replay_log"):
        make_backend(VLMConfig(backend="replay"))


def test_stats_count_parse_failures():
    client = VLMClient(PriorBackend(format_error=1.0))
    _run(client, 4)
    stats = client.stats()
    assert stats["vlm_calls"] == 4 and stats["parse_failures"] == 4
    assert stats["vlm_tokens"] > 0 and stats["vlm_latency_s"] >= 0
    client.reset()
    assert client.exchanges == [] and client.stats()["vlm_calls"] == 0


def test_config_rejects_unknown_keys_and_values():
    with pytest.raises(ValueError, match="backend"):
        VLMConfig(backend="gpt")
    with pytest.raises(ValueError, match="tempreature"):
        VLMConfig(tempreature=0.1)
    with pytest.raises(ValueError, match="prompt_level"):
        VLMClient(PriorBackend(), prompt_level="deep")


def test_replay_tolerates_changed_pixels_when_the_step_is_unambiguous():
    original = VLMClient(PriorBackend(seed=2))
    _run(original, 3)
    replay = VLMClient(ReplayBackend(original.exchanges))
    shifted = make_rgb(1).copy()
    shifted[0, 0, 0] ^= 1  # one bit off, as another GL driver might render
    answer, record = replay.ask(shifted, make_context(1))
    assert record["response_text"] == original.exchanges[1]["response_text"]
    doubled = VLMClient(ReplayBackend(original.exchanges + original.exchanges))
    with pytest.raises(VLMError, match="no exchange"):
        doubled.ask(shifted, make_context(1))  # two candidates: refuse to guess


def test_a_replay_gzip_bomb_or_deep_nesting_is_one_line(tmp_path, monkeypatch):
    from objnav_mj.vlm import exchange

    bomb = tmp_path / "steps.json.gz"
    with gzip.open(bomb, "wb") as gz:
        for _ in range(32):
            gz.write(b" " * (1 << 20))
    monkeypatch.setattr(exchange, "MAX_REPLAY_FILE_BYTES", 4 * 1024 * 1024)
    with pytest.raises(VLMError, match="decompresses to more than 4194304 bytes"):
        exchange.load_exchanges(bomb)
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(VLMError, match="nested too deeply"):
        exchange.load_exchanges(deep)


class PixelReadingPrior(PriorBackend):
    """The prior scorer declared as reading images: it gets the egocentric and map images."""

    reads_images = True


def test_a_backend_that_reads_images_gets_them_hashed():
    client = VLMClient(PixelReadingPrior(seed=0))
    plain = VLMClient(PriorBackend(seed=0))
    answers = [c.ask(make_rgb(3), make_context(3))[0] for c in (client, plain)]
    rec = client.exchanges[0]
    assert rec["image_sha256"][0] == image_sha256(make_rgb(3)) and len(rec["image_sha256"]) == 2
    assert rec["not_built"] == []
    # the images change nothing else: same prompt, same answer
    assert rec["prompt_sha256"] == plain.exchanges[0]["prompt_sha256"]
    assert answers[0] == answers[1]
