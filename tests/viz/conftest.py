"""One real run directory for the visualisation tests, built once per session.

The `mini` split (committed, or regenerated into a tmp dir with the episodes layer's tools),
the full agent on the offline `prior` VLM backend (so there are VLM exchanges to show), two
episodes capped at a few steps: a real runner output, small enough for the test budget.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from objnav_mj import paths

MAX_STEPS = 24
EPISODES = 2
CHROMIUM = "/usr/bin/chromium"


@pytest.fixture(scope="session")
def run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished run of the full agent (prior VLM) on two mini episodes."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    from objnav_mj.bench.config import build_run_config
    from objnav_mj.bench.runner import run_benchmark

    committed = paths.episodes_file("mini_v1")
    if committed.exists() and paths.scenes_dir("mini_v1").is_dir():
        episodes, scenes = committed, paths.data_root() / "scenes"
    else:
        from objnav_mj.episodes.splits import build_split

        root = tmp_path_factory.mktemp("data")
        build_split("mini_v1", root)
        episodes, scenes = root / "episodes" / "mini_v1.json.gz", root / "scenes"
    config = build_run_config(
        None,
        {"split": "mini_v1", "agent.variant": "full", "vlm.backend": "prior", "workers": 1},
        [
            f"episodes_path={episodes}",
            f"scenes_root={scenes}",
            f"sim.max_steps={MAX_STEPS}",
            f"max_episodes={EPISODES}",
            "vlm.always_build_images=true",  # the prior scorer reads none: hash them anyway
        ],
    )
    out = tmp_path_factory.mktemp("runs") / "full-prior"
    summary = run_benchmark(config, out, progress=False)
    assert len(summary.records) == EPISODES
    return out


@pytest.fixture(scope="session")
def episode_ids(run_dir: Path) -> list[str]:
    """The run's episode ids, sorted."""
    from objnav_mj.bench.records import read_records

    return sorted(r["episode_id"] for r in read_records(run_dir))


@pytest.fixture()
def chromium() -> str:
    """Path of Debian's chromium; the test is skipped (with the reason) when it is absent."""
    path = CHROMIUM if Path(CHROMIUM).exists() else shutil.which("chromium")
    if not path:
        pytest.skip(
            f"headless Chromium not installed ({CHROMIUM} missing): apt-get install -y chromium"
        )
    return path
