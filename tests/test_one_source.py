"""Shared facts are written once (objnav_mj/constants.py) and imported everywhere else."""

from __future__ import annotations

import re

import pytest
import yaml

from objnav_mj import constants
from objnav_mj.paths import PACKAGE_DIR

SOURCES = sorted(PACKAGE_DIR.rglob("*.py"))

# a fact's literal spelling -> the one module allowed to hold it
FACTS = {
    "goal categories": r"\"toilet\",\s*\"tv_monitor\",\s*\"plant\"",
    "score keys": r"\"backward\",\s*\"turn_left\",\s*\"turn_right\"",
    "angle wrapping": r"%\s*\(2(\.0)?\s*\*\s*(math|np)\.pi\)",
    "vertical field of view": r"math\.atan\(math\.tan\(",
    "agent radius": r"^\s*\w*(AGENT_)?RADIUS\w*\s*(:\s*\w+\s*)?=\s*0\.18\b",
    "room types": r"^ROOM_TYPES\b",
    "validation-error formatter": r"exc\.errors\(\)\[0\]",
}
HOMES = {"validation-error formatter": "errors.py"}


def test_sources_found():
    assert len(SOURCES) > 50 and PACKAGE_DIR / "constants.py" in SOURCES


@pytest.mark.parametrize("fact", sorted(FACTS))
def test_fact_defined_once(fact: str):
    pattern = re.compile(FACTS[fact], re.M)
    where = [
        p.relative_to(PACKAGE_DIR).as_posix() for p in SOURCES if pattern.search(p.read_text())
    ]
    assert where == [HOMES.get(fact, "constants.py")], where


EMBODIMENT_FACTS = {
    "forward step": r"(?i)step\w*\s*(:[^=\n]*)?=\s*(Field\(\s*)?0\.25\b",
    "turn angle": r"(?i)turn\w*\s*(:[^=\n]*)?=\s*(Field\(\s*|math\.radians\(\s*)?30(\.0*)?\b"
    r"|radians\(\s*30(\.0*)?\s*\)",
    "horizontal field of view": r"(?<![\w.])79(\.0*)?(?![\w.])",
    "obstacle band start": r"(?i)obstacle_min_height\s*(:[^=\n]*)?=\s*(Field\(\s*)?0\.15\b"
    r"|\+ 0\.15 or",
}
"""The robot's step, turn, camera HFOV and obstacle band start, as literals: only constants.py
spells them (code and data files alike, e.g. the prior scorer's table)."""


@pytest.mark.parametrize("fact", sorted(EMBODIMENT_FACTS))
def test_embodiment_literal_only_in_constants(fact: str):
    pattern = re.compile(EMBODIMENT_FACTS[fact], re.M)
    files = sorted(p for p in PACKAGE_DIR.rglob("*") if p.suffix in (".py", ".yaml"))
    where = [p.relative_to(PACKAGE_DIR).as_posix() for p in files if pattern.search(p.read_text())]
    assert where == ["constants.py"], where


def test_cooccurrence_rooms_are_the_room_types_in_words():
    table = yaml.safe_load((PACKAGE_DIR / "vlm" / "cooccurrence.yaml").read_text())
    assert set(table["rooms"]) == {constants.room_words(t) for t in constants.ROOM_TYPES}


def test_wrap_angle_range_on_floats_and_arrays():
    import numpy as np

    assert constants.wrap_angle(3 * np.pi) == pytest.approx(-np.pi)
    out = constants.wrap_angle(np.array([0.0, 7.0, -7.0]))
    assert ((out >= -np.pi) & (out < np.pi)).all() and out[0] == 0.0
    assert isinstance(constants.wrap_angle(1.0), float)
