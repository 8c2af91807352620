"""Split statistics: the house and episode figures of issue "Benchmark v2" for one split.

Houses: navigable floor area (every storey's navigable cells, a stair's cells once), rooms,
storeys and object instances per house. Episodes: the d0 distribution (geodesic metres to the
nearest goal view point), the share of starts under 3 m, with a goal instance visible over a
full turn (checks.py's rays), with a goal instance in the start room, single-instance
episodes, geodesic / euclidean >= 1.2, the cross-storey share (every goal on another storey)
in multi-storey houses, and the category counts. Layout (scenes/layout_stats.py): plan families,
rooms reached only through another room, houses with a loop in the room graph, storeys,
outline shapes and the rooms between the entrance and the farthest room.
"""

from __future__ import annotations

from collections import Counter
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from objnav_mj.episodes.checks import goal_visible_from_start, start_room_has_goal
from objnav_mj.episodes.sampling_v2 import SamplingConfigV2
from objnav_mj.episodes.schema import Episode
from objnav_mj.scenes.layout_stats import house_layout, layout_summary
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.world import World


def house_figures(world: World) -> dict[str, float]:
    """Area (m^2), rooms, storeys and objects of one house."""
    cells = sum(int(g.navigable.sum()) for g in world.grids)
    if world.storeys is not None:  # a stair's cells are in both storeys' grids: count once
        cells -= sum(int(shared.sum()) for shared in world.storeys.shared.values())
    area = cells * world.grid.cell_size**2
    return {
        "area_m2": area,
        "rooms": float(len(world.scene.metadata.rooms)),
        "storeys": float(world.num_storeys),
        "objects": float(len(world.scene.instance_category)),
    }


def episode_figures(world: World, episode: Episode) -> dict[str, float]:
    """The difficulty facts of one episode."""
    ids = [g.instance_id for g in episode.goals]
    x, y, z = episode.start_position
    start_storey = world.storey_of(z)
    goal_storeys = {world.instance_storey(i) for i in ids}
    info = episode.info
    return {
        "d0": float(info.get("geodesic_distance", np.nan)),
        "ratio": float(info.get("geodesic_to_euclidean_ratio", np.nan)),
        "visible": float(goal_visible_from_start(world, (x, y, z), ids)),
        "start_room": float(start_room_has_goal(world, (x, y), start_storey, ids)),
        "single": float(len(ids) == 1),
        "cross": float(start_storey not in goal_storeys),
        "multi_storey": float(world.num_storeys > 1),
    }


def _dist(values: list[float]) -> dict[str, float]:
    v = np.asarray(values, dtype=np.float64)
    if v.size == 0:
        return {}
    return {
        "mean": float(v.mean()),
        "p10": float(np.percentile(v, 10)),
        "median": float(np.median(v)),
        "p90": float(np.percentile(v, 90)),
        "min": float(v.min()),
        "max": float(v.max()),
    }


def split_statistics(
    episodes: list[Episode], scenes_root: Path, config: SimConfig | None = None
) -> dict[str, Any]:
    """Every figure of one split (houses: those its episodes use)."""
    from objnav_mj.episodes.splits import resolve_scene_path

    config = config or SimConfig()
    by_scene: dict[str, list[Episode]] = {}
    for ep in episodes:
        by_scene.setdefault(ep.scene_id, []).append(ep)
    houses, eps, layouts = [], [], []
    for scene_id in sorted(by_scene):
        world = World(resolve_scene_path(scenes_root, scene_id), config)
        houses.append(house_figures(world))
        layouts.append(house_layout(world.scene.metadata))
        eps += [episode_figures(world, ep) for ep in by_scene[scene_id]]
    n = len(eps)
    d0 = [e["d0"] for e in eps]
    multi = [e for e in eps if e["multi_storey"]]
    per_house = Counter(ep.scene_id for ep in episodes)
    return {
        "houses": len(houses),
        "episodes": n,
        "episodes_per_house_max": max(per_house.values(), default=0),
        "area_m2": _dist([h["area_m2"] for h in houses]),
        "rooms": _dist([h["rooms"] for h in houses]),
        "objects": _dist([h["objects"] for h in houses]),
        "multi_storey_houses": sum(h["storeys"] > 1 for h in houses),
        "d0": _dist(d0),
        "share_d0_under_3m": float(np.mean([d < 3.0 for d in d0])) if n else 0.0,
        "share_goal_visible_from_start": float(np.mean([e["visible"] for e in eps])) if n else 0.0,
        "share_goal_in_start_room": float(np.mean([e["start_room"] for e in eps])) if n else 0.0,
        "share_single_instance": float(np.mean([e["single"] for e in eps])) if n else 0.0,
        "share_ratio_ge_1_2": float(np.mean([e["ratio"] >= 1.2 for e in eps])) if n else 0.0,
        "multi_storey_episodes": len(multi),
        "share_cross_storey_in_multi_storey_houses": (
            float(np.mean([e["cross"] for e in multi])) if multi else 0.0
        ),
        "categories": dict(sorted(Counter(ep.object_category for ep in episodes).items())),
        "d0_strata": _strata_counts(d0),
        "layout": layout_summary(layouts),
    }


@cache
def d0_strata_edges() -> tuple[float, ...]:
    """Edges of the d0 bins that split-stats counts: the v2 sampler's minimum and the lower
    edges of its default strata (so relaxed starts below the first stratum show up)."""
    cfg = SamplingConfigV2()
    return tuple(sorted({cfg.min_geodesic, *(lo for lo, _ in cfg.strata)}))


@cache
def d0_stratum_labels() -> tuple[str, ...]:
    """Names of the d0 bins (d0_strata_edges), with one bin below and one above them."""
    edges = d0_strata_edges()
    labels = [f"<{edges[0]:g}"]
    labels += [f"{a:g}-{b:g}" for a, b in zip(edges, edges[1:], strict=False)]
    return (*labels, f">={edges[-1]:g}")


def d0_stratum_label(d0: float) -> str:
    """The d0 bin one episode falls in."""
    return d0_stratum_labels()[int(np.digitize(d0, d0_strata_edges()))]


def _strata_counts(d0: list[float]) -> dict[str, int]:
    """Episodes per d0 bin (d0_stratum_labels)."""
    bins = np.digitize(np.asarray(d0, dtype=np.float64), d0_strata_edges())
    return {label: int((bins == i).sum()) for i, label in enumerate(d0_stratum_labels())}


def format_statistics(name: str, stats: dict[str, Any]) -> str:
    """A plain-text table of the figures, one per line."""

    def dist(key: str, unit: str = "") -> str:
        d = stats[key]
        if not d:
            return "-"
        return (
            f"mean {d['mean']:.1f}{unit}, p10 {d['p10']:.1f}, median {d['median']:.1f}, "
            f"p90 {d['p90']:.1f}, min {d['min']:.1f}, max {d['max']:.1f}"
        )

    def pct(key: str) -> str:
        return f"{100.0 * stats[key]:.1f}%"

    lines = [
        f"split {name}: {stats['houses']} houses, {stats['episodes']} episodes "
        f"(at most {stats['episodes_per_house_max']} per house)",
        f"  navigable area (m^2)     {dist('area_m2')}",
        f"  rooms per house          {dist('rooms')}",
        f"  objects per house        {dist('objects')}",
        f"  multi-storey houses      {stats['multi_storey_houses']} of {stats['houses']}",
        f"  d0 (m)                   {dist('d0')}",
        f"  d0 under 3 m             {pct('share_d0_under_3m')}",
        f"  goal visible from start  {pct('share_goal_visible_from_start')}",
        f"  goal in the start room   {pct('share_goal_in_start_room')}",
        f"  single-instance          {pct('share_single_instance')}",
        f"  geodesic/euclidean>=1.2  {pct('share_ratio_ge_1_2')}",
        f"  cross-storey (multi-storey houses, {stats['multi_storey_episodes']} episodes) "
        f"{pct('share_cross_storey_in_multi_storey_houses')}",
        "  categories               "
        + ", ".join(
            f"{c} {k} ({100.0 * k / max(stats['episodes'], 1):.0f}%)"
            for c, k in stats["categories"].items()
        ),
        "  d0 strata (m)            "
        + ", ".join(f"{b} {k}" for b, k in stats.get("d0_strata", {}).items()),
    ]
    if "layout" in stats:
        lines += _layout_lines(stats["layout"])
    return "\n".join(lines)


def _layout_lines(lay: dict[str, Any]) -> list[str]:
    """The layout figures as table lines (shares of the houses, rooms or storeys)."""
    n = max(int(lay["houses"]), 1)

    def counts(d: dict[Any, int], total: int) -> str:
        return ", ".join(f"{k} {v} ({100.0 * v / max(total, 1):.0f}%)" for k, v in d.items())

    storeys = sum(int(k) * v for k, v in lay["storey_counts"].items())
    depth = lay["entrance_depth"]
    return [
        f"  plan families            {counts(lay['plan_families'], n)}",
        f"  rooms only through rooms {100.0 * lay['through_room_share']:.1f}% of rooms",
        f"  houses with a loop       {100.0 * lay['loop_house_share']:.1f}%",
        f"  storeys per house        {counts(lay['storey_counts'], n)}",
        f"  outline shapes           {counts(lay['outline_shapes'], storeys)} of storeys; "
        f"non-rectangular {100.0 * lay['non_rect_storey_share']:.1f}%",
        f"  entrance to farthest room median {depth['median']:.0f} rooms, max {depth['max']}, "
        f">= 5 in {100.0 * depth['share_5_or_more']:.1f}% of houses",
    ]
