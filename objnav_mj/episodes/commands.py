"""Click commands of the episodes layer (imports stay light; work modules load on use)."""

from __future__ import annotations

import logging
import sys
from collections import Counter
from pathlib import Path

import click

from objnav_mj.cli_support import fail


@click.command("episodes")
@click.option(
    "--scenes",
    "scenes_dir",
    required=True,
    type=click.Path(exists=True, file_okay=False, path_type=Path),
    help="Directory of scene *.xml files, subfolders included (with optional .json sidecars).",
)
@click.option("--per-scene", type=click.IntRange(min=1), default=10, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
@click.option(
    "--out",
    required=True,
    type=click.Path(dir_okay=False, path_type=Path),
    help="Output episode file (.json.gz).",
)
@click.option(
    "--scenes-root",
    type=click.Path(exists=True, file_okay=False, path_type=Path),
    default=None,
    help="Root that scene_id paths are relative to [parent of --scenes].",
)
@click.option(
    "--sampler",
    type=click.Choice(["1", "2"]),
    default=None,
    help="1: the v1 rules (one storey; --min/--max-geodesic apply); 2: the v2 rules (storeys, "
    "d0 strata). [default: the one of the scenes' generator version, read from their "
    "sidecars; scenes without one: 1, or 2 when one has two storeys]",
)
@click.option(
    "--min-geodesic", type=float, default=None, help="Sampler 1: shortest d0, metres [1.0]."
)
@click.option(
    "--max-geodesic", type=float, default=None, help="Sampler 1: longest d0, metres [30.0]."
)
@click.option(
    "--categories", default=None, help="Comma-separated goal categories [the six HM3D categories]."
)
@click.option(
    "--no-validate", is_flag=True, help="Skip `objnav-bench validate` of the scenes first."
)
def generate_episodes(
    scenes_dir: Path,
    per_scene: int,
    seed: int,
    out: Path,
    scenes_root: Path | None,
    sampler: str | None,
    min_geodesic: float | None,
    max_geodesic: float | None,
    categories: str | None,
    no_validate: bool,
) -> None:
    """Sample ObjectNav episodes for every scene under a directory (validated first; scenes
    without a metadata sidecar use metadata derived from their MJCF). The sampler follows the
    scenes' generator version; any failure is one line (exit 2)."""
    from objnav_mj.cli_support import one_line
    from objnav_mj.episodes.sampler_choice import choose_sampler, scene_sampling
    from objnav_mj.episodes.sampling import generate_episodes_for_dir, sampler_recipe
    from objnav_mj.episodes.schema import save_episodes
    from objnav_mj.episodes.version import EPISODE_GENERATOR_VERSIONS
    from objnav_mj.errors import ObjnavError
    from objnav_mj.scenes.discover import find_scene_files

    try:
        scenes = [scene_sampling(x) for x in find_scene_files(scenes_dir)]
        number = choose_sampler(scenes, None if sampler is None else int(sampler))
    except ObjnavError as exc:
        fail(one_line(exc))
    fields: dict = {}
    if categories:
        fields["categories"] = [c.strip() for c in categories.split(",") if c.strip()]
    if number == 1:
        for key, value in (("min_geodesic", min_geodesic), ("max_geodesic", max_geodesic)):
            if value is not None:
                fields[key] = value
    else:
        given = [
            n
            for n, v in (("--min-geodesic", min_geodesic), ("--max-geodesic", max_geodesic))
            if v is not None
        ]
        if given:
            fail(
                f"{' and '.join(given)} set sampler 1's d0 range, but these scenes are sampled "
                f"by sampler {number} (its d0 strata are fixed); leave them out"
            )
    try:
        sampling = sampler_recipe(number).config(**fields)
    except ValueError as exc:  # pydantic's ValidationError: a bad --categories or range
        fail(f"bad sampling option: {one_line(exc)}")
    if not no_validate:
        _validate_first(scenes_dir)
    try:
        episodes = generate_episodes_for_dir(
            scenes_dir, per_scene, seed, sampling=sampling, scenes_root=scenes_root, sampler=number
        )
    except (ObjnavError, ValueError, OSError) as exc:
        fail(one_line(exc))
    except Exception as exc:  # a bug: still one line; -vv logs the traceback
        logging.getLogger(__name__).debug("sampling failed", exc_info=True)
        fail(
            f"sampling episodes in {scenes_dir} failed: {type(exc).__name__}: {one_line(exc)} "
            "(objnav-bench -vv shows where)"
        )
    version = EPISODE_GENERATOR_VERSIONS[number]
    save_episodes(episodes, out, extra={"episode_generator_version": version})
    counts = Counter(e.object_category for e in episodes)
    per_category = ", ".join(f"{c}={n}" for c, n in sorted(counts.items())) or "none"
    click.echo(
        f"wrote {len(episodes)} episodes to {out} ({per_category}; sampler {number}, "
        f"episode generator {version})"
    )
    root = scenes_root or scenes_dir.parent
    click.echo(f"run them with: objnav-bench run --episodes {out} --scenes {root}")


def _validate_first(scenes_dir: Path) -> None:
    """`objnav-bench validate` on the scenes: stop (exit 2) before sampling if any is broken."""
    from objnav_mj.scenes.commands import print_reports
    from objnav_mj.scenes.metadata import SceneFileError
    from objnav_mj.scenes.validate import validate_dir

    try:
        reports = validate_dir(scenes_dir)
    except SceneFileError as exc:
        fail(str(exc))
    bad = print_reports(reports, quiet=True)
    if bad:
        fail(
            f"{bad}/{len(reports)} scenes in {scenes_dir} are invalid (above); fix them or pass "
            "--no-validate"
        )
    for rep in reports:
        for warning in rep.warnings:
            click.echo(f"WARN {rep.path}: {warning}", err=True)


data_root_option = click.option(
    "--root",
    type=click.Path(exists=True, file_okay=False, path_type=Path),
    default=None,
    help="Data root holding scenes/ and episodes/ [the repository].",
)
"""The --root of the commands that read a frozen split."""


@click.command("verify-split")
@click.argument("name")
@data_root_option
def verify_split(name: str, root: Path | None) -> None:
    """Recompute a split's sha256 sums; exit non-zero on any difference from the manifest."""
    from objnav_mj.episodes.splits import verify_split_files
    from objnav_mj.paths import data_root

    problems = verify_split_files(name, root or data_root())
    for p in problems:
        click.echo(f"DIFF {p}", err=True)
    if problems:
        click.echo(f"split {name!r}: {len(problems)} difference(s)", err=True)
        sys.exit(1)
    click.echo(f"split {name!r}: all files match the manifest")


@click.command("freeze-split")
@click.argument("name")
@click.option(
    "--root",
    type=click.Path(file_okay=False, path_type=Path),
    default=None,
    help="Data root to write scenes/ and episodes/ into [the repository].",
)
@click.option(
    "--workers",
    type=click.IntRange(min=1),
    default=1,
    show_default=True,
    help="Processes sampling houses' episodes in parallel (same bytes).",
)
def freeze_split(name: str, root: Path | None, workers: int) -> None:
    """Regenerate a split's scenes and episodes from its spec and write the manifest."""
    from objnav_mj.episodes.splits import SplitError, build_split, get_spec
    from objnav_mj.paths import data_root

    try:
        if root is None and not get_spec(name).frozen:
            raise SplitError(
                f"split {name!r} is generated on demand, not committed: "
                f"pass --root DIR to write it somewhere"
            )
        manifest = build_split(name, root or data_root(), workers=workers)
    except SplitError as exc:
        fail(str(exc))
    click.echo(
        f"split {name!r}: {manifest['num_scenes']} scenes, {manifest['num_episodes']} "
        f"episodes, {len(manifest['files'])} files (scene generator "
        f"{manifest['scene_generator_version']})"
    )


@click.command("split-stats")
@click.argument("name")
@data_root_option
@click.option("--json", "as_json", is_flag=True, help="Print the figures as JSON.")
def split_stats(name: str, root: Path | None, as_json: bool) -> None:
    """Print a split's house and episode figures (area, rooms, d0, visibility, storeys...)."""
    import json

    from objnav_mj.episodes.schema import EpisodeFileError, load_episodes
    from objnav_mj.episodes.splits import SplitError, materialise_split
    from objnav_mj.episodes.stats import format_statistics, split_statistics
    from objnav_mj.paths import data_root

    base = root or data_root()
    path = base / "episodes" / f"{name}.json.gz"
    if not path.is_file():
        fail(f"split {name!r}: no episode file {path}")
    try:
        episodes = load_episodes(path)
        if (base / "episodes" / f"{name}.manifest.json").is_file():
            from objnav_mj.episodes.splits import load_specs

            spec = load_specs().get(name)
            if spec is not None and spec.scenes == "materialise":
                materialise_split(name, base)
    except (EpisodeFileError, SplitError) as exc:
        fail(str(exc))
    stats = split_statistics(episodes, base / "scenes")
    if as_json:
        click.echo(json.dumps(stats, indent=1, sort_keys=True))
    else:
        click.echo(format_statistics(name, stats))
