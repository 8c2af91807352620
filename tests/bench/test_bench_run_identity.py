"""What a run directory records about its code and data: a custom agent's source is part of
the identity (a changed agent is refused, the old one resumes), and the scene generator
version comes from the split's manifest, not from the code's default."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import yaml

from objnav_mj.bench import evaluate
from objnav_mj.bench.agent_api import factory_source
from objnav_mj.bench.rundir import RunDirError, scene_generator_version
from objnav_mj.paths import data_root

FAST = ("sim.max_steps=40", "sim.width=160", "sim.height=120")

AGENT = """
from objnav_mj.types import Action


class Turner:
    def reset(self, episode):
        self.left = TURNS

    def act(self, obs):
        self.left -= 1
        return Action.TURN_LEFT if self.left >= 0 else Action.STOP


def make_agent():
    return Turner()
"""


@pytest.fixture()
def agent_module(tmp_path, monkeypatch) -> Path:
    """An agent module of the user's own, importable as `identity_agent`."""
    folder = tmp_path / "mine"
    folder.mkdir()
    monkeypatch.syspath_prepend(str(folder))
    path = folder / "identity_agent.py"
    path.write_text("TURNS = 2\n" + AGENT)
    yield path
    import sys

    sys.modules.pop("identity_agent", None)


def test_the_agent_source_is_its_module_file_or_its_package(agent_module):
    first = factory_source("identity_agent:make_agent")
    assert first["file"].endswith("identity_agent.py") and len(first["sha256"]) == 64
    agent_module.write_text("TURNS = 3\n" + AGENT)
    assert factory_source("identity_agent:make_agent")["sha256"] != first["sha256"]
    installed = factory_source("yaml:safe_load")  # a module installed from a package
    assert installed == {"package": "PyYAML", "version": yaml.__version__}


def test_a_changed_agent_is_refused_and_the_old_one_resumes(agent_module, tmp_path, mini_split):
    def run():
        return evaluate(
            "identity_agent:make_agent",
            split="mini_v1",
            max_episodes=1,
            workers=1,
            out=tmp_path / "run",
            overrides=[*FAST, *mini_split.overrides()],
        )

    assert run().ran == 1
    doc = yaml.safe_load((tmp_path / "run" / "config.yaml").read_text())
    assert (
        doc["data"]["agent_source"]["sha256"]
        == factory_source("identity_agent:make_agent")["sha256"]
    )
    original = agent_module.read_text()
    agent_module.write_text(original.replace("TURNS = 2", "TURNS = 5"))
    with pytest.raises(RunDirError, match="another version of agent 'identity_agent:make_agent'"):
        run()
    agent_module.write_text(original)
    again = run()
    assert (again.ran, again.skipped) == (0, 1)


def test_a_v2_run_records_the_manifests_scene_generator(tmp_path):
    summary = evaluate(
        "tests.bench.custom_agents:make_turner",
        split="mini",
        max_episodes=1,
        workers=1,
        out=tmp_path / "v2",
        overrides=list(FAST),
    )
    doc = yaml.safe_load((summary.run_dir / "config.yaml").read_text())
    manifest = json.loads((data_root() / "episodes" / "mini.manifest.json").read_text())
    assert doc["software"]["scene_generator"] == manifest["scene_generator_version"]
    assert doc["software"]["scene_generator"].startswith("2.")


def test_an_episode_file_without_a_manifest_reads_the_scenes_metadata(tmp_path, mini_split):
    assert scene_generator_version(mini_split.episodes).startswith("1.")  # its manifest
    copy = tmp_path / "eps.json.gz"
    shutil.copy(mini_split.episodes, copy)
    assert scene_generator_version(copy) == "unknown"
    ids = ["mini_v1/house_9000.xml"]
    assert scene_generator_version(copy, mini_split.scenes_root, ids).startswith("1.")
