"""The variant and backend tables are the one source of the names the configs and CLI accept."""

from __future__ import annotations

import typing

import pytest
from click.testing import CliRunner

from objnav_mj.agent.config import AgentConfig
from objnav_mj.bench.config import build_run_config
from objnav_mj.cli import main
from objnav_mj.variants import AGENT_CHOICES, AGENT_VARIANTS, VLM_BACKENDS, load_factory
from objnav_mj.vlm.config import VLMConfig
from objnav_mj.vlm.factory import make_backend


def test_config_types_are_the_tables():
    variant = AgentConfig.model_fields["variant"].annotation
    backend = VLMConfig.model_fields["backend"].annotation
    assert typing.get_args(variant) == tuple(AGENT_VARIANTS)
    assert typing.get_args(backend) == tuple(VLM_BACKENDS)
    assert AgentConfig().variant == "full" and VLMConfig().backend == "prior"


@pytest.mark.parametrize("name", list(AGENT_CHOICES))
def test_every_agent_choice_builds_its_run_config(name: str):
    config = build_run_config(None, AGENT_CHOICES[name].flags)
    assert config.agent_label == name
    expected = name in AGENT_VARIANTS and AGENT_VARIANTS[name].uses_vlm
    assert config.uses_vlm == expected


@pytest.mark.parametrize("name", list(VLM_BACKENDS))
def test_every_backend_has_a_builder(name: str):
    assert callable(load_factory(VLM_BACKENDS[name].builder))


def test_make_backend_builds_the_offline_ones():
    assert type(make_backend(VLMConfig(backend="prior"))).__name__ == "PriorBackend"
    assert type(make_backend(VLMConfig(backend="uniform"))).__name__ == "UniformBackend"


def test_cli_help_and_errors_list_the_tables():
    res = CliRunner().invoke(main, ["run", "--help"])
    text = " ".join(res.output.split())  # click wraps the help text
    assert " | ".join(AGENT_CHOICES) in text and " | ".join(VLM_BACKENDS) in text
    res = CliRunner().invoke(main, ["run", "--agent", "nope"])
    assert res.exit_code == 2 and ", ".join(AGENT_CHOICES) in res.output
    res = CliRunner().invoke(main, ["run", "--vlm", "nope"])
    assert res.exit_code == 2 and ", ".join(VLM_BACKENDS) in res.output
