"""Helpers every test layer shares: the command line in-process, the small run settings, and
the scripts loaded as modules."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

from click.testing import CliRunner, Result

from objnav_mj.cli import main

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"

SMALL_FRAMES: tuple[str, ...] = ("sim.width=160", "sim.height=120")
"""Overrides for 160 x 120 frames: enough for the agents, a fraction of the render time."""

FAST: tuple[str, ...] = ("sim.max_steps=30", *SMALL_FRAMES)
"""Overrides for short, cheap episodes (runner, resume and custom-agent tests)."""


def cli(*args: str) -> Result:
    """`objnav-bench ARGS...` in this process; exceptions propagate (a crash fails the test)."""
    return CliRunner().invoke(main, list(args), catch_exceptions=False)


def run_cli(args: list[str] | tuple[str, ...]) -> Result:
    """`objnav-bench run --no-progress ARGS...`."""
    return cli("run", "--no-progress", *args)


def load_script(name: str) -> ModuleType:
    """scripts/NAME.py as a module (scripts/ is not a package), registered in sys.modules so
    that its dataclasses can look their module up by name."""
    spec = importlib.util.spec_from_file_location(name, SCRIPTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module
