"""The custom-agent docs name every field an agent gets, with its type, and the units of the
Python API's figures: checked against the dataclasses, so a new field cannot go undocumented."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest

from objnav_mj.bench import agent_api, api, runner
from objnav_mj.bench.agent_api import EpisodeStart
from objnav_mj.types import CameraIntrinsics, Observation

DOCS = Path(__file__).resolve().parents[2] / "docs" / "custom-agents.md"


def _custom_agents_section() -> str:
    text = DOCS.read_text()
    return text[text.index("## Custom agents") : text.index("## Episode files")]


@pytest.mark.parametrize("cls", [EpisodeStart, Observation, CameraIntrinsics])
def test_every_field_is_named_with_its_type(cls):
    docstring = agent_api.__doc__ or ""
    section = _custom_agents_section()
    for field in dataclasses.fields(cls):
        kind = str(field.type).split("[")[0].replace("np.", "").strip()
        in_docstring = re.search(rf"`{field.name}: [^`]*{kind.split('.')[-1]}", docstring)
        if cls is not CameraIntrinsics:
            assert in_docstring, f"agent_api docstring: {cls.__name__}.{field.name}: {kind}"
        assert f"`{field.name}`" in section or f"`{field.name}:" in section, field.name


def test_the_gym_observation_and_the_semantic_cost_are_explained():
    docstring = agent_api.__doc__ or ""
    for words in ("int index into `env.unwrapped.categories`", "shape (1,)", "agent_observation"):
        assert words in docstring
    assert "needs_semantic = False" in docstring and "second render pass" in docstring
    assert "examples/learned_detector_agent.py" in docstring
    assert "second full render pass" in _custom_agents_section()


def test_the_units_of_the_summary_figures_are_stated():
    assert "fractions in [0, 1]" in (api.evaluate.__doc__ or "")
    assert "fractions in [0, 1]" in (runner.RunSummary.__doc__ or "")
    assert "fractions in [0, 1]" in DOCS.read_text()
