"""Helpers every test layer shares: the command line in-process, and the small run settings."""

from __future__ import annotations

from click.testing import CliRunner, Result

from objnav_mj.cli import main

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
