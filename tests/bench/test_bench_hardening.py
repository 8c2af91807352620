"""Untrusted input and concurrent runs: one-line errors (exit 2) before anything is written,
the run-directory lock, file modes, workers that die with their parent."""

from __future__ import annotations

import gzip
import json
import os
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from objnav_mj.bench.config import build_run_config
from objnav_mj.bench.records import RECORDS_FILE, read_records
from objnav_mj.bench.rundir import (
    CONFIG_FILE,
    RunDirError,
    check_compatible,
    lock_run_dir,
    prepare_run_dir,
    release_run_dir,
)
from objnav_mj.bench.runner import RunSummary
from tests.bench.record_kit import full_record
from tests.testkit import FAST, SMALL_FRAMES, run_cli


def one_line_exit_2(res, needle: str = "") -> str:
    assert res.exit_code == 2, res.output
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    assert needle in lines[0], lines[0]
    return lines[0]


def edited_episodes(tmp_path: Path, mini_split, **changes) -> Path:
    """The mini episode file with its first episode's fields replaced."""
    doc = json.loads(gzip.decompress(mini_split.episodes.read_bytes()))
    first = doc["episodes"][0]
    first["goals"] = doc["goals_by_category"][f"{first['scene_id']}_{first['object_category']}"]
    first.update(changes)
    path = tmp_path / "edited.json.gz"
    path.write_bytes(gzip.compress(json.dumps(doc, allow_nan=True).encode()))
    return path


def files_under(root: Path) -> set[Path]:
    return {p for p in root.rglob("*") if p.is_file()}


# ---- traversal and bad starts: refused before anything is written ------------------------------


@pytest.mark.parametrize(
    "changes,needle",
    [
        ({"episode_id": "../../../x"}, "episode_id"),
        ({"scene_id": "../../../../etc/passwd"}, "scene_id"),
        ({"start_position": [float("nan"), 1.0, 0.0]}, "start_position"),
        ({"start_position": [1e9, 1e9, 0.0]}, "outside the house"),
    ],
)
def test_bad_episode_files_exit_2_and_write_nothing(tmp_path, mini_split, changes, needle):
    episodes = edited_episodes(tmp_path, mini_split, **changes)
    before = files_under(tmp_path)
    out = tmp_path / "a" / "b" / "c" / "run"
    res = run_cli(
        [
            "--agent",
            "oracle",
            "--out",
            str(out),
            f"episodes_path={episodes}",
            f"scenes_root={mini_split.scenes_root}",
            *FAST,
        ]
    )
    line = one_line_exit_2(res, needle)
    assert "house_9000_000" in line or "episode" in line
    assert not (tmp_path / "a").exists() and files_under(tmp_path) == before


def test_start_inside_a_wall_is_refused_naming_the_episode(tmp_path, mini_split):
    from objnav_mj.episodes.splits import resolve_scene_path
    from objnav_mj.scenes.metadata import load_metadata

    doc = json.loads(gzip.decompress(mini_split.episodes.read_bytes()))
    scene = resolve_scene_path(mini_split.scenes_root, doc["episodes"][0]["scene_id"])
    meta = load_metadata(scene.with_suffix(".json"))
    corner = [meta.bounds_min[0] + 0.02, meta.bounds_min[1] + 0.02, 0.0]  # in the outer wall
    episodes = edited_episodes(tmp_path, mini_split, start_position=corner)
    out = tmp_path / "run"
    res = run_cli(
        [
            "--agent",
            "oracle",
            "--out",
            str(out),
            f"episodes_path={episodes}",
            f"scenes_root={mini_split.scenes_root}",
        ]
    )
    line = one_line_exit_2(res, "not navigable")
    assert doc["episodes"][0]["episode_id"] in line and not out.exists()


# ---- --out and --config that cannot be used ------------------------------------------------------


def _unwritable(tmp_path: Path) -> Path:
    if os.geteuid() != 0:
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o555)
        return ro / "run"
    return Path("/sys/objnav_x/run")  # root ignores modes; sysfs refuses mkdir even to root


@pytest.mark.parametrize("case", ["file", "under_file", "proc", "read_only", "empty_read_only"])
def test_unusable_out_is_one_line(tmp_path, mini_split, case):
    afile = tmp_path / "afile"
    afile.write_text("keep me")
    out = {
        "file": afile,
        "under_file": afile / "run",
        "proc": Path("/proc/objnav_x"),
        "read_only": _unwritable(tmp_path),
        "empty_read_only": _unwritable(tmp_path).parent,
    }[case]
    if case == "empty_read_only" and os.geteuid() == 0:
        pytest.skip("root writes into read-only directories")
    res = run_cli(
        ["--agent", "oracle", "--max-episodes", "1", "--out", str(out)]
        + [
            *mini_split.overrides(),
            *FAST,
        ]
    )
    one_line_exit_2(res, str(out))
    assert afile.read_text() == "keep me"


def test_binary_config_is_one_line(tmp_path, mini_split):
    cfg = tmp_path / "c.yaml"
    cfg.write_bytes(bytes(np.random.default_rng(0).integers(0, 256, 3000, dtype=np.uint8)))
    res = run_cli(["--config", str(cfg), "--out", str(tmp_path / "r"), *mini_split.overrides()])
    one_line_exit_2(res, "c.yaml")


BOMB = "\n".join(
    ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    + [
        f"{b}: &{b} [" + ",".join([f"*{a}"] * 9) + "]"
        for a, b in zip("abcdefg", "bcdefgh", strict=True)
    ]
    + ["name: [" + ",".join(["*h"] * 9) + "]"]
)


def test_alias_bomb_exits_2_fast_and_small(tmp_path):
    cfg = tmp_path / "bomb.yaml"
    cfg.write_text(BOMB)
    assert len(BOMB) < 450
    # A small launcher process spawns the CLI and reports its child's peak RSS: measured from
    # pytest directly, Linux would count pytest's own (torch-sized) RSS, which a forked child
    # inherits in its maxrss across exec.
    launcher = (
        "import os, subprocess, sys\n"
        "p = subprocess.Popen(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,"
        " text=True)\n"
        "err = p.stderr.read()\n"
        "_, status, usage = os.wait4(p.pid, 0)\n"
        "sys.stderr.write(err)\n"
        "print(os.waitstatus_to_exitcode(status), usage.ru_maxrss,"
        " usage.ru_utime + usage.ru_stime)\n"
    )
    proc = subprocess.run(
        [
            sys.executable,
            "-c",
            launcher,
            sys.executable,
            "-m",
            "objnav_mj.cli",
            "run",
            "--config",
            str(cfg),
            "--out",
            str(tmp_path / "r"),
        ],
        capture_output=True,
        text=True,
    )
    stderr = proc.stderr
    code_text, maxrss_text, cpu_text = proc.stdout.split()
    code, maxrss_kb, cpu_s = int(code_text), int(maxrss_text), float(cpu_text)
    proc.returncode = code
    peak_mb = maxrss_kb / 1024
    assert proc.returncode == 2 and len(stderr.strip().splitlines()) == 1, stderr
    assert "YAML nodes" in stderr and len(stderr) < 300
    # CPU seconds, not wall time: the expansion it guards against took 266 s of CPU, and a
    # loaded machine must not fail this test by making the imports wait for a core
    assert cpu_s < 5.0 and peak_mb < 500
    assert not (tmp_path / "r").exists()


def test_oversized_config_is_refused(tmp_path):
    cfg = tmp_path / "big.yaml"
    cfg.write_text("name: " + "x" * (2 * 1024 * 1024))
    with pytest.raises(Exception, match="larger than") as err:
        build_run_config(cfg)
    assert len(str(err.value)) < 300


def test_long_bad_values_are_cut_in_messages(tmp_path):
    cfg = tmp_path / "long.yaml"
    cfg.write_text("seed: " + "9x" * 50_000 + "\n")
    with pytest.raises(Exception, match="config key 'seed'") as err:
        build_run_config(cfg)
    assert len(str(err.value)) < 300


# ---- the run directory ------------------------------------------------------------------------


def _config(mini_split, *extra):
    return build_run_config(None, {}, [*mini_split.overrides(), *FAST, *extra])


def test_a_locked_run_directory_is_refused(tmp_path, mini_split):
    out = tmp_path / "run"
    out.mkdir()
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import sys, time; from objnav_mj.bench.rundir import lock_run_dir; "
            "lock_run_dir(sys.argv[1]); print('locked', flush=True); time.sleep(60)",
            str(out),
        ],
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert holder.stdout.readline().strip() == "locked"
        res = run_cli(["--agent", "oracle", "--out", str(out), *mini_split.overrides(), *FAST])
        one_line_exit_2(res, "in use by another run")
        assert sorted(p.name for p in out.iterdir()) == [".lock"]
    finally:
        holder.kill()
        holder.wait()
    lock_run_dir(out)  # the kernel dropped the dead holder's lock: no stale lock
    release_run_dir(out)


@pytest.mark.slow
def test_second_run_refused_while_the_first_completes_without_duplicates(tmp_path, mini_split):
    out = tmp_path / "run"
    cmd = [
        sys.executable,
        "-m",
        "objnav_mj.cli",
        "run",
        "--agent",
        "random",
        "--workers",
        "1",
        "--no-progress",
        "--out",
        str(out),
        *mini_split.overrides(),
        "sim.max_steps=150",  # long enough that the second run starts while the first writes
        *SMALL_FRAMES,
    ]
    first = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not (out / CONFIG_FILE).exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    second = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert first.poll() is None, "the first run ended before the second started"
    _, err = first.communicate(timeout=300)
    assert second.returncode == 2 and "in use by another run" in second.stderr, second.stderr
    assert first.returncode == 0, err
    ids = [r["episode_id"] for r in read_records(out)]
    assert len(ids) == len(set(ids)) == 10


def test_config_and_step_files_share_the_umask_mode(tmp_path, mini_split):
    old = os.umask(0o022)
    try:
        from objnav_mj.bench.records import write_step_file

        out = tmp_path / "run"
        cfg = _config(mini_split)
        prepare_run_dir(out, cfg, mini_split.episodes)
        release_run_dir(out)
        step = write_step_file(out, "house_9000_000", {"x": 1}, {"m": np.zeros(3)})
    finally:
        os.umask(old)
    modes = {stat.S_IMODE(p.stat().st_mode) for p in (out / CONFIG_FILE, step)}
    modes.add(stat.S_IMODE(step.with_name("house_9000_000.npz").stat().st_mode))
    assert modes == {0o644}
    assert [p.name for p in out.iterdir() if p.name.endswith(".tmp")] == []


def test_step_file_ids_cannot_escape(tmp_path):
    from objnav_mj.bench.records import write_step_file

    with pytest.raises(ValueError, match="plain file name"):
        write_step_file(tmp_path, "../../x", {})
    assert files_under(tmp_path) == set()


def test_an_extra_trailing_newline_does_not_brick_the_directory(tmp_path):
    rec = full_record("e1", success=True)
    (tmp_path / RECORDS_FILE).write_text(json.dumps(rec) + "\n\n")
    assert read_records(tmp_path, repair=True) == [rec]


def test_same_model_on_another_port_resumes_but_another_model_does_not(tmp_path, mini_split):
    out = tmp_path / "run"
    base = ["vlm.backend=openai", "vlm.model=m1", "vlm.base_url=http://127.0.0.1:8000/v1"]
    prepare_run_dir(out, _config(mini_split, *base), mini_split.episodes)
    release_run_dir(out)
    moved = [*base[:2], "vlm.base_url=http://127.0.0.1:9001/v1"]
    check_compatible(out, _config(mini_split, *moved), mini_split.episodes)
    with pytest.raises(RunDirError, match="vlm.model"):
        check_compatible(out, _config(mini_split, base[0], "vlm.model=m2"), mini_split.episodes)


# ---- the summary line -------------------------------------------------------------------------


def _records(n: int, **fields) -> list[dict]:
    base = {"success": False, "spl": 0.0, "geodesic_distance": 3.0, "vlm_calls": 4}
    base["parse_failures"] = 0
    base.update(fields)
    return [dict(base, episode_id=f"e{i}") for i in range(n)]


def test_summary_warns_when_most_answers_fail_to_parse():
    summary = RunSummary(Path("r"), 3, 0, 3, _records(3, parse_failures=3))
    assert summary.parse_failure_rate == pytest.approx(0.75)
    assert any("75% of 12 VLM answers failed to parse" in w for w in summary.warnings())
    assert RunSummary(Path("r"), 3, 0, 3, _records(3, parse_failures=1)).warnings() == []


def test_summary_flags_a_run_where_every_start_was_unreachable():
    summary = RunSummary(Path("r"), 2, 0, 2, _records(2, geodesic_distance=None))
    assert summary.all_unreachable and "unreachable" in summary.warnings()[0]
    mixed = _records(1) + _records(1, geodesic_distance=None)
    assert not RunSummary(Path("r"), 2, 0, 2, mixed).all_unreachable


# ---- workers die with their parent ------------------------------------------------------------


def _children(pid: int) -> list[int]:
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.append(int(entry.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_killing_the_parent_leaves_no_worker(tmp_path, mini_split, sig):
    out = tmp_path / "run"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "objnav_mj.cli",
            "run",
            "--agent",
            "random",
            "--workers",
            "2",
            "--no-progress",
            "--out",
            str(out),
            *mini_split.overrides(),
            "sim.max_steps=400",
            *SMALL_FRAMES,
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 90
    workers: list[int] = []
    while time.monotonic() < deadline:
        workers = [c for c in _children(proc.pid) if b"spawn_main" in _cmdline(c)]
        if len(workers) == 2 and (out / CONFIG_FILE).exists():
            break
        time.sleep(0.1)
    assert len(workers) == 2, "the pool never started"
    # kill while the workers run episodes (past their initializer), however loaded the machine:
    # wait for the first finished episode rather than a fixed time
    records = out / "episodes.jsonl"
    while time.monotonic() < deadline and not (records.exists() and records.read_text().strip()):
        time.sleep(0.1)
    assert proc.poll() is None, "the run ended before it could be killed"
    proc.send_signal(sig)
    proc.wait(timeout=30)
    deadline = time.monotonic() + 10
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    survivors = [w for w in workers if _alive(w)]
    for w in survivors:
        os.kill(w, signal.SIGKILL)
    assert survivors == []


def _cmdline(pid: int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


def test_a_retrained_detector_does_not_resume_an_older_run(tmp_path, mini_split):
    """The learned detector's weights are part of a run's identity: same configuration,
    other model file -> refused, naming config.yaml; gt_noisy runs carry no digest."""
    import shutil

    from objnav_mj.agent.learned_detector import packaged_model_path
    from objnav_mj.onnx_session import card_path_for

    model = tmp_path / "m" / "detector.onnx"
    model.parent.mkdir()
    shutil.copy(packaged_model_path(), model)
    shutil.copy(card_path_for(packaged_model_path()), card_path_for(model))
    learned = _config(
        mini_split, "agent.detector.kind=learned", f"agent.detector.model_path={model}"
    )
    out = tmp_path / "run"
    prepare_run_dir(out, learned, mini_split.episodes)
    release_run_dir(out)
    assert "detector_sha256" in (out / CONFIG_FILE).read_text()
    check_compatible(out, learned, mini_split.episodes)  # same weights: resumes
    card = json.loads(card_path_for(model).read_text())
    card_path_for(model).write_text(json.dumps({**card, "threshold": 0.6}))
    with pytest.raises(RunDirError, match=r"another learned-detector model.*config\.yaml"):
        check_compatible(out, learned, mini_split.episodes)
    plain = tmp_path / "plain"
    prepare_run_dir(plain, _config(mini_split, "agent.detector=gt_noisy"), mini_split.episodes)
    release_run_dir(plain)
    assert "detector_sha256" not in (plain / CONFIG_FILE).read_text()
    # a learned run made before digests were recorded cannot be told apart: refused too
    doc = yaml.safe_load((out / CONFIG_FILE).read_text())
    del doc["data"]["detector_sha256"]
    (out / CONFIG_FILE).write_text(yaml.safe_dump(doc))
    with pytest.raises(RunDirError, match="not recorded"):
        check_compatible(out, learned, mini_split.episodes)


def test_a_retrained_frontier_prior_does_not_resume_an_older_run(tmp_path, mini_split):
    """The frontier prior's weights are part of a full run's identity, as the detector's:
    other weights, or the prior switched off, -> refused; frontier runs carry no digest."""
    import shutil

    from objnav_mj.agent.frontier_prior import DEFAULT_MODEL
    from objnav_mj.onnx_session import card_path_for

    model = tmp_path / "m" / "frontier_prior.onnx"
    model.parent.mkdir()
    shutil.copy(DEFAULT_MODEL, model)
    shutil.copy(card_path_for(DEFAULT_MODEL), card_path_for(model))
    full = _config(mini_split, "agent.variant=full", f"agent.prior_model_path={model}")
    out = tmp_path / "run"
    prepare_run_dir(out, full, mini_split.episodes)
    release_run_dir(out)
    assert "frontier_prior_sha256" in (out / CONFIG_FILE).read_text()
    check_compatible(out, full, mini_split.episodes)  # same weights: resumes
    card = json.loads(card_path_for(model).read_text())
    card_path_for(model).write_text(json.dumps({**card, "best_epoch": -1}))
    with pytest.raises(RunDirError, match=r"another frontier prior model.*config\.yaml"):
        check_compatible(out, full, mini_split.episodes)
    off = _config(mini_split, "agent.variant=full", "agent.frontier_prior=none")
    with pytest.raises(RunDirError):
        check_compatible(out, off, mini_split.episodes)
    plain = tmp_path / "plain"
    prepare_run_dir(plain, _config(mini_split, "agent.variant=frontier"), mini_split.episodes)
    release_run_dir(plain)
    assert "frontier_prior_sha256" not in (plain / CONFIG_FILE).read_text()
