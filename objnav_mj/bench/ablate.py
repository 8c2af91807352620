"""`objnav-bench ablate`: a preset of run configurations, each run into its own subdirectory.

A preset (configs/presets/<name>.yaml) names the runs (each a RunConfig YAML in configs/) and
the comparison tables to build from them, as the paper's Tables 2 and 3. Every run is an
ordinary resumable `run`, so rerunning an interrupted ablation only finishes what is missing.
All configurations are resolved and checked before the first episode starts.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from objnav_mj.bench.config import (
    ConfigError,
    RunConfig,
    build_run_config,
    load_yaml_mapping,
)
from objnav_mj.errors import format_validation_error


class PresetTable(BaseModel):
    """One comparison table: run name -> row label, in order."""

    model_config = ConfigDict(extra="forbid")

    caption: str = ""
    rows: dict[str, str]


class PresetPlot(BaseModel):
    """One PNG: SPL of the `curve` runs against the value of config key `x` in each, the
    `lines` runs as horizontal lines (labels: the table rows' when they have one)."""

    model_config = ConfigDict(extra="forbid")

    file: str
    title: str = ""
    x: str
    x_label: str = ""
    curve: list[str]
    curve_label: str = "SPL"
    lines: list[str] = Field(default_factory=list)


class Preset(BaseModel):
    """Runs (name -> config file, relative to configs/ or the preset's folder), per-run
    key=value overrides (between the command's flags and its own overrides), tables, plots."""

    model_config = ConfigDict(extra="forbid")

    description: str = ""
    runs: dict[str, str]
    overrides: dict[str, list[str]] = Field(default_factory=dict)
    tables: dict[str, PresetTable] = Field(default_factory=dict)
    plots: list[PresetPlot] = Field(default_factory=list)
    source: Path | None = None


def _config_path(name: str, preset_file: Path) -> Path:
    from objnav_mj.paths import configs_dir

    for base in (preset_file.parent, preset_file.parent.parent, configs_dir()):
        cand = base / name
        if cand.exists():
            return cand
    raise ConfigError(f"{preset_file}: run config {name!r} not found next to it or in configs/")


def load_preset(name_or_path: str) -> Preset:
    """A preset by name (configs/presets/<name>.yaml) or path, with every reference checked."""
    from objnav_mj.paths import configs_dir

    path = Path(name_or_path)
    if not path.suffix:
        path = configs_dir() / "presets" / f"{name_or_path}.yaml"
        if not path.exists():
            known = sorted(p.stem for p in (configs_dir() / "presets").glob("*.yaml"))
            raise ConfigError(f"unknown preset {name_or_path!r} (known: {', '.join(known)})")
    raw = load_yaml_mapping(path)
    try:
        preset = Preset.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(format_validation_error(exc, f"{path}: ", "config key")) from None
    uses = [(f"table {t!r}", run) for t, table in preset.tables.items() for run in table.rows]
    uses += [("overrides", run) for run in preset.overrides]
    uses += [(f"plot {p.file!r}", run) for p in preset.plots for run in [*p.curve, *p.lines]]
    for where, run in uses:
        if run not in preset.runs:
            raise ConfigError(f"{path}: {where} uses unknown run {run!r}")
    preset.source = path
    return preset


def resolve_runs(
    preset: Preset,
    flags: dict[str, Any],
    overrides: Sequence[str],
    only: Sequence[str] | None = None,
) -> dict[str, RunConfig]:
    """Run name -> resolved RunConfig (config file < flags < overrides), name set."""
    assert preset.source is not None
    names = list(preset.runs)
    if only:
        unknown = [n for n in only if n not in preset.runs]
        if unknown:
            raise ConfigError(f"--only: unknown run {unknown[0]!r} (preset has {', '.join(names)})")
        names = [n for n in names if n in only]
    out: dict[str, RunConfig] = {}
    for name in names:
        file = _config_path(preset.runs[name], preset.source)
        cfg = build_run_config(file, flags, [*preset.overrides.get(name, []), *overrides])
        out[name] = cfg.model_copy(update={"name": name})
    return out


def run_preset(
    preset: Preset,
    out_dir: Path,
    flags: dict[str, Any],
    overrides: Sequence[str] = (),
    only: Sequence[str] | None = None,
    progress: bool = True,
) -> Path:
    """Run (or resume) every configuration, then write the preset's tables; returns summary.md."""
    from objnav_mj.bench.episode import resolve_data_paths
    from objnav_mj.bench.records import read_records
    from objnav_mj.bench.report import RunResult, compare_table, write_tables
    from objnav_mj.bench.rundir import (
        CONFIG_FILE,
        RunDirError,
        check_compatible,
        scene_generator_version,
        scenes_sha256,
        sha256_file,
    )
    from objnav_mj.bench.runner import load_split_episodes, preflight, run_benchmark

    configs = resolve_runs(preset, flags, overrides, only)
    digests: dict[str, tuple[str, str]] = {}
    for name, cfg in configs.items():  # everything checked before any episode runs
        episodes = preflight(cfg)
        episodes_file, scenes_root = resolve_data_paths(cfg)
        scene_ids = [e.scene_id for e in episodes]
        scenes = scenes_sha256(scenes_root, scene_ids)
        digests[name] = (sha256_file(episodes_file), scenes)
        sub = Path(out_dir) / name
        if (sub / CONFIG_FILE).exists():
            generator = scene_generator_version(episodes_file, scenes_root, scene_ids)
            check_compatible(sub, cfg, episodes_file, scenes, generator)
    for name, cfg in configs.items():
        episodes_file, scenes_root = resolve_data_paths(cfg)
        scene_ids = [e.scene_id for e in load_split_episodes(cfg)]
        if (sha256_file(episodes_file), scenes_sha256(scenes_root, scene_ids)) != digests[name]:
            raise RunDirError(
                f"{episodes_file} or its scenes changed during the ablation (before run "
                f"{name!r}); the finished runs used the old version"
            )
        run_benchmark(cfg, Path(out_dir) / name, progress=progress)
    results = {
        name: RunResult(name, read_records(Path(out_dir) / name), cfg.privileged)
        for name, cfg in configs.items()
    }
    tables = {}
    for table_name, table in preset.tables.items():
        rows = [
            RunResult(label, results[run].records, results[run].privileged)
            for run, label in table.rows.items()
            if run in results
        ]
        if rows:
            tables[table_name] = compare_table(rows)
    if not tables:
        tables["runs"] = compare_table(list(results.values()))
    md = write_tables(tables, Path(out_dir), f"ablation preset {preset.source.stem}", bold=True)
    for plot in preset.plots:
        write_plot(plot, preset, configs, results, Path(out_dir))
    return md


def config_value(config: RunConfig, dotted: str) -> Any:  # noqa: ANN401 - any config value
    """The value of a dotted key (e.g. vlm.oracle_noise) in a resolved configuration."""
    node: Any = config.model_dump()
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            raise ConfigError(f"plot key {dotted!r}: no field {part!r} in the run configuration")
        node = node[part]
    return node


def write_plot(
    plot: PresetPlot,
    preset: Preset,
    configs: dict[str, RunConfig],
    results: dict[str, Any],
    out_dir: Path,
) -> Path | None:
    """Draw one preset plot from the runs that ran (None when no curve run did)."""
    import pandas as pd

    from objnav_mj.bench.report import compare_table
    from objnav_mj.bench.viz.charts import quality_curve_chart

    labels = {run: label for t in preset.tables.values() for run, label in t.rows.items()}
    curve = [r for r in plot.curve if r in results and results[r].records]
    if not curve:
        return None
    table = compare_table([results[r] for r in curve])  # rows may be reordered: by "run"
    table["x"] = [float(config_value(configs[r], plot.x)) for r in table["run"]]
    lines = [r for r in plot.lines if r in results and results[r].records]
    spl = {}
    if lines:
        line_table = compare_table([results[r] for r in lines])
        spl = dict(zip(line_table["run"], line_table["SPL"], strict=True))
    line_df = pd.DataFrame(
        {"label": [labels.get(r, r) for r in lines], "SPL": [spl[r] for r in lines]}
    )
    return quality_curve_chart(
        table.sort_values("x"),
        line_df,
        plot.curve_label,
        plot.x_label or plot.x,
        plot.title or f"SPL against {plot.x}",
        out_dir / plot.file,
    )
