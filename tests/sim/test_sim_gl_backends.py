"""Both headless GL backends run the same episode to the same record, and exit quietly.

Each backend runs in its own process (MuJoCo fixes MUJOCO_GL at import). A backend whose
library is missing is skipped, unless OBJNAV_REQUIRE_GL_BACKENDS names it (CI sets
`egl,osmesa` after installing both, so there a missing one fails instead of skipping).
"""

import ctypes.util
import json
import os
import subprocess
import sys

import pytest

BACKENDS = {"egl": "EGL", "osmesa": "OSMesa"}
REQUIRED = {b for b in os.environ.get("OBJNAV_REQUIRE_GL_BACKENDS", "").split(",") if b}

EPISODE = """
import json, sys
from objnav_mj.bench.config import build_run_config
from objnav_mj.bench.episode import EpisodeWorker, resolve_data_paths
from objnav_mj.bench.records import deterministic_view
from objnav_mj.episodes.schema import load_episodes
cfg = build_run_config(None, {"split": "mini", "agent.variant": "frontier"},
                       ["sim.max_steps=40", "sim.width=320", "sim.height=240"])
episode = load_episodes(resolve_data_paths(cfg)[0])[0]
worker = EpisodeWorker(cfg, sys.argv[1])
record = worker.run(episode)
print(json.dumps(deterministic_view(record), sort_keys=True))
"""


def _available(backend: str) -> bool:
    return ctypes.util.find_library(BACKENDS[backend]) is not None


def _run_episode(backend: str, out_dir) -> tuple[dict, str]:
    env = {**os.environ, "MUJOCO_GL": backend, "PYOPENGL_PLATFORM": backend}
    out_dir.mkdir(parents=True, exist_ok=True)  # the run directory (the runner makes it)
    proc = subprocess.run(
        [sys.executable, "-c", EPISODE, str(out_dir)],
        env=env,
        capture_output=True,
        text=True,
        timeout=240,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1]), proc.stderr


@pytest.mark.slow
def test_backends_give_identical_records_and_exit_quietly(tmp_path):
    missing = sorted(b for b in BACKENDS if not _available(b))
    if REQUIRED & set(missing):
        pytest.fail(f"required GL backends missing: {sorted(REQUIRED & set(missing))}")
    present = [b for b in BACKENDS if b not in missing]
    if not present:
        pytest.skip("no headless GL backend installed")
    records = {}
    for backend in present:
        # the worker is never closed: the atexit hook must still free the context quietly
        records[backend], stderr = _run_episode(backend, tmp_path / backend)
        assert "Traceback" not in stderr and "Exception ignored" not in stderr, stderr
        assert records[backend]["num_steps"] > 0
    first = records[present[0]]
    for backend in present[1:]:
        assert records[backend] == first, backend
    if len(present) < 2:
        pytest.skip(f"only {present} available: nothing to compare against")
