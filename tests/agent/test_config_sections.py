"""AgentConfig in sections: every leaf described, flat names mapped onto their sections, and the
generated field reference in docs/ up to date."""

from __future__ import annotations

from pathlib import Path

import pytest
from pydantic import BaseModel, Field, ValidationError

from objnav_mj.agent.config import (
    FLAT_KEY_PATHS,
    AgentConfig,
    AgentSection,
    flat_key_paths,
    nest_flat_keys,
)
from tests.testkit import load_script

ROOT = Path(__file__).parents[2]


def _leaves(model: type[BaseModel], prefix: str = "") -> dict[str, object]:
    """Dotted name -> FieldInfo of every non-section field of a model and its sections."""
    out: dict[str, object] = {}
    for name, field in model.model_fields.items():
        ann = field.annotation
        if isinstance(ann, type) and issubclass(ann, BaseModel):
            out.update(_leaves(ann, f"{prefix}{name}."))
        else:
            out[f"{prefix}{name}"] = field
    return out


def test_at_most_25_top_level_fields_and_every_leaf_described():
    assert len(AgentConfig.model_fields) <= 25
    leaves = _leaves(AgentConfig)
    assert len(leaves) > 120  # every setting is still there
    undescribed = sorted(k for k, f in leaves.items() if not (f.description or "").strip())
    assert undescribed == []
    multiline = sorted(k for k, f in leaves.items() if "\n" in f.description)
    assert multiline == []


def test_flat_table_covers_every_section_leaf_once():
    section_leaves = {
        k.rsplit(".", 1)[-1]: tuple(k.split(".")[:-1])
        for k in _leaves(AgentConfig)
        if "." in k and not k.startswith("detector.")
    }
    assert FLAT_KEY_PATHS == section_leaves
    assert FLAT_KEY_PATHS["stop_radius_m"] == ("goal",)
    assert FLAT_KEY_PATHS["side_flight_slope"] == ("storeys", "side_flight")


def test_flat_and_sectioned_forms_build_the_same_config():
    flat = AgentConfig(stop_radius_m=1.1, side_flight_slope=(0.4, 0.7), map_size_m=32.0)
    nested = AgentConfig.model_validate(
        {
            "goal": {"stop_radius_m": 1.1},
            "storeys": {"side_flight": {"side_flight_slope": [0.4, 0.7]}},
            "mapping": {"map_size_m": 32.0},
        }
    )
    assert flat == nested and flat.goal.stop_radius_m == 1.1
    assert flat.model_dump() != AgentConfig().model_dump()


def test_a_setting_given_both_ways_differently_is_refused_naming_both():
    with pytest.raises(ValidationError, match=r"stop_radius_m.*goal\.stop_radius_m"):
        AgentConfig.model_validate({"stop_radius_m": 1.0, "goal": {"stop_radius_m": 0.8}})
    same = AgentConfig.model_validate({"stop_radius_m": 0.8, "goal": {"stop_radius_m": 0.8}})
    assert same.goal.stop_radius_m == 0.8


def test_nest_flat_keys_leaves_its_input_alone():
    raw = {"variant": "frontier", "stop_radius_m": 1.0, "goal": {"same_object_m": 0.5}}
    nested = nest_flat_keys(raw)
    assert nested == {"variant": "frontier", "goal": {"same_object_m": 0.5, "stop_radius_m": 1.0}}
    assert raw == {"variant": "frontier", "stop_radius_m": 1.0, "goal": {"same_object_m": 0.5}}


def test_an_unknown_flat_key_is_still_an_error():
    with pytest.raises(ValidationError, match="stop_radius"):
        AgentConfig.model_validate({"stop_radius": 1.0})


def test_a_leaf_name_used_in_two_sections_is_refused():
    class A(AgentSection):
        reach_m: float = Field(1.0, description="a")

    class B(AgentSection):
        reach_m: float = Field(2.0, description="b")

    class Twice(BaseModel):
        a: A = Field(default_factory=A)
        b: B = Field(default_factory=B)

    assert flat_key_paths(A, ("a",)) == {"reach_m": ("a",)}
    with pytest.raises(TypeError, match="reach_m"):
        flat_key_paths(Twice)


def test_the_committed_field_reference_is_up_to_date():
    module = load_script("make_config_reference")
    assert (ROOT / "docs" / "config-reference.md").read_text() == module.render(), (
        "docs/config-reference.md is stale: run python scripts/make_config_reference.py"
    )


def test_the_reference_lists_every_leaf_with_its_default():
    text = load_script("make_config_reference").render()
    for dotted in _leaves(AgentConfig):
        name = dotted.rsplit(".", 1)[-1]
        assert f"| `{name}` |" in text, dotted
    assert "| `stop_radius_m` | float | `0.9` | > 0 |" in text
    assert "## `agent.storeys.side_flight`" in text
