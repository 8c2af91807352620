"""Bad input fails fast: one line on stderr, exit code 2, nothing written."""

from __future__ import annotations

import socket

import pytest

from tests.testkit import cli


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize(
    "args,needle",
    [
        (["--split", "mini_v1", "sim.max_stepz=5"], "'sim.max_stepz'"),
        (["--split", "mini_v1", "agent.variant=smart"], "'agent.variant'"),
        (["--split", "no_such_split"], "unknown split 'no_such_split'"),
        (["--split", "mini_v1", "--agent", "genius"], "unknown agent 'genius'"),
        (["--split", "mini_v1", "--vlm", "gpt9"], "unknown VLM backend 'gpt9'"),
    ],
)
def test_bad_input_exits_2_with_one_line(tmp_path, mini_split, args, needle):
    out = tmp_path / "run"
    extra = [] if "no_such_split" in args else mini_split.overrides()
    res = cli("run", *args, "--out", str(out), *extra)
    assert res.exit_code == 2, res.output
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and needle in lines[0]
    assert not out.exists()


def test_unreachable_vlm_server_exits_2_before_creating_the_run_dir(tmp_path, mini_split):
    out = tmp_path / "run"
    url = f"http://127.0.0.1:{free_port()}/v1"
    res = cli(
        "run",
        "--split",
        "mini_v1",
        "--agent",
        "full",
        "--vlm",
        "openai",
        "--vlm-base-url",
        url,
        "--out",
        str(out),
        *mini_split.overrides(),
    )
    assert res.exit_code == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "unreachable" in lines[0] and url in lines[0]
    assert not out.exists()


def test_bad_yaml_config_file_exits_2(tmp_path, mini_split):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("agent:\n  varient: full\n")
    res = cli("run", "--config", str(cfg), "--out", str(tmp_path / "r"), *mini_split.overrides())
    assert res.exit_code == 2 and "c.yaml" in res.stderr and "'agent.varient'" in res.stderr
    assert not (tmp_path / "r").exists()


def test_report_on_a_missing_run_exits_2(tmp_path):
    res = cli("report", str(tmp_path / "nothing"))
    assert res.exit_code == 2 and res.stderr.startswith("error: ")
