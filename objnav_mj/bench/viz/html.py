"""Static HTML pages of a run and of a comparison (no server: open the file in a browser).

The run page holds the runner's summary tables (`objnav_mj.bench.report.run_tables`), bar
charts of SR / SPL per category and per goal room type and the outcome shares per failure mode,
the list of failures with their reasons, and a gallery: one card per episode with a thumbnail of
its trajectory picture linking to the full picture and, where one was made, its video. The
comparison page holds `compare_table`, charts across runs and a per-episode outcome matrix whose
cells link to each run's picture of that episode.

This module gathers what a page shows; the markup is in the jinja2 templates next to it
(`templates/`, shipped as package data), the pictures come from `assets.py`, and every number
and its formatting from `objnav_mj.bench.report`. Pages link to pictures with relative paths, so
a run directory stays browsable when it is moved or copied whole. A page is byte-for-byte the
same for the same inputs unless `timestamp=True` asks for the writing time in its footer. A
small script on the page marks every image with its `naturalWidth` and shows a banner when any
failed to load.

Hooks for `objnav-bench report DIR --html` / `compare ... --html`: `report_html` and
`compare_html`, or `write_run_html` / `write_compare_html` directly.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from datetime import UTC, datetime
from functools import lru_cache
from pathlib import Path
from typing import Any
from urllib.parse import quote

from objnav_mj.bench.viz.assets import THUMB_PX, episode_assets

PAGE_FILE = "index.html"
COMPARE_FILE = "compare.html"

SECTIONS = {
    "per_category": "Per goal category",
    "per_room_type": "Per goal room type",
    "failure_modes": "Failure modes",
    "vlm_cost": "VLM cost",
    "step_timing": "Time per step (wall clock, ms)",
}
"""Headings of the run page's tables after the summary, by report table stem."""


@lru_cache(maxsize=1)
def _templates() -> Any:  # noqa: ANN401 - a jinja2.Environment
    import jinja2

    from objnav_mj.bench.report import UNITS

    env = jinja2.Environment(
        loader=jinja2.PackageLoader("objnav_mj.bench.viz", "templates"),
        autoescape=True,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
    )
    env.globals.update(units=UNITS, thumb_px=THUMB_PX)
    return env


def _render(template: str, out_path: Path, timestamp: bool, **context: Any) -> Path:  # noqa: ANN401
    stamp = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC") if timestamp else None
    text = _templates().get_template(template).render(stamp=stamp, **context)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    out_path.write_text(text, encoding="utf-8")
    return out_path


def _href(target: Path, page_dir: Path) -> str:
    """Relative, URL-quoted link from a page in `page_dir` to `target`."""
    rel = os.path.relpath(Path(target).resolve(), Path(page_dir).resolve())
    return quote(Path(rel).as_posix())


def _maybe_href(target: Path | None, page_dir: Path) -> str | None:
    return None if target is None else _href(target, page_dir)


def _chart_images(charts: Sequence[Path], page_dir: Path) -> list[dict[str, str]]:
    return [{"href": _href(c, page_dir), "alt": c.stem} for c in charts]


def _columns(df: Any, bold_best: bool = False) -> list[Any]:  # noqa: ANN401 - DataFrame
    from objnav_mj.bench.report import display_columns

    return display_columns(df, mark_best=bold_best)


# --- the run page ----------------------------------------------------------------------------


def _config_items(doc: dict[str, Any], run_dir: Path) -> list[tuple[str, Any]]:
    from objnav_mj.bench.rundir import is_privileged
    from objnav_mj.variants import AGENT_VARIANTS

    cfg = doc.get("config", {})
    agent = "oracle" if cfg.get("oracle") else cfg.get("agent", {}).get("variant", "?")
    asks_vlm = agent in AGENT_VARIANTS and AGENT_VARIANTS[agent].uses_vlm
    sw = doc.get("software", {})
    marked = [("privileged", "yes: the agent reads ground truth")] if is_privileged(doc) else []
    return marked + [
        ("run directory", str(run_dir)),
        ("split", cfg.get("split")),
        ("agent", agent),
        ("VLM backend", cfg.get("vlm", {}).get("backend", "?") if asks_vlm else "none"),
        ("prompt level", cfg.get("agent", {}).get("prompt_level") if asks_vlm else "-"),
        ("seed", cfg.get("seed")),
        ("max steps", cfg.get("sim", {}).get("max_steps")),
        ("episodes file", doc.get("data", {}).get("episodes_file")),
        ("created", doc.get("created_utc")),
        ("software", ", ".join(f"{k} {v}" for k, v in sw.items())),
    ]


def _card(rec: dict[str, Any], run_dir: Path, page_dir: Path, draw: bool, video: bool) -> dict:
    assets = episode_assets(run_dir, rec["episode_id"], draw=draw, video=video)
    return {
        "episode_id": rec["episode_id"],
        "object_category": rec.get("object_category"),
        "success": bool(rec.get("success")),
        "failure_mode": rec.get("failure_mode"),
        "spl_pct": 100 * float(rec.get("spl", 0)),
        "num_steps": rec.get("num_steps"),
        "path_length": float(rec.get("path_length", 0)),
        "picture": _maybe_href(assets.picture, page_dir),
        "thumbnail": _maybe_href(assets.thumbnail, page_dir),
        "video": _maybe_href(assets.video, page_dir),
        "problem": assets.problem,
    }


def write_run_html(
    run_dir: Path,
    out_path: Path,
    pictures: bool = True,
    videos: bool = False,
    timestamp: bool = False,
) -> Path:
    """Write the run's HTML page at out_path (charts next to it in <stem>_files/)."""
    from objnav_mj.bench.records import read_records
    from objnav_mj.bench.report import run_tables
    from objnav_mj.bench.rundir import is_privileged, read_config_document
    from objnav_mj.bench.viz.charts import failure_chart, sr_spl_chart

    run_dir, out_path = Path(run_dir), Path(out_path)
    doc = read_config_document(run_dir)
    records = sorted(read_records(run_dir), key=lambda r: r["episode_id"])
    tables = run_tables(records)
    page_dir = out_path.parent
    files = page_dir / f"{out_path.stem}_files"
    n, k = len(records), sum(bool(r["success"]) for r in records)
    charts = [
        sr_spl_chart(tables["per_category"], "category", "SR and SPL per goal category",
                     files / "per_category.png"),
        sr_spl_chart(tables["per_room_type"], "goal_room_type",
                     "SR and SPL per goal room type", files / "per_room_type.png"),
        failure_chart(tables["failure_modes"], n, k, files / "failure_modes.png"),
    ]  # fmt: skip
    cfg = doc.get("config", {})
    overall = tables["overall"].iloc[0]
    return _render(
        "run.html.j2",
        out_path,
        timestamp,
        title=f"{cfg.get('name') or run_dir.name}: {n} episodes of {cfg.get('split')}"
        + (" (privileged)" if is_privileged(doc) else ""),
        sr=float(overall["SR"]),
        spl=float(overall["SPL"]),
        succeeded=k,
        total=n,
        config_items=_config_items(doc, run_dir),
        tables={"overall": _columns(tables["overall"])},
        chart_images=_chart_images(charts, page_dir),
        sections=[(title, _columns(tables[s])) for s, title in SECTIONS.items() if s in tables],
        failures=[r for r in records if not r["success"]],
        cards=[_card(r, run_dir, page_dir, pictures, videos) for r in records],
    )


# --- the comparison page ---------------------------------------------------------------------


def _compare_charts(runs: Sequence[Any], table: Any, files: Path) -> list[Path]:  # noqa: ANN401
    """SR / SPL per run, SR per goal category per run, failure-mode shares per run: the
    figures come from each run's report tables (`run_tables`), not recomputed here."""
    from objnav_mj.bench.report import run_tables
    from objnav_mj.bench.viz.charts import grouped_runs_chart, sr_spl_chart

    charts = []
    if "SR" in table:
        charts.append(sr_spl_chart(table.dropna(subset=["SR"]), "run", "SR and SPL per run",
                                   files / "runs.png"))  # fmt: skip
    per_cat: dict[str, dict[str, float]] = {}
    fail: dict[str, dict[str, float]] = {}
    for run in runs:
        if not run.records:
            continue
        tables = run_tables(run.records)
        cats = tables["per_category"]
        per_cat[run.label] = {
            str(c): float(v) for c, v in zip(cats["category"], cats["SR"], strict=True)
        }
        ft = tables["failure_modes"]
        fail[run.label] = {
            str(m): float(p)
            for m, p, c in zip(ft["failure_mode"], ft["pct_of_episodes"], ft["count"], strict=True)
            if int(c) > 0
        }
    if per_cat:
        charts.append(grouped_runs_chart(per_cat, "SR per goal category", "SR (%)",
                                         files / "sr_per_category.png"))  # fmt: skip
    if any(fail.values()):
        charts.append(grouped_runs_chart(fail, "failure modes", "% of episodes",
                                         files / "failure_modes.png"))  # fmt: skip
    return charts


def _outcome_matrix(
    runs: Sequence[Any], run_dirs: Sequence[Path], page_dir: Path, draw: bool
) -> list[dict[str, Any]]:
    """One row per episode of any run: its goal and, per run, the outcome (None: not run)."""
    by_run = [{r["episode_id"]: r for r in run.records} for run in runs]
    rows = []
    for eid in sorted({e for b in by_run for e in b}):
        cells: list[dict[str, Any] | None] = []
        for d, b in zip(run_dirs, by_run, strict=True):
            rec = b.get(eid)
            if rec is None:
                cells.append(None)
                continue
            picture = episode_assets(d, eid, draw=draw).picture
            cells.append(
                {
                    "success": bool(rec["success"]),
                    "spl_pct": 100 * float(rec["spl"]),
                    "failure_mode": rec.get("failure_mode"),
                    "picture": _maybe_href(picture, page_dir),
                }
            )
        category = next((b[eid]["object_category"] for b in by_run if eid in b), "")
        rows.append({"episode_id": eid, "category": category, "cells": cells})
    return rows


def write_compare_html(
    run_dirs: Sequence[Path],
    out_path: Path,
    labels: Sequence[str] | None = None,
    pictures: bool = True,
    timestamp: bool = False,
) -> Path:
    """Write the comparison page of several runs at out_path (charts in <stem>_files/)."""
    from objnav_mj.bench.records import read_records
    from objnav_mj.bench.report import RunResult, compare_table
    from objnav_mj.bench.rundir import is_privileged, read_config_document

    run_dirs = [Path(d) for d in run_dirs]
    if not run_dirs:
        raise ValueError("write_compare_html needs at least one run directory")
    if labels is not None and len(labels) != len(run_dirs):
        raise ValueError(f"{len(labels)} labels for {len(run_dirs)} run directories")
    out_path = Path(out_path)
    page_dir = out_path.parent
    names = list(labels) if labels else [
        read_config_document(d).get("config", {}).get("name") or d.name for d in run_dirs
    ]  # fmt: skip
    marks = [is_privileged(read_config_document(d)) for d in run_dirs]
    runs = [
        RunResult(name, read_records(d), mark)
        for name, d, mark in zip(names, run_dirs, marks, strict=True)
    ]
    table = compare_table(runs)
    run_rows = []
    for name, d, mark in zip(names, run_dirs, marks, strict=True):
        page = d / "report" / PAGE_FILE
        run_rows.append(
            {
                "name": f"{name} (privileged)" if mark else name,
                "directory": str(d),
                "page": _href(page, page_dir) if page.exists() else None,
            }
        )
    episode_sets = {tuple(sorted(r["episode_id"] for r in run.records)) for run in runs}
    return _render(
        "compare.html.j2",
        out_path,
        timestamp,
        title=f"comparison of {len(runs)} runs",
        runs=run_rows,
        same_episodes=len(episode_sets) == 1,
        summary=_columns(table, bold_best=True),
        chart_images=_chart_images(
            _compare_charts(runs, table, page_dir / f"{out_path.stem}_files"), page_dir
        ),
        matrix=_outcome_matrix(runs, run_dirs, page_dir, pictures),
    )


# --- the hooks bench/commands.py calls -------------------------------------------------------


def report_html(
    run_dir: Path, out_dir: Path, videos: bool = False, timestamp: bool = False
) -> Path:
    """`objnav-bench report DIR --html`: the run page as <out_dir>/index.html."""
    return write_run_html(
        Path(run_dir), Path(out_dir) / PAGE_FILE, videos=videos, timestamp=timestamp
    )


def compare_html(
    run_dirs: Sequence[Path], labels: Sequence[str], out_dir: Path, timestamp: bool = False
) -> Path:
    """`objnav-bench compare ... --html`: the comparison page as <out_dir>/compare.html."""
    return write_compare_html(
        list(run_dirs), Path(out_dir) / COMPARE_FILE, labels=list(labels), timestamp=timestamp
    )
