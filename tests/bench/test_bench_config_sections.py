"""Run configs written before the agent's sections: every committed config.yaml loads with the
same settings, a flat dotted override lands in its section, and a run made with a flat config
resumes under its sectioned form (the identity check sees no difference)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from objnav_mj.agent.config import FLAT_KEY_PATHS
from objnav_mj.bench.config import (
    ConfigError,
    RunConfig,
    build_run_config,
    canonical_key,
    identity_dict,
    resolved_dict,
)
from objnav_mj.bench.rundir import RunDirError, check_compatible, load_run_config
from objnav_mj.paths import data_root

RESULTS = data_root() / "results"
COMMITTED = sorted(RESULTS.rglob("config.yaml"))


def _within(old: object, new: object) -> bool:
    """Every value `old` sets is the same in `new` (fields added since are left out)."""
    if isinstance(old, dict):
        return isinstance(new, dict) and all(_within(v, new.get(k)) for k, v in old.items())
    return old == new


def _flat_agent(path: Path) -> dict:
    return yaml.safe_load(path.read_text())["config"]["agent"]


def test_committed_configs_found_in_both_forms():
    """The committed runs hold flat configs (made before the sections) and sectioned ones (made
    since): the test below loads both."""
    assert len(COMMITTED) >= 20
    flat = [p for p in COMMITTED if "stop_radius_m" in _flat_agent(p)]
    sectioned = [p for p in COMMITTED if "stop_radius_m" in _flat_agent(p).get("goal", {})]
    assert len(flat) >= 5 and len(sectioned) >= 5


@pytest.mark.parametrize("path", COMMITTED, ids=lambda p: str(p.relative_to(RESULTS)))
def test_a_committed_flat_config_keeps_every_value_in_its_section(path: Path):
    raw = yaml.safe_load(path.read_text())["config"]
    config = RunConfig.model_validate(raw)
    agent = config.agent.model_dump(mode="json")
    for key, value in raw["agent"].items():
        node = agent
        for part in FLAT_KEY_PATHS.get(key, ()):
            node = node[part]
        assert _within(value, node[key]), key
    # the sectioned form it is written in now is the same run
    again = RunConfig.model_validate(resolved_dict(config))
    assert identity_dict(again) == identity_dict(config)


def test_a_flat_override_sets_the_sectioned_field_over_either_file_form(tmp_path):
    assert canonical_key("agent.stop_radius_m") == "agent.goal.stop_radius_m"
    assert canonical_key("agent.detector.kind") == "agent.detector.kind"
    flat = tmp_path / "flat.yaml"
    flat.write_text("agent:\n  stop_radius_m: 0.7\n  floor_holes: false\n")
    nested = tmp_path / "nested.yaml"
    nested.write_text(
        "agent:\n  goal:\n    stop_radius_m: 0.7\n  storeys:\n    floor_holes: false\n"
    )
    for f in (flat, nested):
        for key in ("agent.stop_radius_m", "agent.goal.stop_radius_m"):
            cfg = build_run_config(f, {}, [f"{key}=1.2"])
            assert cfg.agent.goal.stop_radius_m == 1.2 and cfg.agent.storeys.floor_holes is False


def test_a_file_setting_one_field_both_ways_is_one_line_error(tmp_path):
    f = tmp_path / "both.yaml"
    f.write_text("agent:\n  stop_radius_m: 0.7\n  goal:\n    stop_radius_m: 0.8\n")
    with pytest.raises(ConfigError) as exc:
        build_run_config(f)
    assert "goal.stop_radius_m" in str(exc.value) and "\n" not in str(exc.value)


def test_a_run_made_with_a_flat_config_resumes_under_the_sectioned_form(tmp_path):
    run = tmp_path / "frontier"
    run.mkdir()  # a committed run whose config.yaml is in the flat form
    shutil.copy(RESULTS / "mini_v1" / "frontier" / "config.yaml", run / "config.yaml")
    assert "goal" not in yaml.safe_load((run / "config.yaml").read_text())["config"]["agent"]
    episodes = data_root() / "episodes" / "mini_v1.json.gz"
    sectioned = tmp_path / "sectioned.yaml"
    sectioned.write_text(yaml.safe_dump(resolved_dict(load_run_config(run))))
    assert "goal" in yaml.safe_load(sectioned.read_text())["agent"]
    check_compatible(run, build_run_config(sectioned), episodes)  # no RunDirError
    changed = build_run_config(sectioned, {}, ["agent.stop_radius_m=1.0"])
    with pytest.raises(RunDirError, match=r"agent\.goal\.stop_radius_m"):
        check_compatible(run, changed, episodes)
