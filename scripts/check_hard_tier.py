"""Check the hard tier's acceptance figures from the houses' sidecars, independently of the
package (it reads the JSON files and imports nothing from objnav_mj).

    python scripts/check_hard_tier.py [SCENES_DIR] [--episodes FILE.json.gz]

SCENES_DIR defaults to scenes/val_hard (materialise it first: `objnav-bench verify-split
val_hard`). Prints each figure against its bar and exits 1 when one is missed. Navigable area
is estimated here from the sidecar alone: room polygons rasterised at 5 cm, shrunk by the wall
skin, doorways opened, object footprints in the agent's height band and staircases taken out,
then every cell within the agent radius of an obstacle removed (the largest connected region
per storey counts).
"""

from __future__ import annotations

import argparse
import gzip
import json
import sys
from collections import Counter
from pathlib import Path

import networkx as nx
import numpy as np
from matplotlib.path import Path as MplPath
from scipy import ndimage
from shapely.geometry import Polygon
from shapely.ops import unary_union

HALLS = {"corridor", "entrance_hall"}
CELL = 0.05
SKIN = 0.06  # each room's wall skin inside its polygon
RADIUS = 0.18
BAND = (0.05, 0.88)  # obstacle heights the agent collides with


def _graph(meta: dict) -> nx.Graph:
    g = nx.Graph()
    g.add_nodes_from(r["id"] for r in meta["rooms"])
    g.add_edges_from((d["room_a"], d["room_b"]) for d in meta["doors"] if d["room_b"] >= 0)
    shapes = {r["id"]: (r.get("storey") or 0, Polygon(r["polygon"])) for r in meta["rooms"]}
    for st in meta.get("stairs") or []:
        c = Polygon(st["footprint"]).centroid
        ends = []
        for k in (st["bottom_storey"], st["top_storey"]):
            ends += [i for i, (s, p) in shapes.items() if s == k and p.covers(c)][:1]
        if len(ends) == 2:
            g.add_edge(*ends)
    return g


def _outline_non_rect(polys: list[Polygon]) -> bool:
    shape = unary_union(polys).buffer(0.02, join_style=2).buffer(-0.02, join_style=2)
    return bool(shape.envelope.area - shape.area > 0.5)


def _navigable_m2(meta: dict) -> float:
    x0, y0 = (v - 0.5 for v in meta["bounds_min"])
    x1, y1 = (v + 0.5 for v in meta["bounds_max"])
    cols, rows = int(np.ceil((x1 - x0) / CELL)), int(np.ceil((y1 - y0) / CELL))
    xs = x0 + (np.arange(cols) + 0.5) * CELL
    ys = y0 + (np.arange(rows) + 0.5) * CELL
    gx, gy = np.meshgrid(xs, ys)
    pts = np.column_stack([gx.ravel(), gy.ravel()])

    def box(a: float, b: float, c: float, d: float) -> np.ndarray:
        return (gx >= a) & (gx <= c) & (gy >= b) & (gy <= d)

    storeys = {
        s["index"]: s["floor_z"] for s in meta.get("storeys") or [{"index": 0, "floor_z": 0.0}]
    }
    total = 0.0
    for k, z in storeys.items():
        free = np.zeros(gx.shape, dtype=bool)
        rooms = [r for r in meta["rooms"] if (r.get("storey") or 0) == k]
        for r in rooms:
            inner = Polygon(r["polygon"]).buffer(-SKIN, join_style=2)
            if inner.is_empty:
                continue
            for part in getattr(inner, "geoms", [inner]):
                free |= (
                    MplPath(np.asarray(part.exterior.coords)).contains_points(pts).reshape(gx.shape)
                )
        ids = {r["id"] for r in rooms}
        for d in meta["doors"]:
            if d["room_a"] in ids:
                (ax, ay), (bx, by) = d["p0"], d["p1"]
                free |= box(
                    min(ax, bx) - SKIN, min(ay, by) - SKIN, max(ax, bx) + SKIN, max(ay, by) + SKIN
                )
        for st in meta.get("stairs") or []:
            if k in (st["bottom_storey"], st["top_storey"]):
                fx = [p[0] for p in st["footprint"]]
                fy = [p[1] for p in st["footprint"]]
                free &= ~box(min(fx), min(fy), max(fx), max(fy))
        for o in meta["objects"]:
            lo, hi = o["aabb_min"], o["aabb_max"]
            if (o.get("storey") or 0) != k or hi[2] < z + BAND[0] or lo[2] > z + BAND[1]:
                continue
            free &= ~box(lo[0], lo[1], hi[0], hi[1])
        nav = ndimage.distance_transform_edt(free) * CELL > RADIUS
        labels, n = ndimage.label(nav)
        if n:
            total += float(np.bincount(labels.ravel())[1:].max()) * CELL * CELL
    return total


def house_figures(meta: dict) -> dict:
    g = _graph(meta)
    types = {r["id"]: r["type"] for r in meta["rooms"]}
    through = sum(
        1
        for r in meta["rooms"]
        if r["type"] not in HALLS
        and g.degree(r["id"])
        and not any(types[n] in HALLS for n in g.neighbors(r["id"]))
    )
    layout = meta.get("layout") or {}
    entrance = layout.get("entrance_room")
    if entrance is None:
        entrance = next(r["id"] for r in meta["rooms"] if r["type"] == "entrance_hall")
    depth = max(nx.single_source_shortest_path_length(g, entrance).values())
    storeys = sorted({r.get("storey") or 0 for r in meta["rooms"]})
    non_rect = sum(
        _outline_non_rect(
            [Polygon(r["polygon"]) for r in meta["rooms"] if (r.get("storey") or 0) == k]
        )
        for k in storeys
    )
    return {
        "family": layout.get("family", "?"),
        "outlines": layout.get("outlines", []),
        "rooms": len(meta["rooms"]),
        "through": through,
        "loop": g.number_of_edges() > g.number_of_nodes() - nx.number_connected_components(g),
        "storeys": len(storeys),
        "non_rect": non_rect,
        "depth": depth,
        "area": _navigable_m2(meta),
        "objects": len(meta["objects"]),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenes", nargs="?", default="scenes/val_hard", type=Path)
    ap.add_argument("--episodes", type=Path, default=None)
    args = ap.parse_args()
    files = sorted(args.scenes.glob("house_*.json"))
    if not files:
        print(
            f"{args.scenes}: no house_*.json sidecars (materialise the split first)",
            file=sys.stderr,
        )
        return 2
    houses = [house_figures(json.loads(f.read_text())) for f in files]
    n = len(houses)
    fam = Counter(h["family"] for h in houses)
    top = max(fam.values()) / n
    through = sum(h["through"] for h in houses) / sum(h["rooms"] for h in houses)
    loops = np.mean([h["loop"] for h in houses])
    non_rect = sum(h["non_rect"] for h in houses) / sum(h["storeys"] for h in houses)
    three = np.mean([h["storeys"] == 3 for h in houses])
    deep = np.mean([h["depth"] >= 5 for h in houses])
    areas = [h["area"] for h in houses]
    area = float(np.median(areas))
    rows = [
        (
            f"plan families: {len(fam)} ({', '.join(f'{k} {v}' for k, v in sorted(fam.items()))})",
            len(fam) >= 6,
            ">= 6",
        ),
        (f"largest family share {100 * top:.1f}%", top <= 0.30, "<= 30%"),
        (
            f"rooms reached only through another room {100 * through:.1f}%",
            through >= 0.25,
            ">= 25%",
        ),
        (f"houses with a loop in the room graph {100 * loops:.1f}%", loops >= 0.30, ">= 30%"),
        (
            f"storeys with a non-rectangular outline {100 * non_rect:.1f}%",
            non_rect >= 0.50,
            ">= 50%",
        ),
        (f"three-storey houses {100 * three:.1f}%", 0.15 <= three <= 0.30, "15-30%"),
        (f"farthest room >= 5 rooms from the entrance {100 * deep:.1f}%", deep >= 0.25, ">= 25%"),
        (
            f"navigable area median {area:.1f} m^2 (p10 {np.percentile(areas, 10):.1f}, "
            f"p90 {np.percentile(areas, 90):.1f})",
            area >= 200,
            ">= 200 m^2",
        ),
    ]
    if args.episodes is not None:
        with gzip.open(args.episodes, "rt") as f:
            doc = json.load(f)
        eps = doc["episodes"] if isinstance(doc, dict) else doc
        used = {e["scene_id"] for e in eps}
        rows.append(
            (
                f"episodes {len(eps)} in {len(used)} houses",
                len(eps) >= 300 and len(used) >= 60,
                ">= 300 in >= 60",
            )
        )
    print(
        f"{args.scenes}: {n} houses, {sum(h['rooms'] for h in houses)} rooms, "
        f"objects per house mean {np.mean([h['objects'] for h in houses]):.1f}"
    )
    bad = 0
    for text, ok, bar in rows:
        bad += not ok
        print(f"  {'PASS' if ok else 'MISS'}  {text}  (bar {bar})")
    shapes = Counter(o for h in houses for o in h["outlines"])
    print(
        f"  outline shapes (recorded): {', '.join(f'{k} {v}' for k, v in sorted(shapes.items()))}"
    )
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
