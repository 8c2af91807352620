"""parse_response against a corpus of realistic LLaVA-style answers, plus property tests."""

from __future__ import annotations

import math
from dataclasses import asdict, fields
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from objnav_mj.vlm import SCORE_KEYS, ParsedAnswer, parse_response
from objnav_mj.vlm.parser import FALLBACK_UNIFORM

CORPUS = yaml.safe_load((Path(__file__).parent / "corpus" / "responses.yaml").read_text())


def test_corpus_is_broad():
    assert len(CORPUS) >= 30
    assert len({c["id"] for c in CORPUS}) == len(CORPUS)
    styles = " ".join(c["style"] for c in CORPUS)
    for word in ("short-form", "bold", "percent", "0-10", "JSON", "table", "disagrees", "order"):
        assert word in styles, word


@pytest.mark.parametrize("case", CORPUS, ids=[c["id"] for c in CORPUS])
def test_corpus_case(case):
    answer = parse_response(case["text"])
    expected = case["expected"]
    for key, value in expected.items():
        got = getattr(answer, key)
        if key == "scores":
            assert set(got) == set(SCORE_KEYS)
            for action in SCORE_KEYS:
                assert got[action] == pytest.approx(value[action], abs=1e-9), (action, got)
        else:
            assert got == value, (key, got, value)


def test_scores_keep_paper_order_free_values():
    text = "Go forward: 0.8\nGo backward: 0.2\nTurn right: 0.1\nTurn left: 0.1"
    answer = parse_response(text)
    assert answer.scores == {"forward": 0.8, "backward": 0.2, "turn_left": 0.1, "turn_right": 0.1}
    assert answer.best_action() == "forward"


def test_out_of_range_values_are_clipped():
    answer = parse_response("Go forward: 250\nGo backward: 0\nTurn left: 0\nTurn right: 0")
    assert answer.scores["forward"] == 1.0
    assert answer.ok


def test_bare_integer_after_space_is_not_a_score():
    answer = parse_response("Go forward 2 steps, then turn left.")
    assert not answer.ok and answer.fallback_used


def test_non_string_input_never_raises():
    for value in (None, 42, b"F:0.5 B:0.1 L:0.2 R:0.2", ["Go forward: 1"], object()):
        answer = parse_response(value)
        assert isinstance(answer, ParsedAnswer)
    assert parse_response(b"F:0.5, B:0.1, L:0.2, R:0.2").scores["forward"] == 0.5


def test_to_dict_round_trip():
    answer = parse_response(CORPUS[0]["text"])
    again = ParsedAnswer.from_dict(answer.to_dict())
    assert again == answer


def test_to_dict_is_asdict_with_its_own_containers():
    for case in CORPUS:
        answer = parse_response(case["text"])
        d = answer.to_dict()
        assert d == asdict(answer) and list(d) == [f.name for f in fields(ParsedAnswer)]
        assert d["scores"] is not answer.scores and d["notes"] is not answer.notes


# ---- property tests ---------------------------------------------------------------------

_label_words = {
    "forward": ["Go forward", "go forward", "FORWARD", "Move forward", "F"],
    "backward": ["Go backward", "go backward", "BACKWARD", "Move backward", "B"],
    "turn_left": ["Turn left", "turn left", "TURN LEFT", "Left", "L"],
    "turn_right": ["Turn right", "turn right", "TURN RIGHT", "Right", "R"],
}
_tokens = st.sampled_from(
    [
        "Go forward",
        "Turn left",
        "turn right",
        "backward",
        "F:",
        "B:",
        "L:",
        "R:",
        ":",
        "-",
        "**",
        "*",
        "#",
        "|",
        "%",
        "/10",
        "0.",
        ".5",
        "1.0",
        "10",
        "100",
        "\n",
        " ",
        "?",
        "Yes",
        "No",
        "Part of the House",
        "Recommended Action",
        "Scores",
        "Probability Scores",
        "(",
        ")",
        "[",
        "]",
        "high",
        "low",
        "\u2013",
        "\u2022",
        "found",
        "room",
        "bathroom",
    ]
)
_token_text = st.lists(st.one_of(_tokens, st.text(max_size=6)), max_size=60).map("".join)


def _check_well_formed(answer: ParsedAnswer) -> None:
    assert set(answer.scores) == set(SCORE_KEYS)
    for value in answer.scores.values():
        assert value is not None and 0.0 <= value <= 1.0 and not math.isnan(value)
    assert answer.ok or answer.fallback_used
    if not answer.ok:
        assert all(v is None for v in answer.raw_scores.values())


@pytest.mark.slow  # ~6 s, nearly all of it hypothesis's own per-example cost
@settings(
    max_examples=10_000,
    deadline=None,
    suppress_health_check=list(HealthCheck),
    phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.shrink],
)
@given(st.text(max_size=200))
def test_never_raises_on_10000_arbitrary_texts(text):
    _check_well_formed(parse_response(text))


@settings(max_examples=500, deadline=None, suppress_health_check=list(HealthCheck))
@given(_token_text)
def test_never_raises_on_response_like_fragments(text):
    _check_well_formed(parse_response(text))


@settings(max_examples=300, deadline=None)
@given(
    st.lists(st.integers(0, 100), min_size=4, max_size=4),
    st.permutations(list(SCORE_KEYS)),
    st.sampled_from(["unit", "percent", "ten"]),
    st.sampled_from([": ", " = ", " - ", ": [", " ("]),
    st.booleans(),
    st.integers(0, 4),
)
def test_generated_score_blocks_are_read_exactly(values, order, scale, sep, bold, label_i):
    if scale == "ten":
        values = [v % 11 for v in values]
        if max(values) <= 1:
            values[0] = 7  # a 0-10 answer must show a value above 1 to be recognisable
    lines = ["Probability Scores for Each Action:"]
    for action in order:
        v = values[SCORE_KEYS.index(action)]
        written = {"unit": f"{v / 100:.2f}", "percent": f"{v}%", "ten": f"{v}"}[scale]
        label = _label_words[action][label_i]
        if bold:
            label = f"**{label}**"
        close = "]" if "[" in sep else (")" if "(" in sep else "")
        lines.append(f"- {label}{sep}{written}{close}")
    answer = parse_response("\n".join(lines))
    assert answer.ok and not answer.fallback_used
    div = {"unit": 100.0, "percent": 100.0, "ten": 10.0}[scale]
    for action in SCORE_KEYS:
        assert answer.scores[action] == pytest.approx(values[SCORE_KEYS.index(action)] / div)


def test_uniform_fallback_value_is_documented():
    assert parse_response("nothing here").scores == {a: FALLBACK_UNIFORM for a in SCORE_KEYS}


def test_prose_words_are_not_taken_for_field_labels():
    answer = parse_response("It is likely that the bed is elsewhere\nNo more info\nGo forward: 0.5")
    assert answer.can_be_found is None and answer.room_type is None
    heading = parse_response("## Can a bed be found here?\nNo\n## Room\nKitchen")
    assert heading.can_be_found is False and heading.room_type == "kitchen"
