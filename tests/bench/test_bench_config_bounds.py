"""Config numbers, output paths and provenance as an attacker would try them: each bad value is
a one-line error naming its key (exit 2) before any file or lock exists; the git provenance
of a run is read without writing to the checkout."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from click.testing import CliRunner

from objnav_mj.bench.config import build_run_config
from objnav_mj.bench.rundir import _git_commit
from objnav_mj.cli import main
from tests.testkit import run_cli

HUGE_HEX = "0x" + "F" * 60


def one_line_exit_2(res, *needles: str) -> str:
    assert res.exit_code == 2, res.output
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    assert "Traceback" not in res.output
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


def run_random(out: Path, *args: str):
    """A random-agent run on mini_v1 into `out` with extra arguments."""
    return run_cli(["--split", "mini_v1", "--agent", "random", "--out", str(out), *args])


@pytest.mark.parametrize(
    "override,key",
    [
        ("seed=" + "9" * 5000, "seed"),  # a traceback in the YAML int constructor
        ("seed=0x10", "seed"),
        ("sim.max_steps=" + HUGE_HEX, "sim.max_steps"),  # passed, crashed after the lock
        ("vlm.seed=99999999999999999999", "vlm.seed"),  # past 64 bits
        ("seed=1:30", "seed"),  # YAML 1.1 sexagesimal: 90
        ("sim.width=100000", "sim.width"),  # an allocation traceback in the renderer
        ("sim.height=5000", "sim.height"),
        ("sim.max_steps=1000000", "sim.max_steps"),
        ("workers=100000", "workers"),
        ("vlm.max_retries=1000000", "vlm.max_retries"),
        ("agent.action_history_len=100000", "agent.action_history_len"),
        ("agent.cells_per_metre=5000.0", "agent.mapping.cells_per_metre"),
        ("agent.map_size_m=1000.0", "map_size_m"),  # 20000 cells a side
        ("sim.reward.success=.inf", "sim.reward.success"),
    ],
)
def test_bad_numbers_name_the_key_before_anything_is_written(tmp_path, override, key):
    out = tmp_path / "run"
    line = one_line_exit_2(run_random(out, override), key)
    assert len(line) < 400
    assert list(tmp_path.iterdir()) == []  # no run directory, no lock


def test_a_hex_integer_in_a_config_file_names_the_file_and_key(tmp_path):
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(f"seed: 7\nsim:\n  max_steps: {HUGE_HEX}\n")
    out = tmp_path / "run"
    one_line_exit_2(run_random(out, "--config", str(cfg)), str(cfg), "sim.max_steps")
    assert not out.exists()


def test_text_that_yaml_would_read_as_an_odd_integer_stays_text():
    config = build_run_config(overrides=["name=0x10", "seed=010", "vlm.api_key=1:30"])
    assert config.name == "0x10" and config.vlm.api_key == "1:30"
    assert config.seed == 10  # decimal, not YAML 1.1's octal 8


@pytest.mark.parametrize("command", ["run", "report", "compare", "ablate"])
def test_an_out_path_too_long_for_the_file_system_is_one_line(tmp_path, command):
    out = tmp_path / ("a" * 300)
    if command == "run":
        res = run_random(out)
    else:
        args = {"report": [str(tmp_path)], "compare": [str(tmp_path)], "ablate": []}[command]
        res = CliRunner().invoke(main, [command, *args, "--out", str(out)])
    one_line_exit_2(res, "--out", "300 bytes")
    assert list(tmp_path.iterdir()) == []
    deep = tmp_path / "/".join(["b" * 200] * 25)  # components fit, the whole does not
    one_line_exit_2(run_random(deep), "--out", "the path is")


def _git(repo: Path, *args: str) -> str:
    cmd = ["git", "-c", "user.email=t@t", "-c", "user.name=t", "-C", str(repo), *args]
    return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.strip()


def test_git_provenance_never_rewrites_the_checkouts_index(tmp_path):
    (tmp_path / "objnav_mj").mkdir()
    source = tmp_path / "objnav_mj" / "a.py"
    source.write_text("x = 1\n")
    _git(tmp_path, "init", "-q")
    _git(tmp_path, "add", ".")
    _git(tmp_path, "commit", "-qm", "init")
    head = _git(tmp_path, "rev-parse", "HEAD")
    index = tmp_path / ".git" / "index"
    # a stale stat entry: a plain `git status` refreshes it, writing the index under index.lock
    subprocess.run(["touch", "-d", "2020-01-01", str(source)], check=True)
    before = (index.stat().st_mtime_ns, index.read_bytes())
    assert _git_commit(tmp_path) == head
    assert (index.stat().st_mtime_ns, index.read_bytes()) == before
    source.write_text("x = 2\n")
    assert _git_commit(tmp_path) == head + "+dirty"
    assert (index.stat().st_mtime_ns, index.read_bytes()) == before
