"""Custom agents and custom episode files run like the built-in agents (CLI and Python API)."""

from __future__ import annotations

import gzip
import json
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from objnav_mj.bench import evaluate
from objnav_mj.bench.agent_api import AgentFactoryError, BenchAgent
from objnav_mj.bench.records import RECORD_FIELDS, deterministic_view, read_records, read_step_file
from objnav_mj.cli import main
from tests.testkit import FAST, cli

WANDERER = "examples.depth_wanderer:make_agent"


def by_id(run_dir: Path) -> list[dict]:
    return sorted(map(deterministic_view, read_records(run_dir)), key=lambda r: r["episode_id"])


@pytest.fixture(scope="module")
def builtin_run(tmp_path_factory, mini_split) -> Path:
    out = tmp_path_factory.mktemp("builtin") / "random"
    res = cli(
        "run",
        "--agent",
        "random",
        "--split",
        "mini_v1",
        "--max-episodes",
        "2",
        "--workers",
        "1",
        "--no-progress",
        "--out",
        str(out),
        *FAST,
        *mini_split.overrides(),
    )
    assert res.exit_code == 0, res.output
    return out


@pytest.fixture(scope="module")
def wanderer_cli_run(tmp_path_factory, mini_split) -> Path:
    """The examples/ agent through the command line, in two worker processes."""
    out = tmp_path_factory.mktemp("cli") / "wanderer"
    res = cli(
        "run",
        "--agent",
        WANDERER,
        "--split",
        "mini_v1",
        "--max-episodes",
        "2",
        "--workers",
        "2",
        "--no-progress",
        "--out",
        str(out),
        *FAST,
        *mini_split.overrides(),
    )
    assert res.exit_code == 0, res.output
    assert "2/2 episodes" in res.output
    return out


def test_the_learned_detector_example_runs_through_the_cli_on_mini(tmp_path):
    from objnav_mj.bench.agent_api import CustomAgentRunner

    spec = "examples.learned_detector_agent:make_agent"
    assert CustomAgentRunner(spec, 10).needs_semantic is False  # no semantic pass for it
    assert CustomAgentRunner(WANDERER, 10).needs_semantic is True  # undeclared: rendered
    out = tmp_path / "learned"
    res = cli(
        "run",
        "--agent",
        spec,
        "--split",
        "mini",
        "--max-episodes",
        "1",
        "--workers",
        "1",
        "--no-progress",
        "--out",
        str(out),
        "sim.max_steps=30",
    )
    assert res.exit_code == 0, res.output
    assert "1/1 episodes" in res.output
    (record,) = read_records(out)
    assert set(RECORD_FIELDS) <= set(record) and record["num_steps"] <= 30
    steps = read_step_file(out, record["episode_id"])["agent_steps"]
    assert {s["mode"] for s in steps} <= {"wander", "goal"}


def test_example_agent_meets_the_protocol():
    from examples.depth_wanderer import make_agent

    assert isinstance(make_agent(), BenchAgent)


@pytest.mark.slow
def test_example_agent_records_have_the_builtin_fields(wanderer_cli_run, builtin_run):
    custom, builtin = read_records(wanderer_cli_run), read_records(builtin_run)
    assert len(custom) == len(builtin) == 2
    for record in custom:
        assert list(record) == list(RECORD_FIELDS) == list(builtin[0])
        assert (record["failure_mode"] is None) == record["success"]
    steps = read_step_file(wanderer_cli_run, custom[0]["episode_id"])
    assert len(steps["agent_steps"]) == custom[0]["num_steps"]
    assert {s["mode"] for s in steps["agent_steps"]} <= {"wander", "goal"}
    assert set(steps["agent_steps"][0]) >= {"step", "gps", "compass", "action", "num_frontiers"}
    res = cli("report", str(wanderer_cli_run))
    assert res.exit_code == 0, res.output
    assert (
        "# wanderer on mini_v1.json.gz (2 episodes)"
        in (wanderer_cli_run / "report" / "summary.md").read_text()
    )


@pytest.mark.slow
def test_python_api_gives_the_cli_records(wanderer_cli_run, tmp_path, mini_split):
    from examples.depth_wanderer import make_agent

    summary = evaluate(
        make_agent,
        split="mini_v1",
        max_episodes=2,
        workers=1,
        out=tmp_path / "api",
        overrides=[*FAST, *mini_split.overrides()],
    )
    assert summary.run_dir == tmp_path / "api" and len(summary.records) == 2
    assert by_id(tmp_path / "api") == by_id(wanderer_cli_run)
    doc = (tmp_path / "api" / "config.yaml").read_text()
    assert f"agent_factory: {WANDERER}" in doc


def test_hooks_feed_step_records_and_episode_start(tmp_path, mini_split):
    summary = evaluate(
        "tests.bench.custom_agents:make_turner",
        split="mini_v1",
        max_episodes=1,
        workers=1,
        out=tmp_path / "t",
        overrides=[*FAST, *mini_split.overrides()],
    )
    record = summary.records[0]
    assert record["num_steps"] == 4 and record["stop_called"]
    steps = read_step_file(tmp_path / "t", record["episode_id"])["agent_steps"]
    assert [s["action"] for s in steps] == ["TURN_LEFT"] * 3 + ["STOP"]
    assert steps[0]["mode"] == "turning" and steps[0]["num_frontiers"] == 2
    assert steps[0]["extra"] == {"note": "hello"}


def test_non_importable_factories_are_refused_with_the_reason(tmp_path, mini_split):
    with pytest.raises(AgentFactoryError, match="importable name"):
        evaluate(lambda: None, split="mini", out=tmp_path / "x")

    def local_factory():
        return None

    with pytest.raises(AgentFactoryError, match="importable name"):
        evaluate(local_factory, split="mini", out=tmp_path / "x")
    assert not (tmp_path / "x").exists()


def test_cli_unknown_factory_exits_2_before_writing(tmp_path, mini_split):
    out = tmp_path / "r"
    res = CliRunner().invoke(
        main,
        [
            "run",
            "--agent",
            "no_such_pkg.mod:make",
            "--split",
            "mini_v1",
            "--out",
            str(out),
            *mini_split.overrides(),
        ],
    )
    assert res.exit_code == 2
    assert "cannot import no_such_pkg.mod" in res.output
    assert not out.exists()


def test_an_invalid_action_fails_the_run_naming_it(tmp_path, mini_split):
    res = CliRunner().invoke(
        main,
        [
            "run",
            "--agent",
            "tests.bench.custom_agents:make_bad_agent",
            "--split",
            "mini_v1",
            "--max-episodes",
            "1",
            "--workers",
            "1",
            "--out",
            str(tmp_path / "r"),
            *FAST,
            *mini_split.overrides(),
        ],
    )
    assert res.exit_code == 1
    assert "returned 'JUMP' from act(), not an action" in res.output


def test_episode_file_runs_are_named_after_it(tmp_path, mini_split, monkeypatch):
    eps = tmp_path / "my_eps.json.gz"
    shutil.copy(mini_split.episodes, eps)
    monkeypatch.chdir(tmp_path)
    common = [
        "--agent",
        "tests.bench.custom_agents:make_turner",
        "--max-episodes",
        "2",
        "--workers",
        "1",
        "--no-progress",
        *FAST,
    ]
    res = cli("run", "--episodes", str(eps), "--scenes", str(mini_split.scenes_root), *common)
    assert res.exit_code == 0, res.output
    run_dir = tmp_path / "runs" / "my_eps-custom_agents.make_turner"
    assert run_dir.is_dir(), res.output
    assert "split: my_eps" in (run_dir / "config.yaml").read_text()
    res = cli("report", str(run_dir))
    assert "on my_eps.json.gz (2 episodes)" in res.output
    # the same directory with another episode file: named plainly, not "a different version"
    other = tmp_path / "other.json.gz"
    with gzip.open(mini_split.episodes) as fh:
        doc = json.load(fh)
    doc["episodes"] = doc["episodes"][2:]  # another episode set
    with gzip.open(other, "wt") as fh:
        json.dump(doc, fh)
    res = CliRunner().invoke(
        main,
        [
            "run",
            "--episodes",
            str(other),
            "--scenes",
            str(mini_split.scenes_root),
            "--out",
            str(run_dir),
            "split=my_eps",
            *common,
        ],
    )
    assert res.exit_code == 2
    assert "holds a run on the episode file" in res.output and "other.json.gz" in res.output
    # compare says plainly that the episode sets differ
    other_run = tmp_path / "other_run"
    scenes = ["--scenes", str(mini_split.scenes_root)]
    res = cli("run", "--episodes", str(other), *scenes, "--out", str(other_run), *common)
    assert res.exit_code == 0, res.output
    res = CliRunner().invoke(main, ["compare", str(run_dir), str(other_run)])
    assert res.exit_code == 0, res.output
    assert "the runs used different episode sets" in res.stderr
    assert "my_eps.json.gz" in res.stderr and "other.json.gz" in res.stderr


def test_split_given_an_episode_file_points_to_episodes(tmp_path, mini_split):
    res = CliRunner().invoke(main, ["run", "--split", str(mini_split.episodes)])
    assert res.exit_code == 2
    assert "use --episodes FILE" in res.output
