"""The privileged ceilings: oracle_ranked, the oracle VLM backends, and their marking.

Real runs on the committed v2 `mini` split (one episode, the `gt` detector), a real env for
the backend's geometry, the real parser, report and compare commands.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from objnav_mj.agent import AgentConfig, AgentConfigError, make_agent
from objnav_mj.bench.ablate import load_preset, resolve_runs, run_preset
from objnav_mj.bench.config import RunConfig, build_run_config
from objnav_mj.bench.oracle_vlm import OracleBackend, build_oracle
from objnav_mj.bench.records import read_records
from objnav_mj.bench.report import RunResult, compare_table, display_columns
from objnav_mj.bench.rundir import is_privileged, read_config_document
from objnav_mj.bench.runner import run_benchmark
from objnav_mj.cli import main
from objnav_mj.constants import SCORE_KEYS
from objnav_mj.episodes.schema import load_episodes
from objnav_mj.paths import data_root, episodes_file
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.env import ObjectNavEnv
from objnav_mj.sim.ground_truth import EpisodeTruth
from objnav_mj.sim.oracle import plan_actions
from objnav_mj.types import Action
from objnav_mj.variants import AGENT_VARIANTS, VLM_BACKENDS
from objnav_mj.vlm import make_backend
from objnav_mj.vlm.base import PerceptionContext, VLMError, VLMRequest
from objnav_mj.vlm.config import VLMConfig
from objnav_mj.vlm.parser import parse_response

ONE = [
    "split=mini",
    "max_episodes=1",
    "workers=1",
    "agent.detector=gt",
    "sim.width=320",
    "sim.height=240",
]


def _run(out: Path, *overrides: str) -> Path:
    config = build_run_config(None, None, [*ONE, *overrides])
    run_benchmark(config, out, progress=False)
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """One mini episode each: the frontier agent and the oracle_ranked ceiling."""
    root = tmp_path_factory.mktemp("privileged")
    return {
        "frontier": _run(root / "frontier", "agent.variant=frontier"),
        "oracle_ranked": _run(root / "oracle_ranked", "agent.variant=oracle_ranked"),
    }


def test_oracle_ranked_reaches_the_goal_and_is_marked(runs: dict[str, Path]) -> None:
    (ranked,) = read_records(runs["oracle_ranked"])
    (nearest,) = read_records(runs["frontier"])
    assert ranked["success"] and ranked["spl"] > nearest["spl"]
    assert is_privileged(read_config_document(runs["oracle_ranked"]))
    assert not is_privileged(read_config_document(runs["frontier"]))
    assert "privileged" not in read_config_document(runs["frontier"])


def test_defaults_are_not_privileged() -> None:
    config = RunConfig()
    assert not config.privileged
    assert not AGENT_VARIANTS[config.agent.variant].privileged
    assert not VLM_BACKENDS[config.vlm.backend].privileged
    assert build_run_config(None, None, ["vlm.backend=oracle"]).privileged  # full asks it
    assert not build_run_config(
        None, None, ["vlm.backend=oracle", "agent.variant=frontier"]
    ).privileged


def test_the_agent_and_vlm_layers_cannot_build_them_without_the_bench() -> None:
    with pytest.raises(AgentConfigError, match="privileged"):
        make_agent(AgentConfig(variant="oracle_ranked")).reset(
            "chair", SimConfig().intrinsics, 0.88, 0
        )
    with pytest.raises(VLMError, match="privileged"):
        make_backend(VLMConfig(backend="oracle"))


@pytest.fixture(scope="module")
def truth() -> EpisodeTruth:
    """A real env on the first mini episode (no rendering: the backend reads no pixels)."""
    env = ObjectNavEnv(SimConfig(), data_root() / "scenes", render_sensors=False)
    episode = load_episodes(episodes_file("mini"))[0]
    env.reset(seed=0, options={"episode": episode})
    yield EpisodeTruth(env)
    env.close()


def _face_the_goal(truth: EpisodeTruth) -> float:
    """The heading of the shortest path's first forward step (the sim's own planner)."""
    env = truth.env
    plan = plan_actions(
        env.world, env.goal_field, env._goal_tree, env.position, env.heading, env.config, env.z
    )
    return next(h for action, _, h in plan if action == Action.MOVE_FORWARD)


def _ask(backend: OracleBackend, step: int = 3) -> tuple[dict[str, float], str]:
    ctx = PerceptionContext(target=backend.truth.env.episode.object_category, step=step)
    reply = backend.complete(VLMRequest(prompt="score the actions", context=ctx))
    return parse_response(reply.text).scores, reply.text


@pytest.mark.parametrize("backend", ["oracle", "oracle_rooms"])
def test_oracle_scores_parse_and_face_the_goal(truth: EpisodeTruth, backend: str) -> None:
    oracle = build_oracle(VLMConfig(backend=backend), truth)
    start = truth.env.heading
    try:
        truth.env.heading = _face_the_goal(truth)
        facing, text = _ask(oracle)
        truth.env.heading = truth.env.heading + math.pi
        away, _ = _ask(oracle)
    finally:
        truth.env.heading = start
    assert "Probability Scores" in text
    assert set(facing) == set(SCORE_KEYS) and all(0.0 <= v <= 1.0 for v in facing.values())
    assert facing["forward"] > facing["backward"]
    assert away["forward"] < facing["forward"] and away["backward"] > away["forward"]


def test_noise_is_seeded_and_mixes_in(truth: EpisodeTruth) -> None:
    cfg = VLMConfig(backend="oracle")
    clean = build_oracle(cfg, truth)
    noisy = build_oracle(cfg.model_copy(update={"oracle_noise": 1.0, "seed": 7}), truth)
    again = build_oracle(cfg.model_copy(update={"oracle_noise": 1.0, "seed": 7}), truth)
    other = build_oracle(cfg.model_copy(update={"oracle_noise": 1.0, "seed": 8}), truth)
    assert clean.scores(3) == clean.true_scores()
    assert noisy.scores(3) == again.scores(3)  # same (seed, step): same answer
    assert noisy.scores(3) != other.scores(3) and noisy.scores(3) != noisy.scores(4)
    assert noisy.scores(3) != clean.scores(3)
    half = build_oracle(cfg.model_copy(update={"oracle_noise": 0.5, "seed": 7}), truth)
    mixed = {a: 0.5 * clean.scores(3)[a] + 0.5 * noisy.scores(3)[a] for a in SCORE_KEYS}
    assert np.allclose([half.scores(3)[a] for a in SCORE_KEYS], [mixed[a] for a in SCORE_KEYS])


def test_compare_sets_privileged_rows_apart(runs: dict[str, Path]) -> None:
    ranked = RunResult("ceiling", read_records(runs["oracle_ranked"]), privileged=True)
    agent = RunResult("agent", read_records(runs["frontier"]))
    table = compare_table([ranked, agent])
    assert list(table["run"]) == ["agent", "ceiling"]
    assert list(table["kind"]) == ["agent", "privileged"]
    spl = next(c for c in display_columns(table, mark_best=True) if c.name == "SPL")
    assert spl.best == [False, False]  # one agent: nothing to mark; never the ceiling
    assert "kind" not in compare_table([agent, agent])  # agents alone: the table as before
    res = CliRunner().invoke(main, ["compare", str(runs["oracle_ranked"]), str(runs["frontier"])])
    assert res.exit_code == 0, res.output
    rows = [line for line in res.output.splitlines() if line.startswith("| ")]
    assert "| frontier " in rows[1] and "| agent " in rows[1]
    assert "| oracle_ranked " in rows[2] and "| privileged " in rows[2]
    assert "privileged - agent" in res.output  # the paired row says what is compared
    res = CliRunner().invoke(main, ["report", str(runs["oracle_ranked"]), "--html"])
    assert res.exit_code == 0, res.output
    assert "privileged" in res.output.splitlines()[0]
    page = (runs["oracle_ranked"] / "report" / "index.html").read_text()
    assert "privileged" in page


def test_headroom_preset_resolves_its_runs() -> None:
    preset = load_preset("headroom")
    configs = resolve_runs(preset, {"split": "mini"}, ["agent.detector=gt_noisy"])
    curve = {n: c for n, c in configs.items() if n.startswith("oracle_noise_")}
    assert sorted(c.vlm.oracle_noise for c in curve.values()) == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert {c.agent.exploration.frontier_prior for c in curve.values()} == {"none"}
    full = configs["oracle_prior"]  # the default agent, the oracle's values in its ranking
    assert (full.vlm.backend, full.vlm.oracle_noise) == ("oracle", 0.0)
    assert full.agent.exploration.frontier_prior == "learned"
    assert full.agent.exploration.value_weight_m > 0
    privileged = {n for n, c in configs.items() if c.privileged}
    assert privileged == {*curve, "oracle_prior", "oracle_ranked"}
    assert not configs["frontier_storeys"].privileged


def test_a_preset_plot_is_written(tmp_path: Path) -> None:
    preset = tmp_path / "presets" / "tiny.yaml"
    preset.parent.mkdir()
    preset.write_text(
        yaml.safe_dump(
            {
                "runs": {"base": "frontier.yaml", "n0": "full.yaml", "n1": "full.yaml"},
                "overrides": {
                    "n0": ["vlm.backend=oracle", "vlm.oracle_noise=0"],
                    "n1": ["vlm.backend=oracle", "vlm.oracle_noise=1"],
                },
                "plots": [{"file": "q.png", "x": "vlm.oracle_noise", "curve": ["n0", "n1"],
                           "lines": ["base"]}],
            }
        )
    )  # fmt: skip
    flags = {"split": "mini", "max_episodes": 1, "workers": 1}
    small = ["agent.detector=gt", "sim.max_steps=20", "sim.width=320", "sim.height=240"]
    md = run_preset(load_preset(str(preset)), tmp_path / "out", flags, small, progress=False)
    assert (tmp_path / "out" / "q.png").stat().st_size > 1000
    assert "| privileged " in md.read_text()
