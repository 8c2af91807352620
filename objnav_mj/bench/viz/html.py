"""Static HTML pages of a run and of a comparison (no server: open the file in a browser).

The run page holds the runner's summary tables (`objnav_mj.bench.report.run_tables`), bar
charts of SR / SPL per category and per goal room type and the outcome shares per failure mode,
the list of failures with their reasons, and a gallery: one card per episode with a thumbnail of
its trajectory picture linking to the full picture and, where one was made, its video. The
comparison page holds `compare_table`, charts across runs and a per-episode outcome matrix whose
cells link to each run's picture of that episode.

Episode pictures and videos live in the run directory (`DIR/viz/<episode_id>.png|.mp4`, where
`objnav-bench show episode` / `video` put them by default); pages link to them with relative
paths, so a run directory stays browsable when it is moved or copied whole. A picture is drawn
when missing or older than its step file. A small script on the page marks every image with its
`naturalWidth` and shows a banner when any failed to load.

Hooks for `objnav-bench report DIR --html` / `compare ... --html`: `report_html` and
`compare_html` (the signatures bench/commands.py calls), or `write_run_html` /
`write_compare_html` directly.
"""

from __future__ import annotations

import html
import logging
import os
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any
from urllib.parse import quote

from objnav_mj.bench.viz.loading import viz_dir

log = logging.getLogger(__name__)

THUMB_PX = 360
PAGE_FILE = "index.html"
COMPARE_FILE = "compare.html"

CSS = (
    """
body{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;margin:24px;color:#222;
max-width:1500px}
h1{font-size:1.5em;margin-bottom:.2em} h2{margin-top:1.6em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:.6em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:3px 8px;text-align:right} th{background:#f3f3f3}
td.l,th.l{text-align:left} .meta{color:#555;font-size:.9em}
.charts img{max-width:100%;margin:6px 12px 6px 0;vertical-align:top}
.gallery{display:flex;flex-wrap:wrap;gap:12px}
.card{border:1px solid #ccc;border-radius:6px;padding:6px;width:"""
    + str(THUMB_PX)
    + """px;
font-size:.85em;background:#fff}
.card img{width:100%;height:auto;display:block}
.ok{color:#1b7a35;font-weight:bold} .bad{color:#b3261e;font-weight:bold}
.warn{background:#fff3cd;border:1px solid #e0c36a;padding:8px;display:none}
img.broken{outline:3px solid red}
td.ok,td.bad{text-align:center} td.ok a,td.bad a{color:inherit}
"""
)

SELF_CHECK_JS = """
window.addEventListener('load', function () {
  var imgs = document.querySelectorAll('img'), broken = 0;
  imgs.forEach(function (img) {
    img.setAttribute('data-natural-width', String(img.naturalWidth));
    if (!img.complete || img.naturalWidth === 0) { broken += 1; img.classList.add('broken'); }
  });
  document.body.setAttribute('data-images-total', String(imgs.length));
  document.body.setAttribute('data-images-broken', String(broken));
  if (broken > 0) {
    var w = document.getElementById('missing');
    w.textContent = broken + ' of ' + imgs.length +
      ' pictures failed to load (was the run directory moved in parts?)';
    w.style.display = 'block';
  }
});
"""


# --- small helpers -------------------------------------------------------------------------


def _esc(value: object) -> str:
    return html.escape(str(value), quote=True)


def _href(target: Path, page_dir: Path) -> str:
    """Relative, URL-quoted link from a page in `page_dir` to `target`."""
    rel = os.path.relpath(Path(target).resolve(), Path(page_dir).resolve())
    return quote(Path(rel).as_posix())


def _fmt(value: Any, digits: int) -> str:  # noqa: ANN401
    import numpy as np

    if value is None:
        return "-"
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if isinstance(value, float | np.floating):
        return "-" if not np.isfinite(value) else f"{value:.{digits}f}"
    return str(value)


UNITS = {"SR": "SR (%)", "SPL": "SPL (%)", "SoftSPL": "SoftSPL (%)"}


def table_html(df: Any, bold_best: bool = False) -> str:  # noqa: ANN401 - DataFrame
    """A report table as HTML: X_lo / X_hi merged into 'X 95% CI', best SR/SPL bold if asked."""
    import numpy as np
    import pandas as pd

    cols = [c for c in df.columns if not (c.endswith("_lo") or c.endswith("_hi"))]
    best: dict[str, float] = {}
    if bold_best and len(df) > 1:
        for c in ("SR", "SPL"):
            if c in df:
                best[c] = float(pd.to_numeric(df[c], errors="coerce").max())
    head, kinds = [], []
    for c in cols:
        text = isinstance(df[c].iloc[0], str) if len(df) else False
        kinds.append("l" if text else "")
        head.append(f'<th class="{kinds[-1]}">{_esc(UNITS.get(c, c))}</th>')
        if f"{c}_lo" in df:
            head.append(f"<th>{_esc(c)} 95% CI</th>")
            kinds.append("")
    rows = []
    for r in df.to_dict("records"):  # keeps each column's type (iterrows upcasts ints)
        cells = []
        for c in cols:
            digits = 3 if (c.endswith("_s") or "per_" in c or c.endswith("_rate")) else 1
            text = _esc(_fmt(r[c], digits))
            if c in best and np.isclose(float(r[c]), best[c]):
                text = f"<b>{text}</b>"
            cls = "l" if isinstance(r[c], str) else ""
            cells.append(f'<td class="{cls}">{text}</td>')
            if f"{c}_lo" in df:
                cells.append(f"<td>{_fmt(r[c + '_lo'], 1)}-{_fmt(r[c + '_hi'], 1)}</td>")
        rows.append("<tr>" + "".join(cells) + "</tr>")
    return "<table><tr>" + "".join(head) + "</tr>" + "".join(rows) + "</table>"


def _page(title: str, body: str) -> str:
    stamp = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC")
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{_esc(title)}</title><style>{CSS}</style></head><body>"
        f'<div id="missing" class="warn"></div>{body}'
        f'<p class="meta">written by objnav-bench at {stamp}</p>'
        f"<script>{SELF_CHECK_JS}</script></body></html>\n"
    )


# --- episode pictures ----------------------------------------------------------------------


@dataclass
class EpisodeAssets:
    """Files of one episode for the gallery (None where there is none)."""

    picture: Path | None
    thumbnail: Path | None
    video: Path | None
    problem: str | None = None


def _stale(out: Path, source: Path) -> bool:
    return not out.exists() or (source.exists() and out.stat().st_mtime < source.stat().st_mtime)


def episode_assets(
    run_dir: Path, episode_id: str, draw: bool = True, video: bool = False
) -> EpisodeAssets:
    """The episode's picture + thumbnail (drawn when missing or stale) and video (if any)."""
    from objnav_mj.bench.records import step_file_path
    from objnav_mj.bench.viz.loading import VizError
    from objnav_mj.scenes.metadata import SceneFileError

    out = viz_dir(run_dir)
    png, mp4 = out / f"{episode_id}.png", out / f"{episode_id}.mp4"
    thumb = out / "thumbs" / f"{episode_id}.png"
    source = step_file_path(run_dir, episode_id)
    problem = None
    picture_stale = _stale(png, source) or _stale(thumb, png)
    if draw and (picture_stale or (video and _stale(mp4, source))):
        try:
            from objnav_mj.bench.viz.loading import load_episode_view

            view = load_episode_view(run_dir, episode_id)
            if picture_stale:
                from objnav_mj.bench.viz.trajectory import draw_episode

                draw_episode(view, png, thumb_png=thumb, thumb_px=THUMB_PX)
            if video and _stale(mp4, source):
                from objnav_mj.bench.viz.video import write_video

                write_video(view, mp4)
        except (VizError, SceneFileError, OSError) as exc:
            problem = str(exc).splitlines()[0]
            log.warning("%s: no picture for %s: %s", run_dir, episode_id, problem)
    if png.exists() and _stale(thumb, png):  # not drawn here (draw=False): shrink the picture
        from PIL import Image

        thumb.parent.mkdir(parents=True, exist_ok=True)
        with Image.open(png) as im:
            im = im.convert("RGB")
            im.thumbnail((THUMB_PX, THUMB_PX * 2))
            im.save(thumb)
    return EpisodeAssets(
        png if png.exists() else None,
        thumb if thumb.exists() else None,
        mp4 if mp4.exists() else None,
        problem,
    )


def _card(rec: dict[str, Any], assets: EpisodeAssets, page_dir: Path) -> str:
    eid = rec["episode_id"]
    ok = bool(rec.get("success"))
    verdict = (
        '<span class="ok">success</span>'
        if ok
        else f'<span class="bad">{_esc(rec.get("failure_mode") or "failure")}</span>'
    )
    parts = [f'<div class="card" id="ep-{_esc(eid)}">']
    if assets.thumbnail is not None and assets.picture is not None:
        parts.append(
            f'<a href="{_href(assets.picture, page_dir)}"><img src="'
            f'{_href(assets.thumbnail, page_dir)}" alt="trajectory of {_esc(eid)}"></a>'
        )
    else:
        parts.append(f"<p>no picture{': ' + _esc(assets.problem) if assets.problem else ''}</p>")
    parts.append(
        f"<b>{_esc(eid)}</b>: {_esc(rec.get('object_category'))} &mdash; {verdict}<br>"
        f"SPL {100 * float(rec.get('spl', 0)):.1f}% &middot; {rec.get('num_steps')} steps "
        f"&middot; {float(rec.get('path_length', 0)):.1f} m"
    )
    links = []
    if assets.picture is not None:
        links.append(f'<a href="{_href(assets.picture, page_dir)}">picture</a>')
    if assets.video is not None:
        links.append(f'<a href="{_href(assets.video, page_dir)}">video</a>')
    else:
        links.append(f'<span class="meta">video: objnav-bench video DIR {_esc(eid)}</span>')
    parts.append("<br>" + " &middot; ".join(links) + "</div>")
    return "".join(parts)


# --- the run page ----------------------------------------------------------------------------


def _config_summary(doc: dict[str, Any], run_dir: Path) -> str:
    cfg = doc.get("config", {})
    agent = "oracle" if cfg.get("oracle") else cfg.get("agent", {}).get("variant", "?")
    vlm = cfg.get("vlm", {}).get("backend", "?") if agent == "full" else "none"
    sim = cfg.get("sim", {})
    sw = doc.get("software", {})
    items = [
        ("run directory", str(run_dir)),
        ("split", cfg.get("split")),
        ("agent", agent),
        ("VLM backend", vlm),
        ("prompt level", cfg.get("agent", {}).get("prompt_level") if agent == "full" else "-"),
        ("seed", cfg.get("seed")),
        ("max steps", sim.get("max_steps")),
        ("episodes file", doc.get("data", {}).get("episodes_file")),
        ("created", doc.get("created_utc")),
        ("software", ", ".join(f"{k} {v}" for k, v in sw.items())),
    ]
    rows = "".join(f'<tr><th class="l">{_esc(k)}</th><td class="l">{_esc(v)}</td></tr>'
                   for k, v in items)  # fmt: skip
    return f"<table>{rows}</table>"


def write_run_html(
    run_dir: Path,
    out_path: Path,
    pictures: bool = True,
    videos: bool = False,
) -> Path:
    """Write the run's HTML page at out_path (charts next to it in <stem>_files/)."""
    from objnav_mj.bench.records import read_records
    from objnav_mj.bench.report import run_tables
    from objnav_mj.bench.rundir import read_config_document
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
    name = doc.get("config", {}).get("name") or run_dir.name
    title = f"{name}: {n} episodes of {doc.get('config', {}).get('split')}"
    overall = tables["overall"].iloc[0]
    body = [
        f"<h1>{_esc(title)}</h1>",
        f"<p>SR <b>{overall['SR']:.1f}%</b> &middot; SPL <b>{overall['SPL']:.1f}%</b> "
        f"&middot; {k} of {n} episodes succeeded</p>",
        '<p><a href="#gallery">episode gallery</a> &middot; <a href="#failures">failures</a></p>',
        "<h2>Configuration</h2>",
        _config_summary(doc, run_dir),
        "<h2>Summary</h2>",
        table_html(tables["overall"]),
        '<div class="charts">'
        + "".join(f'<img src="{_href(c, page_dir)}" alt="{_esc(c.stem)}">' for c in charts)
        + "</div>",
        "<h2>Per goal category</h2>",
        table_html(tables["per_category"]),
        "<h2>Per goal room type</h2>",
        table_html(tables["per_room_type"]),
        "<h2>Failure modes</h2>",
        table_html(tables["failure_modes"]),
        "<h2>VLM cost</h2>",
        table_html(tables["vlm_cost"]),
    ]
    failed = [r for r in records if not r["success"]]
    body.append('<h2 id="failures">Failures</h2>')
    if failed:
        rows = "".join(
            f'<tr><td class="l"><a href="#ep-{_esc(r["episode_id"])}">{_esc(r["episode_id"])}'
            f'</a></td><td class="l">{_esc(r.get("object_category"))}</td>'
            f'<td class="l">{_esc(r.get("failure_mode") or "untagged")}</td>'
            f'<td class="l">{_esc(r.get("failure_reason") or "")}</td></tr>'
            for r in failed
        )
        body.append(
            '<table><tr><th class="l">episode</th><th class="l">goal</th>'
            f'<th class="l">failure mode</th><th class="l">reason</th></tr>{rows}</table>'
        )
    else:
        body.append("<p>none</p>")
    body.append('<h2 id="gallery">Episodes</h2><div class="gallery">')
    for r in records:
        assets = episode_assets(run_dir, r["episode_id"], draw=pictures, video=videos)
        body.append(_card(r, assets, page_dir))
    body.append("</div>")
    out_path.parent.mkdir(parents=True, exist_ok=True)
    out_path.write_text(_page(title, "\n".join(body)), encoding="utf-8")
    return out_path


# --- the comparison page ---------------------------------------------------------------------


def _run_label(run_dir: Path, doc: dict[str, Any]) -> str:
    return doc.get("config", {}).get("name") or Path(run_dir).name


def write_compare_html(
    run_dirs: Sequence[Path],
    out_path: Path,
    labels: Sequence[str] | None = None,
    pictures: bool = True,
) -> Path:
    """Write the comparison page of several runs at out_path (charts in <stem>_files/)."""
    from objnav_mj.bench.records import read_records
    from objnav_mj.bench.report import RunResult, compare_table, failure_table, records_frame
    from objnav_mj.bench.rundir import read_config_document
    from objnav_mj.bench.viz.charts import grouped_runs_chart, sr_spl_chart

    run_dirs = [Path(d) for d in run_dirs]
    if not run_dirs:
        raise ValueError("write_compare_html needs at least one run directory")
    if labels is not None and len(labels) != len(run_dirs):
        raise ValueError(f"{len(labels)} labels for {len(run_dirs)} run directories")
    out_path = Path(out_path)
    page_dir = out_path.parent
    files = page_dir / f"{out_path.stem}_files"
    docs = [read_config_document(d) for d in run_dirs]
    names = (
        list(labels)
        if labels
        else [_run_label(d, doc) for d, doc in zip(run_dirs, docs, strict=True)]
    )
    runs = [RunResult(name, read_records(d)) for name, d in zip(names, run_dirs, strict=True)]
    table = compare_table(runs)
    charts = []
    if "SR" in table:
        charts.append(sr_spl_chart(table.dropna(subset=["SR"]), "run", "SR and SPL per run",
                                   files / "runs.png"))  # fmt: skip
    per_cat: dict[str, dict[str, float]] = {}
    fail: dict[str, dict[str, float]] = {}
    for run in runs:
        df = records_frame(run.records)
        if df.empty:
            continue
        per_cat[run.label] = {
            str(c): 100.0 * float(sub["success"].mean()) for c, sub in df.groupby("object_category")
        }
        ft = failure_table(df)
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
    ids = sorted({r["episode_id"] for run in runs for r in run.records})
    by_run = [{r["episode_id"]: r for r in run.records} for run in runs]
    head = "".join(f"<th>{_esc(n)}</th>" for n in names)
    rows = []
    for eid in ids:
        cat = next((b[eid]["object_category"] for b in by_run if eid in b), "")
        cells = []
        for d, b in zip(run_dirs, by_run, strict=True):
            rec = b.get(eid)
            if rec is None:
                cells.append("<td>-</td>")
                continue
            ok = bool(rec["success"])
            text = (
                f"&#10003; {100 * float(rec['spl']):.0f}"
                if ok
                else _esc(rec.get("failure_mode") or "failure")
            )
            assets = episode_assets(d, eid, draw=pictures)
            if assets.picture is not None:
                text = f'<a href="{_href(assets.picture, page_dir)}">{text}</a>'
            cells.append(f'<td class="{"ok" if ok else "bad"}">{text}</td>')
        rows.append(f'<tr><td class="l">{_esc(eid)}</td><td class="l">{_esc(cat)}</td>'
                    + "".join(cells) + "</tr>")  # fmt: skip
    run_rows = []
    for name, d in zip(names, run_dirs, strict=True):
        page = d / "report" / PAGE_FILE
        link = f' &middot; <a href="{_href(page, page_dir)}">run page</a>' if page.exists() else ""
        run_rows.append(f"<li><b>{_esc(name)}</b>: {_esc(d)}{link}</li>")
    same = len({tuple(sorted(b)) for b in by_run}) == 1
    title = f"comparison of {len(runs)} runs"
    body = [
        f"<h1>{_esc(title)}</h1>",
        "<ul>" + "".join(run_rows) + "</ul>",
        "" if same else '<p class="bad">the runs cover different episodes: N differs</p>',
        "<h2>Summary</h2>",
        table_html(table, bold_best=True),
        '<div class="charts">'
        + "".join(f'<img src="{_href(c, page_dir)}" alt="{_esc(c.stem)}">' for c in charts)
        + "</div>",
        "<h2>Per episode</h2>",
        "<p class=\"meta\">&#10003; = success (SPL in %), otherwise the failure mode; "
        "cells link to that run's picture of the episode.</p>",
        f'<table><tr><th class="l">episode</th><th class="l">goal</th>{head}</tr>'
        + "".join(rows) + "</table>",
    ]  # fmt: skip
    out_path.parent.mkdir(parents=True, exist_ok=True)
    out_path.write_text(_page(title, "\n".join(body)), encoding="utf-8")
    return out_path


# --- the hooks bench/commands.py calls -------------------------------------------------------


def report_html(run_dir: Path, out_dir: Path, videos: bool = False) -> Path:
    """`objnav-bench report DIR --html`: the run page as <out_dir>/index.html."""
    return write_run_html(Path(run_dir), Path(out_dir) / PAGE_FILE, videos=videos)


def compare_html(run_dirs: Sequence[Path], labels: Sequence[str], out_dir: Path) -> Path:
    """`objnav-bench compare ... --html`: the comparison page as <out_dir>/compare.html."""
    return write_compare_html(list(run_dirs), Path(out_dir) / COMPARE_FILE, labels=list(labels))
