"""The config loader on fuzzed files and overrides: a RunConfig or one short ConfigError line,
never a traceback, a huge message or a blow-up."""

from __future__ import annotations

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from objnav_mj.bench.config import RunConfig, build_run_config
from objnav_mj.config_files import MAX_CONFIG_NODES, ConfigError, load_yaml_text

_KEYS = st.sampled_from(
    ["seed", "split", "name", "workers", "sim", "agent", "vlm", "max_steps", "variant", "x"]
)
_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=30),
    lambda kids: st.lists(kids, max_size=4) | st.dictionaries(_KEYS, kids, max_size=4),
    max_leaves=25,
)


def _check(call) -> None:
    try:
        result = call()
    except ConfigError as exc:
        msg = str(exc)
        assert "\n" not in msg and len(msg) < 500, msg
        return
    assert isinstance(result, RunConfig)


settings_ = settings(
    max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)


@settings_
@given(doc=st.dictionaries(_KEYS, _values, max_size=5))
def test_fuzzed_yaml_mappings(tmp_path, doc):
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(doc))
    _check(lambda: build_run_config(path))


@settings_
@given(data=st.binary(max_size=300) | st.text(max_size=300).map(str.encode))
def test_fuzzed_bytes(tmp_path, data):
    path = tmp_path / "c.yaml"
    path.write_bytes(data)
    _check(lambda: build_run_config(path))


@settings_
@given(key=st.text(max_size=30), value=st.text(max_size=60))
def test_fuzzed_overrides(key, value):
    _check(lambda: build_run_config(None, {}, [f"{key}={value}"]))


@settings_
@given(width=st.integers(2, 12), depth=st.integers(1, 9))
def test_alias_expansion_is_bounded(width, depth):
    lines = ["l0: &l0 [" + ",".join(['"x"'] * width) + "]"]
    for d in range(1, depth):
        lines.append(f"l{d}: &l{d} [" + ",".join([f"*l{d - 1}"] * width) + "]")
    text = "\n".join(lines)
    sizes = [1 + width]  # a sequence node plus its children, aliases expanded
    for _ in range(1, depth):
        sizes.append(1 + width * sizes[-1])
    expanded = 1 + sum(1 + size for size in sizes)  # the mapping, each key, each value
    try:
        load_yaml_text(text, "t.yaml")
    except ConfigError as exc:
        assert "YAML nodes" in str(exc) and expanded > MAX_CONFIG_NODES
        return
    assert expanded <= MAX_CONFIG_NODES
