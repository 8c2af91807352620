"""RunConfig: YAML files, flags, dotted overrides, one-line errors naming the key."""

from __future__ import annotations

import pytest

from objnav_mj.bench.config import ConfigError, build_run_config, identity_dict
from objnav_mj.paths import configs_dir


def test_precedence_file_then_flags_then_overrides(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("seed: 3\nsim:\n  max_steps: 100\nagent:\n  variant: random\n")
    cfg = build_run_config(f, {"seed": 5, "agent.variant": None}, ["sim.max_steps=7"])
    assert (cfg.seed, cfg.sim.max_steps, cfg.agent.variant) == (5, 7, "random")


def test_override_values_parse_as_yaml():
    cfg = build_run_config(None, {}, ["agent.use_map_image=false", "sim.hfov_deg=90.5"])
    assert cfg.agent.use_map_image is False and cfg.sim.hfov_deg == 90.5


@pytest.mark.parametrize(
    "override,needle",
    [
        ("sim.max_stepz=3", "'sim.max_stepz'"),
        ("agentt.variant=full", "'agentt.variant'"),
        ("sim.max_steps=lots", "'sim.max_steps'"),
        ("agent.variant=clever", "'agent.variant'"),
        ("seed.x=1", "'seed.x'"),
        ("novalue", "key=value"),
    ],
)
def test_bad_override_names_the_key_in_one_line(override, needle):
    with pytest.raises(ConfigError) as exc:
        build_run_config(None, {}, [override])
    msg = str(exc.value)
    assert needle in msg and "\n" not in msg


def test_bad_key_in_yaml_names_file_and_key(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("sim:\n  max_steps: 10\n  colour: red\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml.*'sim\.colour'"):
        build_run_config(f)


def test_unreadable_yaml_names_the_file(tmp_path):
    f = tmp_path / "broken.yaml"
    f.write_text("sim: [unclosed\n")
    with pytest.raises(ConfigError, match="broken.yaml"):
        build_run_config(f)


def test_every_shipped_config_loads_and_differs_where_it_should():
    names = sorted(p.stem for p in configs_dir().glob("*.yaml"))
    assert {"full", "no_cot", "no_action_history", "no_obstacle_map", "frontier", "random"} <= set(
        names
    )
    assert {f"prompt_{lvl}" for lvl in ("none", "basic", "intermediate", "full")} <= set(names)
    cfgs = {n: build_run_config(configs_dir() / f"{n}.yaml") for n in names}
    assert cfgs["no_cot"].agent.prompt_level == "none"
    assert cfgs["no_action_history"].agent.use_action_history is False
    assert cfgs["no_obstacle_map"].agent.use_map_image is False
    assert identity_dict(cfgs["prompt_full"]) == identity_dict(cfgs["full_paper"])
    assert cfgs["full"].agent.exploration.frontier_prior == "learned"
    assert cfgs["full_paper"].agent.exploration.frontier_prior == "none"
    assert identity_dict(cfgs["prompt_none"]) == identity_dict(cfgs["no_cot"])
    assert cfgs["oracle"].oracle and cfgs["random"].agent.variant == "random"


def test_oracle_identity_ignores_agent_and_vlm_settings():
    """The oracle reads neither: a new default detector or VLM keeps its runs resumable."""
    base = build_run_config(None, {}, ["oracle=true"])
    other = build_run_config(None, {}, ["oracle=true", "agent.detector=gt_noisy", "vlm.seed=5"])
    assert identity_dict(base) == identity_dict(other)
    moved = build_run_config(None, {}, ["oracle=true", "sim.max_steps=100"])
    assert identity_dict(moved) != identity_dict(base)
    agent = build_run_config(None, {}, ["agent.detector=gt_noisy"])
    assert identity_dict(agent) != identity_dict(build_run_config(None, {}, []))


def test_noise_model_settings_without_a_kind_are_refused_naming_them(tmp_path):
    """A config written before detector.kind existed would silently run the learned detector."""
    old = tmp_path / "old.yaml"
    old.write_text("agent:\n  detector:\n    miss_base: 0.1\n    stride: 2\n")
    with pytest.raises(ConfigError) as exc:
        build_run_config(old, {}, [])
    msg = str(exc.value)
    assert str(old) in msg and "miss_base, stride" in msg and "kind" in msg
    with pytest.raises(ConfigError, match="false_positive_rate"):
        build_run_config(None, {}, ["agent.detector.false_positive_rate=0.1"])
    named = build_run_config(
        None, {}, ["agent.detector.kind=gt_noisy", "agent.detector.miss_base=0.3"]
    )
    assert (named.agent.detector.kind, named.agent.detector.miss_base) == ("gt_noisy", 0.3)
    learned = build_run_config(None, {}, ["agent.detector.model_path=x.onnx"])  # learned's own
    assert learned.agent.detector.kind == "learned"


def test_semantic_sensor_fields_are_detector_fields_and_resolved_configs_load():
    from objnav_mj.agent.config import SEMANTIC_SENSOR_FIELDS, DetectorConfig

    assert SEMANTIC_SENSOR_FIELDS <= set(DetectorConfig.model_fields)
    resolved = DetectorConfig().model_dump()  # what a run's config.yaml holds: kind included
    assert DetectorConfig.model_validate(resolved) == DetectorConfig()
