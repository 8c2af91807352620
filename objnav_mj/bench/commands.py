"""`objnav-bench run | report | compare | ablate` (registered lazily in objnav_mj/cli.py).

Module-level imports stay light (click, stdlib): the simulator, the agent and pandas load only
inside the command that needs them. Input errors end in a one-line `error: ...` on stderr and
exit code 2, before anything is written.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from objnav_mj.cli_support import fail, one_line, output_path
from objnav_mj.errors import ObjnavError
from objnav_mj.variants import AGENT_CHOICES, VLM_BACKENDS, lookup_agent

PRIVILEGED_TITLE = ", privileged: its agent reads ground truth (a ceiling, not an agent)"
"""Added to the title of a privileged run's report."""
TIMESTAMP_HELP = "With --html: the writing time in the page's footer (else byte-reproducible)."


def _run_flags(
    split: str | None,
    agent: str | None,
    vlm: str | None,
    vlm_base_url: str | None,
    vlm_model: str | None,
    workers: int | None,
    max_episodes: int | None,
    seed: int | None,
    executor: str | None,
    address: str | None,
) -> dict[str, Any]:
    """Command-line flags as dotted RunConfig keys (None = not given)."""
    custom = agent is not None and ":" in agent  # a factory module:attribute (agent_api)
    choice = None if agent is None or custom else lookup_agent(agent)
    if agent is not None and not custom and choice is None:
        fail(
            f"unknown agent {agent!r} (choose from {', '.join(AGENT_CHOICES)}, "
            "or a custom factory module:attribute)"
        )
    if split is not None and (split.endswith((".json", ".json.gz")) or Path(split).is_file()):
        fail(f"--split takes a split name; for the episode file {split!r} use --episodes FILE")
    if vlm is not None and vlm not in VLM_BACKENDS:
        fail(f"unknown VLM backend {vlm!r} (choose from {', '.join(VLM_BACKENDS)})")
    if executor is not None and executor not in ("process", "ray"):
        fail(f"unknown executor {executor!r} (choose from process, ray)")
    flags: dict[str, Any] = {
        "split": split,
        "vlm.backend": vlm,
        "vlm.base_url": vlm_base_url,
        "vlm.model": vlm_model,
        "workers": workers,
        "max_episodes": max_episodes,
        "seed": seed,
        "executor": executor,
        "ray_address": address,
    }
    if custom:
        flags["agent_factory"] = agent
    elif choice is not None:
        flags.update(choice.flags)
    return flags


def _run_options(fn: Any) -> Any:  # noqa: ANN401 - click decorator plumbing
    """Options shared by `run` and `ablate`."""
    options = [
        click.option("--split", default=None, help="Split name (episodes/<split>.json.gz); val."),
        click.option(
            "--vlm",
            default=None,
            help=f"VLM backend: {' | '.join(VLM_BACKENDS)} ({next(iter(VLM_BACKENDS))}).",
        ),
        click.option("--vlm-base-url", default=None, help="OpenAI-compatible server URL."),
        click.option("--vlm-model", default=None, help="Model name on that server."),
        click.option(
            "--workers", type=int, default=None, help="Worker processes (default: all CPUs)."
        ),
        click.option("--max-episodes", type=int, default=None, help="Only the first K episodes."),
        click.option("--seed", type=int, default=None, help="Run seed (0)."),
        click.option("--executor", default=None, help="process (default) | ray."),
        click.option("--address", default=None, help="Ray cluster address for --executor ray."),
        click.option("--no-progress", is_flag=True, help="No progress bar."),
        click.argument("overrides", nargs=-1),
    ]
    for opt in reversed(options):
        fn = opt(fn)
    return fn


@click.command("run")
@click.option(
    "--agent",
    default=None,
    help=f"Agent: {' | '.join(AGENT_CHOICES)} ({next(iter(AGENT_CHOICES))}), or a custom agent "
    "factory module:attribute (e.g. examples.depth_wanderer:make_agent; see "
    "objnav_mj/bench/agent_api.py).",
)
@click.option(
    "--episodes",
    "episodes_file",
    type=click.Path(dir_okay=False, path_type=Path),
    default=None,
    help="Episode file (.json.gz, from `generate episodes`) instead of a split; runs and "
    "reports are named after it.",
)
@click.option(
    "--scenes",
    "scenes_root",
    type=click.Path(file_okay=False, path_type=Path),
    default=None,
    help="Directory the episodes' scene_id paths are relative to (with --episodes: default "
    "the current directory; else the repository's scenes/).",
)
@click.option(
    "--out",
    type=click.Path(path_type=Path),
    default=None,
    callback=output_path,
    help="Run directory (default runs/<split or episode file>-<agent>[-<vlm>]).",
)
@click.option(
    "--config", "config_file", type=click.Path(path_type=Path), default=None, help="YAML config."
)
@_run_options
def run(
    agent: str | None,
    episodes_file: Path | None,
    scenes_root: Path | None,
    out: Path | None,
    config_file: Path | None,
    split: str | None,
    vlm: str | None,
    vlm_base_url: str | None,
    vlm_model: str | None,
    workers: int | None,
    max_episodes: int | None,
    seed: int | None,
    executor: str | None,
    address: str | None,
    no_progress: bool,
    overrides: tuple[str, ...],
) -> None:
    """Evaluate an agent on a split or an episode file (--episodes); resumes DIR (--out) if it
    holds a killed run. Ctrl-C or SIGTERM stops within seconds, keeping finished episodes.

    OVERRIDES are dotted key=value settings, e.g. sim.max_steps=100 agent.prompt_level=basic.
    """
    from objnav_mj.bench.api import data_flags
    from objnav_mj.bench.config import build_run_config
    from objnav_mj.bench.executors import EpisodeFailed
    from objnav_mj.bench.runner import run_benchmark

    if split is not None and episodes_file is not None:
        fail("give --split or --episodes, not both")
    flags = _run_flags(
        split, agent, vlm, vlm_base_url, vlm_model, workers, max_episodes, seed, executor, address
    )
    flags.update(data_flags(episodes_file, scenes_root))
    try:
        config = build_run_config(config_file, flags, overrides)
        summary = run_benchmark(config, out, progress=not no_progress)
    except EpisodeFailed as exc:
        fail(f"{exc} (finished episodes are kept; rerun to resume)", code=1)
    except ObjnavError as exc:
        fail(one_line(exc))
    except KeyboardInterrupt as exc:  # Ctrl-C or SIGTERM (objnav_mj.bench.interrupt)
        code = 128 + getattr(exc, "signum", 2)
        fail("interrupted; finished episodes are kept, rerun the same command to resume", code)
    parse = (
        f", VLM parse failures {100 * summary.parse_failure_rate:.1f}% of {summary.vlm_answers}"
        if summary.vlm_answers
        else ""
    )
    click.echo(
        f"{summary.run_dir}: {len(summary.records)}/{summary.total} episodes "
        f"({summary.ran} run now, {summary.skipped} resumed), "
        f"SR {100 * summary.success_rate:.1f}%, SPL {100 * summary.spl:.1f}%{parse}"
        + (" (privileged: its agent reads ground truth)" if config.privileged else "")
    )
    for warning in summary.warnings():
        click.echo(f"warning: {warning}", err=True)
    if summary.all_unreachable:
        raise SystemExit(1)  # nothing was measurable: do not let a script take it for a result


def _episode_set(doc: dict[str, Any]) -> str:
    """What a run was evaluated on: its split, or its episode file when it had one."""
    cfg = doc["config"]
    if cfg.get("episodes_path"):
        return Path(doc.get("data", {}).get("episodes_file") or cfg["episodes_path"]).name
    return str(cfg.get("split"))


@click.command("report")
@click.argument("run_dir", type=click.Path(path_type=Path))
@click.option(
    "--out",
    type=click.Path(path_type=Path),
    default=None,
    callback=output_path,
    help="Default DIR/report.",
)
@click.option("--html", is_flag=True, help="Also write a static HTML report (visualisation).")
@click.option("--timestamp", is_flag=True, help=TIMESTAMP_HELP)
def report(run_dir: Path, out: Path | None, html: bool, timestamp: bool) -> None:
    """Summary tables of one run (Markdown, CSV, LaTeX); prints the Markdown."""
    from objnav_mj.bench.records import read_records
    from objnav_mj.bench.report import run_tables, write_tables
    from objnav_mj.bench.rundir import is_privileged, read_config_document

    try:
        doc = read_config_document(run_dir)
        records = read_records(run_dir)
        tables = run_tables(records)
    except ObjnavError as exc:
        fail(one_line(exc))
    except ValueError as exc:
        fail(f"{run_dir}: {exc}")
    cfg = doc["config"]
    title = (
        f"{cfg.get('name') or Path(run_dir).name} on {_episode_set(doc)} ({len(records)} episodes)"
    ) + (PRIVILEGED_TITLE if is_privileged(doc) else "")
    out_dir = out or Path(run_dir) / "report"
    md = write_tables(tables, out_dir, title)
    click.echo(md.read_text())
    click.echo(f"tables written to {out_dir}/ (summary.md, *.csv, *.tex)", err=True)
    if html:
        from objnav_mj.bench.viz.html import report_html

        path = report_html(Path(run_dir), out_dir, timestamp=timestamp)
        click.echo(f"HTML report: {path}", err=True)


def _load_runs(run_dirs: tuple[Path, ...], labels: str | None) -> list[Any]:
    from objnav_mj.bench.records import read_records
    from objnav_mj.bench.report import RunResult
    from objnav_mj.bench.rundir import is_privileged, read_config_document

    names = [s.strip() for s in labels.split(",")] if labels else []
    if names and len(names) != len(run_dirs):
        fail(f"--labels has {len(names)} names for {len(run_dirs)} run directories")
    runs = []
    scenes: dict[Any, list[str]] = {}
    episode_sets: dict[tuple[Any, Any], list[str]] = {}
    for k, d in enumerate(run_dirs):
        doc = read_config_document(d)
        label = names[k] if names else (doc["config"].get("name") or Path(d).name)
        runs.append(RunResult(label, read_records(d), is_privileged(doc)))
        data = doc.get("data", {})
        key = data.get("episodes_sha256")
        episode_sets.setdefault(key, []).append(f"{label} ({data.get('episodes_file')})")
        scenes.setdefault(data.get("scenes_sha256"), []).append(label)
    if len(episode_sets) > 1:
        sets = "; ".join(
            f"{', '.join(labels)}: sha256 {str(sha)[:12]}" for sha, labels in episode_sets.items()
        )
        click.echo(f"note: the runs used different episode sets ({sets})", err=True)
    elif len(scenes) > 1:
        click.echo("note: the runs used different versions of the scene files", err=True)
    return runs


@click.command("compare")
@click.argument("run_dirs", nargs=-1, required=True, type=click.Path(path_type=Path))
@click.option("--labels", default=None, help="Comma-separated row names (default: run names).")
@click.option(
    "--out",
    type=click.Path(path_type=Path),
    default=None,
    callback=output_path,
    help="Write tables here.",
)
@click.option("--title", default="comparison", help="Heading of the written summary.md.")
@click.option("--html", is_flag=True, help="Also write a static HTML comparison.")
@click.option("--timestamp", is_flag=True, help=TIMESTAMP_HELP)
def compare(
    run_dirs: tuple[Path, ...],
    labels: str | None,
    out: Path | None,
    title: str,
    html: bool,
    timestamp: bool,
) -> None:
    """Runs side by side (SR, SPL in %, N, 95% CI; best in bold), like the paper's Tables 2-3,
    and the first run minus each other on their common episodes (paired bootstrap 95% CI)."""
    from objnav_mj.bench.report import compare_table, paired_table, to_markdown, write_tables

    try:
        runs = _load_runs(run_dirs, labels)
    except ObjnavError as exc:
        fail(one_line(exc))
    tables = {"compare": compare_table(runs)}
    click.echo(to_markdown(tables["compare"], bold=True))
    if len(runs) > 1:
        tables["paired"] = paired_table(runs)
        click.echo(f"\npaired difference, {runs[0].label} minus each run (same episodes):\n")
        click.echo(to_markdown(tables["paired"]))
    ids = [sorted(r["episode_id"] for r in run.records) for run in runs]
    if any(i != ids[0] for i in ids):
        click.echo("note: the runs cover different episodes; N differs or sets differ", err=True)
    if out is not None:
        write_tables(tables, out, title, bold=True)
        if "paired" not in tables:  # one run: an earlier comparison's pairs no longer hold
            for stale in ("paired.csv", "paired.tex"):
                (Path(out) / stale).unlink(missing_ok=True)
        click.echo(f"tables written to {out}/", err=True)
    if html:
        from objnav_mj.bench.viz.html import compare_html

        path = compare_html(
            list(run_dirs), [r.label for r in runs], out or Path("."), timestamp=timestamp
        )
        click.echo(f"HTML comparison: {path}", err=True)


@click.command("ablate")
@click.option("--preset", default="paper", help="Preset name in configs/presets/ or a YAML path.")
@click.option(
    "--out",
    type=click.Path(path_type=Path),
    required=True,
    callback=output_path,
    help="One subdir per run.",
)
@click.option("--only", default=None, help="Comma-separated subset of the preset's runs.")
@_run_options
def ablate(
    preset: str,
    out: Path,
    only: str | None,
    split: str | None,
    vlm: str | None,
    vlm_base_url: str | None,
    vlm_model: str | None,
    workers: int | None,
    max_episodes: int | None,
    seed: int | None,
    executor: str | None,
    address: str | None,
    no_progress: bool,
    overrides: tuple[str, ...],
) -> None:
    """Run every configuration of a preset (resumably) and write the comparison tables."""
    from objnav_mj.bench.ablate import load_preset, run_preset
    from objnav_mj.bench.executors import EpisodeFailed

    flags = _run_flags(
        split, None, vlm, vlm_base_url, vlm_model, workers, max_episodes, seed, executor, address
    )
    try:
        spec = load_preset(preset)
        subset = [s.strip() for s in only.split(",")] if only else None
        md = run_preset(spec, out, flags, overrides, subset, progress=not no_progress)
    except EpisodeFailed as exc:
        fail(f"{exc} (finished episodes are kept; rerun to resume)", code=1)
    except ObjnavError as exc:
        fail(one_line(exc))
    except KeyboardInterrupt:
        fail("interrupted; finished episodes are kept, rerun the same command to resume", 130)
    click.echo(md.read_text())
