"""`show episode`: one episode drawn from above, the way the paper's trajectory figures are.

Layers, bottom to top: the house (rooms, walls, furniture; goal instances outlined), the final
value map as a translucent overlay (agent frame -> world frame with the start pose, as an
affine image transform, unexplored cells transparent), the goal instances' view points, the
trajectory as a line coloured by time, collisions, the waypoints / frontiers the agent chose,
the start and the stop. The title gives the outcome and the failure tag.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from objnav_mj.bench.viz.loading import EpisodeView, agent_to_world

TIME_CMAP = "cool"
VALUE_CMAP = "viridis"
VALUE_ALPHA = 0.45
TRAJECTORY_WIDTH = 2.6
VIEW_POINT_COLOUR = "#2ca02c"
WAYPOINT_COLOUR = "#d62728"
GOAL_WAYPOINT_COLOUR = "#8c564b"
START_COLOUR = "#1f77b4"


@dataclass(frozen=True)
class Layers:
    """Which layers to draw (tests switch one off to see where it was)."""

    value: bool = True
    view_points: bool = True
    waypoints: bool = True
    trajectory: bool = True


def title_lines(view: EpisodeView) -> str:
    """Episode id, goal, outcome + failure tag, the metrics, and the tag's reason."""
    r = view.record
    head = f"{view.episode_id}: find {r.get('object_category')}"
    room = r.get("goal_room_type")
    if room and room != "unknown":
        head += f" (nearest in the {str(room).replace('_', ' ')})"
    if r.get("success"):
        verdict = "SUCCESS"
    else:
        verdict = f"FAILURE: {r.get('failure_mode') or 'untagged'}"
    dtg = r.get("distance_to_goal")
    metrics = (
        f"SPL {100 * float(r.get('spl', 0)):.1f}%  steps {r.get('num_steps')}  "
        f"path {float(r.get('path_length', 0)):.1f} m  "
        f"d0 {float(r.get('geodesic_distance') or 0):.1f} m  "
        f"DTG {'-' if dtg is None else f'{float(dtg):.2f} m'}  "
        f"{'STOP called' if r.get('stop_called') else 'no STOP'}"
    )
    lines = [head, f"{verdict}   {metrics}"]
    if r.get("failure_reason"):
        lines += textwrap.wrap(str(r["failure_reason"]), 110)
    return "\n".join(lines)


def value_overlay(ax: Any, view: EpisodeView) -> Any:  # noqa: ANN401 - matplotlib objects
    """The final value map, explored cells only, placed in the world by the start pose."""
    import matplotlib as mpl
    from matplotlib.transforms import Affine2D

    snap = view.snapshot
    if not snap or "value" not in snap:
        return None
    value = np.asarray(snap["value"], dtype=np.float64)
    explored = np.asarray(snap.get("explored", np.ones_like(value)), dtype=bool)
    cpm = float(snap["cells_per_metre"])
    ox, oy = (float(v) for v in np.asarray(snap["origin_xy"]).reshape(2))
    norm = mpl.colors.Normalize(0.0, 1.0)
    rgba = mpl.colormaps[VALUE_CMAP](norm(value))
    rgba[..., 3] = np.where(explored, VALUE_ALPHA, 0.0)
    h, w = value.shape
    to_world = Affine2D().rotate(view.start_heading).translate(*view.start_xy) + ax.transData
    return ax.imshow(
        rgba,
        origin="lower",
        extent=(ox, ox + w / cpm, oy, oy + h / cpm),
        interpolation="nearest",
        transform=to_world,
        zorder=5,
    )


def plot_episode(view: EpisodeView, layers: Layers = Layers(), dpi: int = 100) -> tuple[Any, Any]:
    """(figure, axes) of the episode picture; axes data coordinates are world metres."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    from objnav_mj.bench.viz.house import GOAL_OBJECT_COLOUR, draw_house

    meta = view.metadata
    ep = view.episode
    w = meta.bounds_max[0] - meta.bounds_min[0]
    h = meta.bounds_max[1] - meta.bounds_min[1]
    fig, ax = plt.subplots(
        figsize=(max(5.0, w * 0.7) + 3.4, max(4.5, h * 0.7) + 2.2), dpi=dpi, layout="constrained"
    )
    draw_house(ax, meta, view.scene_xml, goal_ids={g.instance_id for g in ep.goals})
    handles: list[Any] = [Patch(fc=GOAL_OBJECT_COLOUR, ec="black", label="goal instance")]
    if layers.value and value_overlay(ax, view) is not None:
        sm = plt.cm.ScalarMappable(cmap=VALUE_CMAP, norm=plt.Normalize(0, 1))
        cb = fig.colorbar(
            sm, ax=ax, location="bottom", fraction=0.04, pad=0.01, aspect=40, alpha=VALUE_ALPHA
        )
        cb.set_label("final value map (explored cells)")
    if layers.view_points:
        vps = np.concatenate([np.asarray(g.view_points, float)[:, :2] for g in ep.goals])
        ax.scatter(vps[:, 0], vps[:, 1], s=2, c=VIEW_POINT_COLOUR, lw=0, zorder=6)
        handles.append(
            Line2D(
                [],
                [],
                ls="",
                marker=".",
                color=VIEW_POINT_COLOUR,
                label="view points (success if STOP within 0.1 m)",
            )
        )
    pos = view.positions
    n = len(pos)
    if layers.trajectory and n > 1:
        seg = np.stack([pos[:-1], pos[1:]], axis=1)
        lc = LineCollection(
            seg,
            cmap=TIME_CMAP,
            norm=plt.Normalize(0, max(n - 1, 1)),
            lw=TRAJECTORY_WIDTH,
            zorder=8,
            capstyle="round",
        )
        lc.set_array(np.arange(n - 1, dtype=float) + 0.5)
        ax.add_collection(lc)
        cb = fig.colorbar(lc, ax=ax, location="bottom", fraction=0.04, pad=0.01, aspect=40)
        cb.set_label("step")
        handles.append(
            Line2D(
                [],
                [],
                color=plt.get_cmap(TIME_CMAP)(0.5),
                lw=TRAJECTORY_WIDTH,
                label="trajectory (colour = time)",
            )
        )
        hit = [k for k, i in enumerate(view.infos) if i.get("collided")]
        if hit:
            ax.scatter(pos[hit, 0], pos[hit, 1], marker="x", s=22, c="black", lw=1.0, zorder=9)
            handles.append(
                Line2D([], [], ls="", marker="x", color="black", label=f"collision ({len(hit)})")
            )
    if layers.waypoints:
        wps = view.waypoints_world()
        explore = np.array([p for m, p in wps if m != "goal"]).reshape(-1, 2)
        goal = np.array([p for m, p in wps if m == "goal"]).reshape(-1, 2)
        if len(explore):
            ax.scatter(
                explore[:, 0],
                explore[:, 1],
                marker="D",
                s=26,
                fc="none",
                ec=WAYPOINT_COLOUR,
                lw=1.4,
                zorder=10,
            )
            handles.append(
                Line2D(
                    [],
                    [],
                    ls="",
                    marker="D",
                    mfc="none",
                    color=WAYPOINT_COLOUR,
                    label=f"chosen frontier ({len(explore)})",
                )
            )
        if len(goal):
            ax.scatter(
                goal[:, 0],
                goal[:, 1],
                marker="P",
                s=60,
                c=GOAL_WAYPOINT_COLOUR,
                ec="white",
                lw=0.6,
                zorder=10,
            )
            handles.append(
                Line2D([], [], ls="", marker="P", color=GOAL_WAYPOINT_COLOUR, label="goal estimate")
            )
    sx, sy = view.start_xy
    ax.scatter([sx], [sy], marker="o", s=90, c=START_COLOUR, ec="white", lw=1.2, zorder=11)
    ax.annotate(
        "",
        xy=(sx + 0.5 * np.cos(view.start_heading), sy + 0.5 * np.sin(view.start_heading)),
        xytext=(sx, sy),
        arrowprops={"arrowstyle": "->", "color": START_COLOUR, "lw": 1.6},
        zorder=11,
    )
    handles.append(
        Line2D([], [], ls="", marker="o", color=START_COLOUR, label="start (arrow: heading)")
    )
    ex, ey = pos[-1]
    ok = bool(view.record.get("success"))
    stop_label = "stopped here" if view.record.get("stop_called") else "time ran out here"
    ax.scatter(
        [ex],
        [ey],
        marker="*" if ok else "X",
        s=180,
        c="#2ca02c" if ok else "#d62728",
        ec="black",
        lw=0.8,
        zorder=12,
    )
    handles.append(
        Line2D(
            [],
            [],
            ls="",
            marker="*" if ok else "X",
            ms=11,
            color="#2ca02c" if ok else "#d62728",
            mec="black",
            label=stop_label,
        )
    )
    ax.legend(
        handles=handles,
        loc="upper left",
        bbox_to_anchor=(1.02, 1.0),
        fontsize=8,
        frameon=True,
        borderaxespad=0.0,
    )
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title_lines(view), fontsize=9, loc="left")
    return fig, ax


def draw_episode(
    view: EpisodeView,
    out_png: Path,
    layers: Layers = Layers(),
    dpi: int = 100,
    thumb_png: Path | None = None,
    thumb_px: int = 360,
) -> Path:
    """Write the episode picture as a PNG (and, if asked, a thumbnail of just the house axes,
    `thumb_px` wide); return the picture's path."""
    import matplotlib.pyplot as plt

    fig, ax = plot_episode(view, layers, dpi)
    out_png = Path(out_png)
    out_png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_png, dpi=dpi)
    if thumb_png is not None:
        box = ax.get_window_extent(fig.canvas.get_renderer())
        box = box.transformed(fig.dpi_scale_trans.inverted())
        Path(thumb_png).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(thumb_png, dpi=thumb_px / max(box.width, 1e-3), bbox_inches=box)
    plt.close(fig)
    return out_png


def world_of_gps(view: EpisodeView) -> np.ndarray:
    """The agent's recorded gps per step, placed in the world (should equal the positions)."""
    gps = np.array([s["gps"] for s in view.agent_steps], dtype=np.float64).reshape(-1, 2)
    return agent_to_world(gps, view.start_xy, view.start_heading)
