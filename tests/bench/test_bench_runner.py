"""End-to-end runs on the mini split: determinism across workers, SIGKILL + resume, Ray, reports.

Episodes are capped with a small sim.max_steps; the random agent (seeded per episode) is used
because its actions depend on the episode seed, so a seeding mistake would show up as a diff.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from objnav_mj.bench.config import build_run_config
from objnav_mj.bench.records import deterministic_view, read_records, read_step_file
from objnav_mj.bench.runner import run_benchmark
from objnav_mj.cli import main
from tests.testkit import FAST, cli, run_cli

AGENT = ["--agent", "random"]


def identity(run_dir: Path) -> list[dict]:
    """Deterministic record content sorted by episode id (completion order is free)."""
    return sorted(
        (deterministic_view(r) for r in read_records(run_dir)), key=lambda r: r["episode_id"]
    )


@pytest.fixture(scope="module")
def reference(tmp_path_factory, mini_split) -> Path:
    """One uninterrupted --workers 1 run of the whole mini split."""
    out = tmp_path_factory.mktemp("ref") / "run"
    res = run_cli(
        [
            *AGENT,
            "--split",
            "mini_v1",
            "--workers",
            "1",
            "--out",
            str(out),
            *FAST,
            *mini_split.overrides(),
        ]
    )
    assert res.exit_code == 0, res.output
    return out


@pytest.mark.slow
def test_reference_run_records_every_episode(reference, mini_split):
    from objnav_mj.episodes.schema import load_episodes

    episodes = load_episodes(mini_split.episodes)
    recs = read_records(reference)
    assert sorted(r["episode_id"] for r in recs) == sorted(e.episode_id for e in episodes)
    for r in recs:
        assert r["num_steps"] <= 30
        assert (r["failure_mode"] is None) == r["success"]  # every failure is tagged
        assert 0.0 <= r["spl"] <= 1.0 and r["geodesic_distance"] > 0
        steps = read_step_file(reference, r["episode_id"])
        assert len(steps["infos"]) == r["num_steps"] + 1
        assert len(steps["agent_steps"]) == r["num_steps"]
        assert (reference / "steps" / f"{r['episode_id']}.npz").exists()


@pytest.mark.slow
def test_two_workers_give_identical_records(reference, tmp_path, mini_split):
    out = tmp_path / "w2"
    res = run_cli(
        [
            *AGENT,
            "--split",
            "mini_v1",
            "--workers",
            "2",
            "--out",
            str(out),
            *FAST,
            *mini_split.overrides(),
        ]
    )
    assert res.exit_code == 0, res.output
    assert identity(out) == identity(reference)


@pytest.mark.slow
def test_sigkill_then_rerun_gives_the_uninterrupted_result(reference, tmp_path, mini_split):
    out = tmp_path / "killed"
    cmd = [
        sys.executable,
        "-m",
        "objnav_mj.cli",
        "run",
        *AGENT,
        "--split",
        "mini_v1",
        "--workers",
        "2",
        "--no-progress",
        "--out",
        str(out),
        *FAST,
        *mini_split.overrides(),
    ]
    proc = subprocess.Popen(
        cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    records = out / "episodes.jsonl"
    deadline = time.monotonic() + 120
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if records.exists() and records.read_bytes().count(b"\n") >= 3:
                break
            time.sleep(0.05)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the runner and its worker processes
        proc.wait()
    n_before = records.read_bytes().count(b"\n")
    assert 3 <= n_before < len(identity(reference)), "kill landed outside the run"
    with open(records, "ab") as fh:  # what a kill in the middle of a write leaves
        fh.write(b'{"episode_id":"house_9000_004","scene_id":"mini/ho')
    res = run_cli(
        [
            *AGENT,
            "--split",
            "mini_v1",
            "--workers",
            "2",
            "--out",
            str(out),
            *FAST,
            *mini_split.overrides(),
        ]
    )
    assert res.exit_code == 0, res.output
    assert f"{n_before} resumed" in res.output
    assert identity(out) == identity(reference)
    assert records.read_bytes().endswith(b"\n")


@pytest.mark.slow
def test_rerun_of_a_finished_run_changes_nothing_and_other_config_is_refused(reference, mini_split):
    before = (reference / "episodes.jsonl").read_bytes()
    res = run_cli(
        [
            *AGENT,
            "--split",
            "mini_v1",
            "--workers",
            "2",
            "--out",
            str(reference),
            *FAST,
            *mini_split.overrides(),
        ]
    )
    assert res.exit_code == 0 and "0 run now" in res.output
    res = run_cli(
        [
            *AGENT,
            "--split",
            "mini_v1",
            "--out",
            str(reference),
            "sim.max_steps=31",
            *mini_split.overrides(),
        ]
    )
    assert res.exit_code == 2 and "sim.max_steps" in res.stderr
    assert (reference / "episodes.jsonl").read_bytes() == before


@pytest.mark.slow
def test_ray_executor_matches_the_process_pool(reference, tmp_path, mini_split):
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        cfg = build_run_config(
            None,
            {"agent.variant": "random", "executor": "ray", "workers": 2, "max_episodes": 4},
            [*FAST, *mini_split.overrides()],
        )
        summary = run_benchmark(cfg, tmp_path / "ray", progress=False)
    finally:
        ray.shutdown()
    assert summary.ran == 4
    got = identity(tmp_path / "ray")
    ref = {r["episode_id"]: r for r in identity(reference)}
    assert got == [ref[r["episode_id"]] for r in got]


@pytest.mark.slow
def test_report_counts_every_failure(reference, tmp_path):
    res = CliRunner().invoke(main, ["report", str(reference), "--out", str(tmp_path / "rep")])
    assert res.exit_code == 0, res.output
    recs = read_records(reference)
    failed = sum(not r["success"] for r in recs)
    import pandas as pd

    modes = pd.read_csv(tmp_path / "rep" / "failure_modes.csv")
    assert int(modes["count"].sum()) == failed
    assert "untagged" not in set(modes["failure_mode"])
    overall = pd.read_csv(tmp_path / "rep" / "overall.csv")
    assert overall.loc[0, "N"] == len(recs)
    assert overall.loc[0, "SR"] == pytest.approx(100.0 * (len(recs) - failed) / len(recs))
    for stem in ("overall", "per_category", "per_room_type", "failure_modes", "vlm_cost"):
        assert (tmp_path / "rep" / f"{stem}.tex").read_text().count(r"\toprule") == 1
    assert "## failure modes" in res.output


@pytest.mark.slow
def test_ablate_runs_a_preset_resumably(tmp_path, mini_split):
    preset = tmp_path / "presets" / "tiny.yaml"
    preset.parent.mkdir()
    (tmp_path / "fr.yaml").write_text("agent:\n  variant: frontier\n")
    (tmp_path / "rw.yaml").write_text("agent:\n  variant: random\n")
    preset.write_text(
        "runs: {frontier: fr.yaml, random: rw.yaml}\n"
        "tables: {baselines: {rows: {frontier: Frontier, random: Random}}}\n"
    )
    args = [
        "ablate",
        "--preset",
        str(preset),
        "--out",
        str(tmp_path / "abl"),
        "--no-progress",
        "--max-episodes",
        "2",
        "--workers",
        "1",
        "sim.max_steps=15",
        "sim.width=320",
        "sim.height=240",
        *mini_split.overrides(),
    ]
    res = cli(*args)
    assert res.exit_code == 0, res.output
    for name in ("frontier", "random"):
        assert len(read_records(tmp_path / "abl" / name)) == 2
        cfg = json.dumps(
            __import__("yaml").safe_load((tmp_path / "abl" / name / "config.yaml").read_text())
        )
        assert f'"variant": "{name}"' in cfg
    table = (tmp_path / "abl" / "baselines.csv").read_text()
    assert "Frontier" in table and "Random" in table
    mtime = (tmp_path / "abl" / "random" / "episodes.jsonl").stat().st_mtime_ns
    res = cli(*args)  # resume: nothing to do
    assert res.exit_code == 0
    assert (tmp_path / "abl" / "random" / "episodes.jsonl").stat().st_mtime_ns == mtime


@pytest.mark.slow
def test_openai_backend_over_loopback_counts_vlm_cost(tmp_path, mini_split):
    from objnav_mj.vlm.backends.uniform import UniformBackend
    from objnav_mj.vlm.server import start_server

    server, _thread = start_server(UniformBackend(), model_name="llava-test")
    try:
        base = [
            "--agent",
            "full",
            "--vlm",
            "openai",
            "--vlm-base-url",
            server.base_url,
            "--max-episodes",
            "1",
            "--workers",
            "1",
            "sim.max_steps=6",
            "sim.width=320",
            "sim.height=240",
            *mini_split.overrides(),
        ]
        res = run_cli([*base, "--vlm-model", "not-served", "--out", str(tmp_path / "bad")])
        assert res.exit_code == 2 and "'not-served' is not served" in res.stderr
        assert not (tmp_path / "bad").exists()
        res = run_cli([*base, "--vlm-model", "llava-test", "--out", str(tmp_path / "ok")])
        assert res.exit_code == 0, res.output
    finally:
        server.shutdown()
    (rec,) = read_records(tmp_path / "ok")
    assert rec["vlm_calls"] >= 1 and rec["vlm_calls"] == server.requests_served
    assert rec["vlm_latency_s"] > 0
    exchanges = read_step_file(tmp_path / "ok", rec["episode_id"])["exchanges"]
    assert len(exchanges) == rec["vlm_calls"]
