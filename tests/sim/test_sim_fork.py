"""An async vector env after the parent used an env: gymnasium's default start method (fork
on Linux), in a plain script without a `__main__` guard, as a new user writes it.

Before every fork objnav_mj.gl frees the GPU resources and terminates the EGL display, so the
forked workers build their own context instead of waiting for the parent's driver threads;
the parent's env re-uploads its scene and renders the same pixels as before the fork. OSMesa
cannot be torn down: there the child says to set LP_NUM_THREADS=0, and with it works.
"""

from __future__ import annotations

import ctypes.util
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

SCRIPT = textwrap.dedent(
    """
    import gymnasium as gym
    import numpy as np
    import objnav_mj

    small = {"width": 64, "height": 48, "max_steps": 20}
    env = gym.make("objnav_mj/ObjectNav-v0", split="mini_v1", config=small)
    env.reset(seed=0)
    env.step(2)
    before = env.unwrapped._renderer.render(semantic=True)
    envs = gym.make_vec(
        "objnav_mj/ObjectNav-v0", num_envs=2, vectorization_mode="async",
        split="mini_v1", config=small,
    )
    obs, infos = envs.reset(seed=3)
    for _ in range(3):
        obs, rewards, terminated, truncated, infos = envs.step(np.array([1, 2]))
    assert obs["rgb"].shape == (2, 48, 64, 3) and obs["rgb"].any()
    after = env.unwrapped._renderer.render(semantic=True)
    assert all(np.array_equal(a, b) for a, b in zip(before, after)), "parent pixels changed"
    env.step(1)
    envs.close()
    env.close()
    print("async vector env ok", envs.metadata.get("autoreset_mode"))
    """
)


def _run(tmp_path: Path, backend: str, **extra: str) -> subprocess.CompletedProcess:
    if ctypes.util.find_library({"egl": "EGL", "osmesa": "OSMesa"}[backend]) is None:
        pytest.skip(f"no {backend} library")
    script = tmp_path / "plain_script.py"  # no __main__ guard, gymnasium's default context
    script.write_text(SCRIPT)
    env = {k: v for k, v in os.environ.items() if k != "LP_NUM_THREADS"}
    env.update(PYTHONPATH=str(ROOT), MUJOCO_GL=backend, PYOPENGL_PLATFORM=backend, **extra)
    return subprocess.run(
        [sys.executable, str(script)],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def test_async_vector_env_forks_after_the_parent_used_an_env(tmp_path):
    proc = _run(tmp_path, "egl")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "async vector env ok" in proc.stdout


def test_osmesa_after_fork_says_what_to_set_and_works_with_it(tmp_path):
    proc = _run(tmp_path, "osmesa")
    assert proc.returncode != 0 and "set LP_NUM_THREADS=0" in proc.stderr
    proc = _run(tmp_path, "osmesa", LP_NUM_THREADS="0")
    assert proc.returncode == 0, proc.stderr[-3000:]
