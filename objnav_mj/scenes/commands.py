"""Click commands of the scenes layer: generate scenes, validate, show scene.

Module-level imports stay light (click only); the heavy modules load inside each command.
"""

from __future__ import annotations

from pathlib import Path
from typing import NoReturn

import click


def input_error(message: str) -> NoReturn:
    """A one-line `error: ...` on stderr with exit code 2 (bad input), as every command gives."""
    from objnav_mj.cli_support import fail

    fail(message)


def parse_seeds(text: str) -> list[int]:
    """'0-19' or '0,3,7-9' -> sorted unique seeds; click.BadParameter naming --seeds otherwise."""
    from objnav_mj.seeding import parse_seeds as parse

    try:
        return parse(text)
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint="--seeds") from None


@click.command("scenes")
@click.option(
    "--seeds",
    "seeds_text",
    default="0-19",
    show_default=True,
    help="Seeds to generate, e.g. 0-19 or 0,5,10-12.",
)
@click.option(
    "--out",
    "out_dir",
    type=click.Path(file_okay=False, path_type=Path),
    required=True,
    help="Output directory for house_<seed>.xml / .json.",
)
@click.option(
    "--generator-version",
    type=click.IntRange(1, 3),
    default=1,
    show_default=True,
    help="Scene generator: 1 (v1 splits, one storey), 2 (HM3D-sized, one or two storeys) or "
    "3 (the hard tier: layout families, one to three storeys).",
)
def generate_scenes(seeds_text: str, out_dir: Path, generator_version: int) -> None:
    """Generate procedural houses (MJCF + metadata JSON), one per seed."""
    from tqdm import tqdm

    from objnav_mj.scenes.generate import GenerationError, write_house

    seeds = parse_seeds(seeds_text)
    for seed in tqdm(seeds, desc="houses", unit="house", disable=len(seeds) < 2):
        try:
            write_house(seed, out_dir, generator_version)
        except GenerationError as exc:
            raise click.ClickException(str(exc)) from exc
    click.echo(f"wrote {len(seeds)} houses to {out_dir}")


@click.command("validate")
@click.argument("path", type=click.Path(exists=True, path_type=Path))
@click.option("--quiet", is_flag=True, help="Only print problems and the summary.")
def validate(path: Path, quiet: bool) -> None:
    """Check every scene in PATH (a directory or one .xml): compiles, connected, reachable,
    no interpenetration; exits 2 (bad input, as every command) naming the file and the object
    ids of any problem."""
    from objnav_mj.cli_support import EXIT_USAGE
    from objnav_mj.scenes.metadata import SceneFileError
    from objnav_mj.scenes.validate import validate_dir, validate_scene

    try:
        reports = [validate_scene(path)] if path.is_file() else validate_dir(path)
    except SceneFileError as exc:
        input_error(str(exc))
    bad = print_reports(reports, quiet)
    click.echo(f"{len(reports) - bad}/{len(reports)} scenes valid")
    if bad:
        raise SystemExit(EXIT_USAGE)


def print_reports(reports: list, quiet: bool = False) -> int:
    """Echo validation reports (OK / WARN / FAIL lines naming the file); returns how many failed."""
    bad = 0
    for rep in reports:
        for warning in rep.warnings:
            if not quiet:
                click.echo(f"WARN {rep.path}: {warning}", err=True)
        if rep.ok:
            if not quiet:
                counts = ", ".join(f"{k}={v}" for k, v in rep.category_counts.items())
                click.echo(f"OK   {rep.path}: {counts}")
        else:
            bad += 1
            for problem in rep.problems:
                where = "" if problem.startswith(rep.path) else f"{rep.path}: "
                click.echo(f"FAIL {where}{problem}", err=True)
    return bad


@click.command("scene-metadata")
@click.argument("xml_path", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option(
    "--out",
    type=click.Path(dir_okay=False, path_type=Path),
    default=None,
    help="Where to write it [the scene's sidecar: SCENE.json next to SCENE.xml].",
)
@click.option("--force", is_flag=True, help="Overwrite an existing file.")
def scene_metadata(xml_path: Path, out: Path | None, force: bool) -> None:
    """Write the metadata sidecar derived from a scene's MJCF, for you to edit.

    Objects come from geoms named obj<instance_id>_<category>[_<part>], one room of type
    `unknown` per floor geom (floor_*, or a plane facing up cut to the walls): rename the
    room types (bedroom, kitchen, ...) and split rooms as you like, then run
    `objnav-bench validate` on the scene.
    """
    from objnav_mj.scenes.derive import derive_metadata
    from objnav_mj.scenes.metadata import SceneFileError, metadata_path_for, save_metadata
    from objnav_mj.scenes.validate import load_model

    target = out or metadata_path_for(xml_path)
    if target.exists() and not force:
        input_error(f"{target} exists; pass --force to overwrite it")
    try:
        meta = derive_metadata(load_model(xml_path))
    except SceneFileError as exc:
        text = str(exc)
        message = text if text.startswith(str(xml_path)) else f"{xml_path}: {text}"
        input_error(message)
    save_metadata(meta, target)
    click.echo(
        f"wrote {target}: {len(meta.rooms)} rooms (type 'unknown': edit them), "
        f"{len(meta.objects)} objects"
    )


@click.command("scene")
@click.argument("xml_path", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option(
    "--out",
    "out_png",
    type=click.Path(dir_okay=False, path_type=Path),
    required=True,
    help="PNG of the top-down drawing.",
)
@click.option(
    "--ego", is_flag=True, help="Also render egocentric 640x480 views per room into <out>_ego.png."
)
@click.option(
    "--per-room",
    type=click.IntRange(1, 64),
    default=2,
    show_default=True,
    help="Egocentric views per room.",
)
def show_scene(xml_path: Path, out_png: Path, ego: bool, per_room: int) -> None:
    """Draw a scene from above with room types and object categories labelled."""
    from objnav_mj.gl import GLBackendError, select_gl_backend

    select_gl_backend()  # before mujoco is imported: it reads MUJOCO_GL once
    from objnav_mj.scenes.metadata import SceneFileError
    from objnav_mj.scenes.show import draw_topdown, render_ego_views

    try:
        click.echo(f"wrote {draw_topdown(xml_path, out_png)}")
        if ego:
            ego_png = out_png.with_name(out_png.stem + "_ego.png")
            click.echo(f"wrote {render_ego_views(xml_path, ego_png, per_room)}")
    except (SceneFileError, GLBackendError) as exc:
        input_error(str(exc))
