"""Ctrl-C (SIGINT to the process group) and SIGTERM (to the parent) stop a real `run` quickly.

Finished episodes stay recorded; the ones in flight leave nothing, and a rerun runs them.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from objnav_mj.bench.records import read_records
from objnav_mj.cli import main
from tests.testkit import SMALL_FRAMES

# long enough episodes that some are in flight when the signal lands
SLOW = ("sim.max_steps=400", *SMALL_FRAMES)
ARGS = ["--agent", "random", "--split", "mini_v1", "--workers", "2", "--max-episodes", "3"]
STOP_WITHIN_S = 2.0


def group_members(pgid: int) -> list[str]:
    """`pid state command` of the live processes of a group; zombies are dead (an exited
    worker whose parent went first waits for init to reap it)."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            cmd = (stat.parent / "cmdline").read_bytes().replace(b"\0", b" ")[:120]
        except OSError:
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            out.append(f"{stat.parent.name} {fields[0]} {cmd.decode(errors='replace')}")
    return out


@pytest.mark.slow
@pytest.mark.parametrize(("signum", "to_group"), [(signal.SIGINT, True), (signal.SIGTERM, False)])
def test_signal_stops_the_run_fast_and_resume_finishes_it(tmp_path, mini_split, signum, to_group):
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "objnav_mj.cli", "run", *ARGS, "--no-progress"]
    cmd += ["--out", str(out), *SLOW, *mini_split.overrides()]
    proc = subprocess.Popen(
        cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True
    )
    records = out / "episodes.jsonl"
    deadline = time.monotonic() + 180
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if records.exists() and records.read_bytes().count(b"\n") >= 1:
                break
            time.sleep(0.05)
        assert proc.poll() is None, "the run ended before the signal"
        t0 = time.monotonic()
        if to_group:  # what a terminal's Ctrl-C does: the parent and its workers get SIGINT
            os.killpg(proc.pid, signum)
        else:  # what a service manager does: only the parent gets SIGTERM
            proc.send_signal(signum)
        _, stderr = proc.communicate(timeout=30)
        stopped_after = time.monotonic() - t0
        while group_members(proc.pid) and time.monotonic() - t0 < STOP_WITHIN_S:
            time.sleep(0.05)
        workers_left = group_members(proc.pid)
    finally:
        if group_members(proc.pid):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert stopped_after < STOP_WITHIN_S, f"took {stopped_after:.1f} s to stop"
    assert not workers_left, f"processes outlived the run: {workers_left}"
    assert proc.returncode == 128 + signum
    assert "interrupted; finished episodes are kept" in stderr
    assert "Traceback" not in stderr
    kept = read_records(out)
    assert 1 <= len(kept) < 3
    res = CliRunner().invoke(
        main,
        ["run", *ARGS, "--no-progress", "--out", str(out), *SLOW, *mini_split.overrides()],
        catch_exceptions=False,
    )
    assert res.exit_code == 0, res.output
    assert f"3/3 episodes ({3 - len(kept)} run now, {len(kept)} resumed)" in res.output
    ids = [r["episode_id"] for r in read_records(out)]
    assert len(ids) == len(set(ids)) == 3
    assert kept == read_records(out)[: len(kept)]  # finished episodes were not rerun
    assert all(Path(out / "steps" / f"{i}.json.gz").is_file() for i in ids)
