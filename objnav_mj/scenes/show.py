"""Pictures of a scene: a labelled top-down plan (matplotlib) and egocentric RGB views.

Egocentric views use the agent's camera (objnav_mj.constants: height above the floor, image
size, horizontal field of view; MuJoCo's fovy is vertical, converted below).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from objnav_mj.constants import (
    CAMERA_HEIGHT,
    HFOV_DEG,
    IMAGE_HEIGHT,
    IMAGE_WIDTH,
    TARGET_CATEGORIES,
    vertical_fov,
    wrap_angle,
)
from objnav_mj.scenes.derive import scene_metadata
from objnav_mj.scenes.metadata import OBJECT_GEOM_RE, SceneMetadata

ROOM_COLOURS = {
    "living_room": "#f4d8a8",
    "kitchen": "#c9e4c5",
    "dining_room": "#f2c6b4",
    "bedroom": "#c6d5f2",
    "bathroom": "#b9e6ef",
    "office": "#e0d2ee",
    "corridor": "#e3e3e3",
    "entrance_hall": "#efe6d2",
}


STRUCTURAL_PREFIXES = ("floor_", "ceiling_", "wall_", "door_", "stairs_")


@dataclass(frozen=True)
class Clutter:
    """An untagged collidable geom: it blocks the agent but is no object."""

    name: str  # the geom's name, or #<geom id> when it has none
    hull: np.ndarray  # Kx2 footprint
    z_min: float
    z_max: float

    def blocks_on(self, floor_z: float) -> bool:
        """Whether it reaches into the agent's height band above a floor at floor_z."""
        from objnav_mj.constants import AGENT_HEIGHT
        from objnav_mj.scenes.validate import OBSTACLE_Z_MIN

        return self.z_max >= floor_z + OBSTACLE_Z_MIN and self.z_min <= floor_z + AGENT_HEIGHT


@dataclass(frozen=True)
class SceneFootprints:
    """What a picture draws from above: every geom's rotated footprint (a convex hull)."""

    objects: dict[int, list[np.ndarray]]  # instance id -> Kx2 hulls of its geoms
    clutter: list[Clutter]


@lru_cache(maxsize=16)
def scene_footprints(xml_path: str) -> SceneFootprints:
    """Footprints of a scene's objects and of its untagged clutter (cached: reports draw many
    episodes of one house). Clutter is any collidable geom that is neither structural nor
    tagged `obj<id>_...`; `Clutter.blocks_on` says whether it stands in the agent's way."""
    from shapely.geometry import MultiPoint

    from objnav_mj.mj import mujoco
    from objnav_mj.scenes.floors import AGENT_GEOM_PREFIX
    from objnav_mj.scenes.geom_extent import geom_corners
    from objnav_mj.scenes.scene_model import load_model

    model = load_model(Path(xml_path))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    objects: dict[int, list[np.ndarray]] = {}
    clutter: list[Clutter] = []
    for g in range(model.ngeom):
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE:
            continue
        name = model.geom(g).name
        tag = OBJECT_GEOM_RE.match(name)
        collides = model.geom_contype[g] or model.geom_conaffinity[g]
        if tag is None and (
            not collides or name.startswith(STRUCTURAL_PREFIXES + (AGENT_GEOM_PREFIX,))
        ):
            continue
        corners = geom_corners(model, data, g)
        hull = MultiPoint([tuple(p) for p in corners[:, :2]]).convex_hull
        if hull.geom_type != "Polygon":
            continue
        ring = np.asarray(hull.exterior.coords)[:-1]
        if tag is not None:
            objects.setdefault(int(tag.group("id")), []).append(ring)
        else:
            z = corners[:, 2]
            clutter.append(Clutter(name or f"#{g}", ring, float(z.min()), float(z.max())))
    return SceneFootprints(objects, clutter)


@dataclass(frozen=True)
class View:
    """An egocentric camera pose inside a room."""

    room_id: int
    room_type: str
    x: float
    y: float
    heading: float  # radians, 0 = +x
    z: float = CAMERA_HEIGHT  # camera height in the world (storey floor + 0.88 m)


def draw_topdown(xml_path: Path, out_png: Path) -> Path:
    """Top-down drawing: rooms coloured and labelled by type, walls, objects by category."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon, Rectangle

    from objnav_mj.scenes.validate import geom_names, geom_world_aabbs, load_model

    xml_path = Path(xml_path)
    model = load_model(xml_path)
    meta = scene_metadata(xml_path, model)
    w = meta.bounds_max[0] - meta.bounds_min[0]
    h = meta.bounds_max[1] - meta.bounds_min[1]
    floors = meta.storey_floors()
    n = len(floors)
    fig, axes = plt.subplots(
        1, n, figsize=(max(6.0, w * 0.9) * n, max(5.0, h * 0.9)), dpi=110, squeeze=False
    )
    aabbs = geom_world_aabbs(model)
    names = geom_names(model)
    cmap = plt.get_cmap("tab20")
    cats = sorted({o.category for o in meta.objects})
    shapes = scene_footprints(str(xml_path))
    for ax, (storey, base) in zip(axes[0], sorted(floors.items()), strict=True):

        def on(k: int | None, storey: int = storey) -> bool:
            return on_storey(meta, k, storey)

        for room in meta.rooms:
            if not on(room.storey):
                continue
            ax.add_patch(
                Polygon(
                    room.polygon, closed=True, fc=ROOM_COLOURS.get(room.type, "#eeeeee"), ec="none"
                )
            )
            cx = float(np.mean([p[0] for p in room.polygon]))
            cy = float(np.mean([p[1] for p in room.polygon]))
            ax.text(
                cx,
                cy,
                f"{room.type.replace('_', ' ')}\n(room {room.id})",
                ha="center",
                va="center",
                fontsize=9,
                color="#555555",
                alpha=0.8,
            )
        draw_stairs(ax, meta, storey)
        for i, name in enumerate(names):
            lo, hi = aabbs[i]
            if not base - 0.1 < lo[2] < base + 1.0:
                continue
            if name.startswith("wall_"):
                ax.add_patch(Rectangle((lo[0], lo[1]), hi[0] - lo[0], hi[1] - lo[1], fc="#333333"))
            elif name.startswith("door_"):
                _draw_leaf(ax, model, i)
        clutter = [c for c in shapes.clutter if c.blocks_on(base)]
        for c in clutter:
            ax.add_patch(
                Polygon(c.hull, closed=True, fc="#9a9a9a", ec="#555555", lw=0.5, hatch="///")
            )
        if clutter:
            ax.plot(
                [], [], "s", color="#9a9a9a", label="untagged clutter (obstacle, not an object)"
            )
            ax.legend(loc="upper right", fontsize=7)
        for obj in meta.objects:
            if not on(obj.storey):
                continue
            x0, y0 = obj.aabb_min[0], obj.aabb_min[1]
            x1, y1 = obj.aabb_max[0], obj.aabb_max[1]
            col = cmap(cats.index(obj.category) % 20)
            target = obj.category in TARGET_CATEGORIES
            for hull in shapes.objects.get(obj.instance_id, []):  # rotated geom footprints
                ax.add_patch(
                    Polygon(
                        hull,
                        closed=True,
                        fc=col,
                        ec="black" if target else col,
                        lw=1.2 if target else 0.5,
                        alpha=0.35 if obj.category == "rug" else 0.9,
                    )
                )
            ax.text(
                0.5 * (x0 + x1),
                0.5 * (y0 + y1),
                f"{obj.category}\n#{obj.instance_id}",
                ha="center",
                va="center",
                fontsize=5.5,
                fontweight="bold" if target else "normal",
            )
        ax.set_xlim(meta.bounds_min[0] - 0.3, meta.bounds_max[0] + 0.3)
        ax.set_ylim(meta.bounds_min[1] - 0.3, meta.bounds_max[1] + 0.3)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        n_rooms = sum(on(r.storey) for r in meta.rooms)
        n_objs = sum(on(o.storey) for o in meta.objects)
        where = f" storey {storey} (floor z = {base:g} m)" if meta.storeys else ""
        ax.set_title(f"{xml_path.name}{where}: {n_rooms} rooms, {n_objs} objects")
    fig.tight_layout()
    out_png = Path(out_png)
    out_png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_png)
    plt.close(fig)
    return out_png


def on_storey(meta: SceneMetadata, item_storey: int | None, storey: int) -> bool:
    """Whether a room or object (its `storey`; None in v1) belongs on the panel of `storey`
    (a v1 scene has one panel that shows everything)."""
    return not meta.storeys or (item_storey or 0) == storey


def draw_stairs(ax: object, meta: SceneMetadata, storey: int, zorder: float = 1.0) -> None:
    """The staircases that start or end on `storey`, hatched and labelled up / down."""
    from matplotlib.patches import Polygon

    for st in meta.stairs or []:
        if storey not in (st.bottom_storey, st.top_storey):
            continue
        up = "up" if storey == st.bottom_storey else "down"
        ax.add_patch(  # type: ignore[attr-defined]
            Polygon(
                st.footprint,
                closed=True,
                fc="#bbbbbb",
                ec="#555555",
                hatch="--",
                lw=1.0,
                zorder=zorder,
            )
        )
        sx = float(np.mean([p[0] for p in st.footprint]))
        sy = float(np.mean([p[1] for p in st.footprint]))
        ax.text(  # type: ignore[attr-defined]
            sx,
            sy,
            f"stairs {st.id} ({up})",
            ha="center",
            va="center",
            fontsize=7,
            rotation=0,
            bbox={"fc": "white", "alpha": 0.7, "lw": 0},
            zorder=zorder + 2.0,  # matplotlib's default text-over-patch order
        )


def _draw_leaf(ax: object, model: object, geom: int) -> None:
    """An open door leaf as a thick line from its hinge (geoms are boxes along local x)."""
    pos = model.geom_pos[geom]  # type: ignore[attr-defined]
    quat = model.geom_quat[geom]  # type: ignore[attr-defined]
    half = float(model.geom_size[geom][0])  # type: ignore[attr-defined]
    yaw = 2 * math.atan2(float(quat[3]), float(quat[0]))
    dx, dy = half * math.cos(yaw), half * math.sin(yaw)
    ax.plot([pos[0] - dx, pos[0] + dx], [pos[1] - dy, pos[1] + dy], color="#8b5a2b", lw=2.5)


def room_views(
    model: object, meta: SceneMetadata, per_room: int = 2, rng: np.random.Generator | None = None
) -> list[View]:
    """Good egocentric views per room: navigable spots looking at as many objects as possible."""
    from objnav_mj.scenes.validate import CELL, NavGrid

    rng = rng or np.random.default_rng(0)
    floors = meta.storey_floors()
    if meta.storeys:
        grids = {k: NavGrid(model, meta, k) for k in floors}  # type: ignore[arg-type]
    else:
        grids = {0: NavGrid(model, meta)}  # type: ignore[arg-type]
    views: list[View] = []
    half_fov = math.radians(HFOV_DEG) / 2
    for room in meta.rooms:
        storey = room.storey or 0
        grid = grids[storey]
        eye = floors[storey] + CAMERA_HEIGHT
        cand = np.argwhere(grid.room_masks[room.id] & grid.main)
        if len(cand) == 0:
            continue
        objs = [o for o in meta.objects if o.room_id == room.id and o.category != "rug"]
        centres = np.array(
            [
                [(o.aabb_min[0] + o.aabb_max[0]) / 2, (o.aabb_min[1] + o.aabb_max[1]) / 2]
                for o in objs
            ]
        ).reshape(-1, 2)
        lo = np.array([o.aabb_min[:2] for o in objs]).reshape(-1, 2)
        hi = np.array([o.aabb_max[:2] for o in objs]).reshape(-1, 2)
        weights = np.array([3.0 if o.category in TARGET_CATEGORIES else 1.0 for o in objs])
        scored: list[tuple[float, View]] = []
        for idx in rng.choice(len(cand), size=min(40, len(cand)), replace=False):
            r, c = cand[idx]
            x = grid.origin[0] + (c + 0.5) * CELL
            y = grid.origin[1] + (r + 0.5) * CELL
            for k in range(12):
                heading = k * math.pi / 6
                if len(centres):
                    d = centres - np.array([x, y])
                    dist = np.hypot(d[:, 0], d[:, 1])
                    ang = np.abs(wrap_angle(np.arctan2(d[:, 1], d[:, 0]) - heading))
                    seen = (ang < half_fov * 0.85) & (dist > 0.8) & (dist < 5.0)
                    score = float((weights * seen).sum() + 0.05 * dist[seen].sum())
                    # something filling the frame right in front of the camera spoils the view
                    gap = np.hypot(
                        np.maximum(0, np.maximum(lo[:, 0] - x, x - hi[:, 0])),
                        np.maximum(0, np.maximum(lo[:, 1] - y, y - hi[:, 1])),
                    )
                    if ((ang < half_fov) & (gap < 0.7)).any():
                        score -= 5.0
                else:
                    score = 0.0
                view = View(room.id, room.type, float(x), float(y), heading, eye)
                scored.append((score, view))
        scored.sort(key=lambda sv: -sv[0])
        chosen: list[View] = []
        for _, v in scored:
            if all(
                math.hypot(v.x - u.x, v.y - u.y) > 0.8 or abs(v.heading - u.heading) > 1.0
                for u in chosen
            ):
                chosen.append(v)
            if len(chosen) >= per_room:
                break
        views += chosen
    return views


class EgoRenderer:
    """Renders egocentric RGB frames of one model with the agent's camera geometry."""

    def __init__(self, model: object, width: int = IMAGE_WIDTH, height: int = IMAGE_HEIGHT) -> None:
        from objnav_mj.gl import INSTALL_HINT, GLBackendError, select_gl_backend

        backend = select_gl_backend()
        from objnav_mj.mj import mujoco

        self.model = model
        model.vis.global_.fovy = math.degrees(vertical_fov(math.radians(HFOV_DEG), width, height))  # type: ignore[attr-defined]
        self.data = mujoco.MjData(model)
        mujoco.mj_forward(model, self.data)
        try:
            self.renderer = mujoco.Renderer(model, height=height, width=width)
        except Exception as exc:  # GL failures surface as many unrelated exception types
            raise GLBackendError(
                f"cannot render with MUJOCO_GL={backend!r}: {exc}. {INSTALL_HINT}"
            ) from exc
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.camera.distance = 1.0
        self.camera.elevation = 0.0

    def render(
        self, x: float, y: float, heading: float, z: float = CAMERA_HEIGHT, pitch: float = 0.0
    ) -> np.ndarray:
        """HxWx3 uint8 frame from (x, y, z) looking along `heading` (pitch in radians, up > 0)."""
        self.camera.elevation = math.degrees(pitch)
        self.camera.lookat[:] = [
            x + math.cos(heading) * math.cos(pitch),
            y + math.sin(heading) * math.cos(pitch),
            z + math.sin(pitch),
        ]
        self.camera.azimuth = math.degrees(heading)
        self.renderer.update_scene(self.data, camera=self.camera)
        return self.renderer.render().copy()

    def visible_categories(
        self, x: float, y: float, heading: float, min_pixels: int = 400, z: float = CAMERA_HEIGHT
    ) -> dict[str, int]:
        """Category -> pixel count in the segmentation render of this view (geom-name tags)."""
        from objnav_mj.mj import mujoco
        from objnav_mj.scenes.catalogue import BUILDERS
        from objnav_mj.scenes.metadata import parse_object_geom_name

        self.camera.elevation = 0.0
        self.camera.lookat[:] = [x + math.cos(heading), y + math.sin(heading), z]
        self.camera.azimuth = math.degrees(heading)
        self.renderer.enable_segmentation_rendering()
        try:
            self.renderer.update_scene(self.data, camera=self.camera)
            seg = self.renderer.render()
        finally:
            self.renderer.disable_segmentation_rendering()
        ids, types = seg[..., 0], seg[..., 1]
        geom_ids = ids[(types == int(mujoco.mjtObj.mjOBJ_GEOM)) & (ids >= 0)]
        counts: dict[str, int] = {}
        for gid, n in zip(*np.unique(geom_ids, return_counts=True), strict=True):
            parsed = parse_object_geom_name(self.model.geom(int(gid)).name, set(BUILDERS))
            if parsed is not None:
                counts[parsed[1]] = counts.get(parsed[1], 0) + int(n)
        return {k: v for k, v in sorted(counts.items()) if v >= min_pixels}

    def close(self) -> None:
        self.renderer.close()


def render_ego_views(xml_path: Path, out_png: Path, per_room: int = 1) -> Path:
    """A labelled grid of egocentric frames, `per_room` per room, written as one PNG."""
    from PIL import Image, ImageDraw

    from objnav_mj.scenes.scene_model import load_model

    xml_path = Path(xml_path)
    model = load_model(xml_path)
    meta = scene_metadata(xml_path, model)
    views = room_views(model, meta, per_room)
    ego = EgoRenderer(model)
    frames = []
    for v in views:
        img = Image.fromarray(ego.render(v.x, v.y, v.heading, v.z))
        ImageDraw.Draw(img).text((8, 6), f"room {v.room_id}: {v.room_type}", fill=(255, 255, 0))
        frames.append(img)
    ego.close()
    cols = min(4, max(1, len(frames)))
    rows = max(1, math.ceil(len(frames) / cols))
    sheet = Image.new("RGB", (cols * IMAGE_WIDTH, rows * IMAGE_HEIGHT), (0, 0, 0))
    for i, f in enumerate(frames):
        sheet.paste(f, ((i % cols) * IMAGE_WIDTH, (i // cols) * IMAGE_HEIGHT))
    out_png = Path(out_png)
    out_png.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(out_png)
    return out_png
