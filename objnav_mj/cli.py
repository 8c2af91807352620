"""The `objnav-bench` command. Thin: every command is a click command defined in its layer.

Commands are imported lazily so that `objnav-bench --help` stays fast and a command's heavy
dependencies (torch, rendering) load only when that command runs.
"""

from __future__ import annotations

import importlib
from pathlib import Path

import click

# name -> "module:attribute" of a click.Command (or click.Group)
GENERATE_COMMANDS = {
    "scenes": "objnav_mj.scenes.commands:generate_scenes",
    "episodes": "objnav_mj.episodes.commands:generate_episodes",
}
SHOW_COMMANDS = {
    "scene": "objnav_mj.scenes.commands:show_scene",
    "episode": "objnav_mj.bench.viz.commands:show_episode",
}
TOP_COMMANDS = {
    "validate": "objnav_mj.scenes.commands:validate",
    "scene-metadata": "objnav_mj.scenes.commands:scene_metadata",
    "verify-split": "objnav_mj.episodes.commands:verify_split",
    "freeze-split": "objnav_mj.episodes.commands:freeze_split",
    "split-stats": "objnav_mj.episodes.commands:split_stats",
    "run": "objnav_mj.bench.commands:run",
    "report": "objnav_mj.bench.commands:report",
    "compare": "objnav_mj.bench.commands:compare",
    "ablate": "objnav_mj.bench.commands:ablate",
    "video": "objnav_mj.bench.viz.commands:video",
    "serve-vlm": "objnav_mj.vlm.commands:serve_vlm",
    "build-detector-data": "objnav_mj.perception.commands:build_detector_data",
    "train-detector": "objnav_mj.perception.commands:train_detector",
    "eval-detector": "objnav_mj.perception.commands:eval_detector",
    "tune-detector": "objnav_mj.perception.commands:tune_detector",
    "build-scorer-data": "objnav_mj.perception.scorer_commands:build_scorer_data",
    "train-scorer": "objnav_mj.perception.scorer_commands:train_scorer",
    "build-frontier-data": "objnav_mj.perception.frontier_commands:build_frontier_data",
    "train-frontier-prior": "objnav_mj.perception.frontier_commands:train_frontier_prior",
}


class LazyGroup(click.Group):
    """A click group whose subcommands are imported on first use."""

    def __init__(self, *args: object, lazy: dict[str, str] | None = None, **kwargs: object):
        super().__init__(*args, **kwargs)
        self.lazy = dict(lazy or {})

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted(set(super().list_commands(ctx)) | set(self.lazy))

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name in self.lazy:
            module_name, attr = self.lazy[cmd_name].split(":")
            try:
                module = importlib.import_module(module_name)
            except ModuleNotFoundError as exc:
                raise click.ClickException(f"command {cmd_name!r} is unavailable: {exc}") from exc
            return getattr(module, attr)
        return super().get_command(ctx, cmd_name)


class TopGroup(LazyGroup):
    """The top-level group: any `ObjnavError` a command lets through ends as one line, exit 2."""

    def invoke(self, ctx: click.Context) -> object:
        try:
            return super().invoke(ctx)
        except Exception as exc:
            from objnav_mj.errors import ObjnavError  # here, so `--help` does not load pydantic

            if not isinstance(exc, ObjnavError):
                raise
            from objnav_mj.cli_support import fail, one_line

            fail(one_line(exc))


@click.group(cls=TopGroup, lazy=TOP_COMMANDS)
@click.option("-v", "--verbose", count=True, help="More log output (-v info, -vv debug).")
@click.option(
    "--data-root",
    type=click.Path(file_okay=False, path_type=Path),
    default=None,
    help="Directory holding the benchmark's scenes/ and episodes/ (sets OBJNAV_DATA) "
    "[the checkout, or the copy `pip install .` ships].",
)
def main(verbose: int, data_root: Path | None) -> None:
    """objnav-bench: zero-shot ObjectNav benchmark on procedural MuJoCo houses."""
    import logging
    import os

    if data_root is not None:  # through the environment, so worker processes see it too
        from objnav_mj.paths import DATA_ENV

        os.environ[DATA_ENV] = str(data_root.resolve())

    level = logging.WARNING - 10 * min(verbose, 2)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")


@main.group(cls=LazyGroup, lazy=GENERATE_COMMANDS)
def generate() -> None:
    """Generate scenes or episodes."""


@main.group(cls=LazyGroup, lazy=SHOW_COMMANDS)
def show() -> None:
    """Draw a scene or an episode."""


if __name__ == "__main__":
    main()
