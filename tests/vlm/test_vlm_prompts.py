"""Prompt templates: golden files, paper wording, dynamic parts."""

from __future__ import annotations

from pathlib import Path

import pytest

from objnav_mj.vlm import build_prompt
from objnav_mj.vlm.prompts import PROMPT_LEVELS, action_phrase, history_sentence, prompt_sha256

GOLDEN = Path(__file__).parent / "golden"
HISTORY = [
    "MOVE_FORWARD",
    "MOVE_FORWARD",
    "TURN_LEFT",
    "TURN_LEFT",
    "MOVE_FORWARD",
    "TURN_RIGHT",
    "TURN_LEFT",
    "TURN_RIGHT",
    "MOVE_FORWARD",
    "MOVE_FORWARD",
    "MOVE_FORWARD",
    "TURN_RIGHT",
]


@pytest.mark.parametrize("level", PROMPT_LEVELS)
def test_golden_with_map_and_history(level):
    expected = (GOLDEN / f"{level}_tv_monitor_map_history.txt").read_text()
    assert build_prompt(level, "tv_monitor", HISTORY, True) == expected


@pytest.mark.parametrize("level", PROMPT_LEVELS)
def test_golden_plain(level):
    expected = (GOLDEN / f"{level}_chair_plain.txt").read_text()
    assert build_prompt(level, "chair", None, False) == expected


def test_full_cot_keeps_the_papers_wording():
    text = build_prompt("full", "sofa", [], True)
    for sentence in (
        "You are a robot navigating an indoor environment in search of a sofa.",
        "The grey areas are obstacles and The robots direction is visible with an arrow.",
        "1. Identify what part of the house we are about to enter (choose from: [bedroom, "
        "living room, kitchen, corridor, bathroom]).",
        "Each probability score should be a number between 0 and 1, with two decimal places of "
        "precision.",
        "2. **Can a sofa Be Found Here?**: [Yes/No]",
        "3. **Have You Found the sofa?**: [Yes/No]",
    ):
        assert sentence in text
    assert "[TARGET_OBJECT]" not in text and "[IMAGES]" not in text


def test_map_sentence_only_with_map():
    for level in PROMPT_LEVELS:
        with_map = build_prompt(level, "bed", None, True)
        without = build_prompt(level, "bed", None, False)
        assert "top-down" in with_map or "top downview" in with_map
        assert "top-down" not in without and "top downview" not in without
        assert "red arrow" in with_map


def test_history_is_last_ten_with_the_keep_moving_instruction():
    text = build_prompt("full", "bed", HISTORY, False)
    sentence = history_sentence(HISTORY)
    assert sentence in text
    assert "last 10 actions" in sentence
    listed = sentence.split("were: ", 1)[1].split(". ", 1)[0].split(", ")
    assert listed == [action_phrase(a) for a in HISTORY[-10:]]
    assert "Maintain forward progress" in sentence and "avoid repetitive actions" in sentence


def test_empty_history_versus_not_sent():
    assert "not taken any actions" in build_prompt("basic", "bed", [], False)
    assert "actions yet" not in build_prompt("basic", "bed", None, False)
    assert "Your last" not in build_prompt("basic", "bed", None, False)


def test_action_names_from_agent_vocabularies():
    assert action_phrase("MOVE_FORWARD") == "go forward"
    assert action_phrase("turn_left") == "turn left"
    assert action_phrase("R") == "turn right"
    assert action_phrase("STOP") == "stop"
    assert action_phrase("jump_up") == "jump up"


def test_unknown_level_is_a_clear_error():
    with pytest.raises(ValueError, match="prompt level 'fancy' unknown"):
        build_prompt("fancy", "bed", None, True)


def test_prompt_hash_changes_with_target():
    a = prompt_sha256(build_prompt("full", "bed", None, True))
    b = prompt_sha256(build_prompt("full", "sofa", None, True))
    assert a != b and len(a) == 64


def test_the_history_slot_gives_the_prompt_filled_whole():
    """`build_prompt` fills a template once and puts each step's history line in its slot:
    the same text as filling the whole template with that history (`_fill`)."""
    import random

    from objnav_mj.vlm.prompts import StairsOnMap, _fill

    rng = random.Random(0)
    words = ["MOVE_FORWARD", "TURN_LEFT", "TURN_RIGHT", "STOP", "look up", "F"]
    for _ in range(400):
        level = rng.choice(PROMPT_LEVELS)
        with_map = rng.random() < 0.5
        stairs = rng.choice([None, StairsOnMap(None), StairsOnMap(1), StairsOnMap(-2)])
        history = None if rng.random() < 0.2 else rng.choices(words, k=rng.randint(0, 14))
        target = rng.choice(["chair", "tv_monitor", "potted_plant"])
        sentence = "" if history is None else history_sentence(history)
        want = _fill(level, target, sentence, with_map, stairs)
        assert build_prompt(level, target, history, with_map, stairs) == want
