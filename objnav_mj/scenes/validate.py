"""Scene validation: compiles, rooms connected for the agent, objects reachable, no overlaps.

Works from the compiled MuJoCo model and the metadata only (not from the generator's internals),
so it checks bring-your-own scenes too; a scene without a sidecar is checked against metadata
derived from its MJCF (scenes/derive.py). `validate_model` holds the checks the generator
retries on (changing them changes generated houses); `scene_file_checks` adds the mistakes a
hand-made scene makes (no floor, object names that do not parse, a stale sidecar, unknown room
types, goal categories absent), as errors or warnings that name the geom or field.

Obstacles are the world bounding boxes of every collidable geom except floors
(scenes/floors.py), `ceiling_*` and planes that reaches into the agent's height band,
rasterised at 5 cm; the agent's centre may go where the distance to obstacles and to the
outside of the rooms exceeds its radius.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import ndimage
from skimage.draw import polygon as draw_polygon

from objnav_mj.constants import AGENT_HEIGHT, AGENT_RADIUS, MAX_STEP_UP, STAIR_WALKABLE_PARTS
from objnav_mj.mj import mujoco
from objnav_mj.scenes.floors import floor_geoms, is_floor_name, is_plane
from objnav_mj.scenes.metadata import (
    OBJECT_GEOM_RE,
    SceneFileError,
    SceneMetadata,
    parse_object_geom_name,
)
from objnav_mj.scenes.scene_model import load_model

CELL = 0.05
OBSTACLE_Z_MIN = 0.05  # geoms entirely below this (rugs, floors) never block
APPROACH_DIST = 0.6
OVERLAP_TOL = 0.005  # boxes may touch (a TV standing on its stand) but not interpenetrate
MIN_TREAD = 0.28
MIN_STAIR_WIDTH = 0.9
STAIR_END_REACH = 0.5  # reachable floor within this of a staircase's first and last step


SIDECAR_BOX_TOL = 0.1  # metres a sidecar's object box may differ from its geoms' box
SIDECAR_POSITION_TOL = 0.25  # metres a sidecar's object position may lie outside that box


@dataclass
class ValidationReport:
    """Problems (errors; empty = valid) and warnings of one scene, its per-category counts."""

    path: str
    problems: list[str] = field(default_factory=list)
    category_counts: dict[str, int] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    derived: bool = False  # no sidecar: checked against metadata derived from the MJCF

    @property
    def ok(self) -> bool:
        return not self.problems


def geom_world_aabbs(model: mujoco.MjModel) -> np.ndarray:
    """(ngeom, 2, 3) world-frame axis-aligned bounding boxes (lo, hi) of every geom."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    centre_local = model.geom_aabb[:, :3]
    half_local = model.geom_aabb[:, 3:]
    rot = data.geom_xmat.reshape(-1, 3, 3)
    centre = data.geom_xpos + np.einsum("nij,nj->ni", rot, centre_local)
    half = np.einsum("nij,nj->ni", np.abs(rot), half_local)
    return np.stack([centre - half, centre + half], axis=1)


def geom_names(model: mujoco.MjModel) -> list[str]:
    return [model.geom(i).name for i in range(model.ngeom)]


class NavGrid:
    """Free floor of a scene at 5 cm: inside a room polygon and clear of obstacle footprints."""

    def __init__(
        self, model: mujoco.MjModel, meta: SceneMetadata, storey: int | None = None
    ) -> None:
        """`storey` (v2 scenes) restricts the grid to that storey's rooms and height band;
        stairwells in its floor are not floor."""
        self.origin = np.array(meta.bounds_min, dtype=float) - 0.5
        size = np.array(meta.bounds_max, dtype=float) + 0.5 - self.origin
        self.shape = (int(np.ceil(size[1] / CELL)), int(np.ceil(size[0] / CELL)))
        self.room_masks: dict[int, np.ndarray] = {}
        inside = np.zeros(self.shape, dtype=bool)
        base = 0.0 if storey is None else meta.storey_floors()[storey]
        rooms = meta.rooms if storey is None else [r for r in meta.rooms if r.storey == storey]
        for room in rooms:
            pts = np.array(room.polygon, dtype=float)
            rows = (pts[:, 1] - self.origin[1]) / CELL
            cols = (pts[:, 0] - self.origin[0]) / CELL
            rr, cc = draw_polygon(rows, cols, self.shape)
            mask = np.zeros(self.shape, dtype=bool)
            mask[rr, cc] = True
            self.room_masks[room.id] = mask
            inside |= mask
        if storey is not None:
            for stairs in meta.stairs or []:
                if stairs.top_storey == storey:  # the stairwell: no floor here
                    pts = np.array(stairs.footprint, dtype=float)
                    rr, cc = draw_polygon(
                        (pts[:, 1] - self.origin[1]) / CELL,
                        (pts[:, 0] - self.origin[0]) / CELL,
                        self.shape,
                    )
                    inside[rr, cc] = False
        names = geom_names(model)
        aabbs = geom_world_aabbs(model)
        self.occupied = ~inside
        for i, name in enumerate(names):
            # floors (scenes/floors.py) and ceilings never block; a plane has no finite box
            if is_floor_name(name) or name.startswith("ceiling_") or is_plane(model, i):
                continue
            if model.geom_contype[i] == 0 and model.geom_conaffinity[i] == 0:
                continue
            lo, hi = aabbs[i]
            if hi[2] < base + OBSTACLE_Z_MIN or lo[2] > base + AGENT_HEIGHT:
                continue
            self.occupied[self.slices(lo[0], lo[1], hi[0], hi[1])] = True
        free = ~self.occupied
        dist = ndimage.distance_transform_edt(free) * CELL
        self.navigable = dist > AGENT_RADIUS
        labels, n = ndimage.label(self.navigable)
        sizes = np.bincount(labels.ravel(), minlength=n + 1)
        sizes[0] = 0
        self.main = labels == int(np.argmax(sizes)) if n else np.zeros(self.shape, dtype=bool)

    def slices(
        self, x0: float, y0: float, x1: float, y1: float, grow: float = 0.0
    ) -> tuple[slice, slice]:
        c0 = max(0, int(np.floor((x0 - grow - self.origin[0]) / CELL)))
        c1 = min(self.shape[1], int(np.ceil((x1 + grow - self.origin[0]) / CELL)))
        r0 = max(0, int(np.floor((y0 - grow - self.origin[1]) / CELL)))
        r1 = min(self.shape[0], int(np.ceil((y1 + grow - self.origin[1]) / CELL)))
        return slice(r0, max(r0, r1)), slice(c0, max(c0, c1))


def validate_model(model: mujoco.MjModel, meta: SceneMetadata, label: str) -> ValidationReport:
    """All checks on a compiled scene and its metadata."""
    report = ValidationReport(label)
    problems = report.problems
    objects = meta.object_by_id()
    categories = {o.category for o in meta.objects}
    names = geom_names(model)
    aabbs = geom_world_aabbs(model)
    geoms_of: dict[int, list[int]] = {}
    for i, name in enumerate(names):
        parsed = parse_object_geom_name(name, categories)
        if parsed is None:
            continue
        iid, cat = parsed
        obj = objects.get(iid)
        if obj is None:
            problems.append(f"geom {name!r}: instance id {iid} is not in the metadata")
            continue
        if obj.category != cat:
            problems.append(f"geom {name!r}: category {cat!r} but metadata says {obj.category!r}")
        geoms_of.setdefault(iid, []).append(i)
    for iid, obj in objects.items():
        if iid not in geoms_of:
            problems.append(f"object {iid} ({obj.category}): no geoms named obj{iid}_*")
    report.category_counts = dict(sorted(Counter(o.category for o in meta.objects).items()))

    rooms = meta.room_by_id()
    if meta.storeys:
        grids = {k: NavGrid(model, meta, k) for k in meta.storey_floors()}
        problems += check_stairs(model, meta, grids)
    else:
        grids = {0: NavGrid(model, meta)}
    for grid in grids.values():
        for rid, mask in grid.room_masks.items():
            if not (mask & grid.main).any():
                problems.append(
                    f"room {rid} ({rooms[rid].type}) is not reachable for an agent of "
                    f"radius {AGENT_RADIUS} m"
                )
    collidable = {
        iid: [g for g in gs if model.geom_contype[g] or model.geom_conaffinity[g]]
        for iid, gs in geoms_of.items()
    }
    for iid, gs in sorted(collidable.items()):
        if not gs:
            continue
        lo = aabbs[gs, 0].min(axis=0)
        hi = aabbs[gs, 1].max(axis=0)
        grid = grids[objects[iid].storey or 0] if meta.storeys else grids[0]
        if not grid.main[grid.slices(lo[0], lo[1], hi[0], hi[1], APPROACH_DIST)].any():
            problems.append(
                f"object {iid} ({objects[iid].category}) is not approachable: no "
                f"reachable floor within {APPROACH_DIST} m"
            )
    # interpenetration between different objects, and between objects and walls
    obj_geoms = [(iid, g) for iid, gs in sorted(collidable.items()) for g in gs]
    if obj_geoms:
        ids = np.array([iid for iid, _ in obj_geoms])
        idx = np.array([g for _, g in obj_geoms])
        box = aabbs[idx]
        overlap = np.minimum(box[:, None, 1], box[None, :, 1]) - np.maximum(
            box[:, None, 0], box[None, :, 0]
        )
        pen = (overlap > OVERLAP_TOL).all(axis=2) & (ids[:, None] < ids[None, :])
        pairs = sorted({(int(ids[a]), int(ids[b])) for a, b in zip(*np.nonzero(pen), strict=True)})
        for a, b in pairs:
            problems.append(
                f"objects {a} ({objects[a].category}) and {b} "
                f"({objects[b].category}) interpenetrate"
            )
        solid = ("wall_", "door_", "stairs_") if meta.storeys else ("wall_",)
        walls = [i for i, n in enumerate(names) if n.startswith(solid)]
        if walls:
            wbox = aabbs[walls]
            ov = np.minimum(box[:, None, 1], wbox[None, :, 1]) - np.maximum(
                box[:, None, 0], wbox[None, :, 0]
            )
            hit = (ov > OVERLAP_TOL).all(axis=2)
            for a, w in sorted(
                {(int(ids[a]), walls[w]) for a, w in zip(*np.nonzero(hit), strict=True)}
            ):
                problems.append(f"object {a} ({objects[a].category}) intersects wall {names[w]!r}")
    return report


def check_stairs(
    model: mujoco.MjModel, meta: SceneMetadata, grids: dict[int, NavGrid]
) -> list[str]:
    """Each staircase climbs in risers <= MAX_STEP_UP on treads >= MIN_TREAD deep and
    >= MIN_STAIR_WIDTH wide, has a railing, and both of its ends lie on reachable floor."""
    problems: list[str] = []
    floors = meta.storey_floors()
    names = geom_names(model)
    aabbs = geom_world_aabbs(model)
    for st in meta.stairs or []:
        prefix = f"stairs_{st.id}_"
        steps = sorted(
            (
                aabbs[i]
                for i, n in enumerate(names)
                if n.startswith(prefix) and n[len(prefix) :].split("_")[0] in STAIR_WALKABLE_PARTS
            ),
            key=lambda b: b[1, 2],
        )
        if not any(n.startswith(prefix + "rail") for n in names):
            problems.append(f"stairs {st.id}: no railing ({prefix}rail*)")
        if not steps:
            problems.append(f"stairs {st.id}: no treads ({prefix}tread_*)")
            continue
        tops = [floors[st.bottom_storey]] + [float(b[1, 2]) for b in steps]
        tops.append(floors[st.top_storey])
        rise = max(b - a for a, b in zip(tops, tops[1:], strict=False))
        if rise > MAX_STEP_UP + 1e-6:
            problems.append(f"stairs {st.id}: a riser of {rise:.3f} m (> {MAX_STEP_UP})")
        sizes = np.array([b[1, :2] - b[0, :2] for b in steps])
        if sizes.min(axis=1).min() < MIN_TREAD - 1e-6 or sizes.max(axis=1).min() < MIN_STAIR_WIDTH:
            problems.append(
                f"stairs {st.id}: treads smaller than {MIN_TREAD} x {MIN_STAIR_WIDTH} m"
            )
        for storey, step in ((st.bottom_storey, steps[0]), (st.top_storey, steps[-1])):
            grid = grids.get(storey)
            if grid is None:
                problems.append(f"stairs {st.id}: storey {storey} is not in `storeys`")
                continue
            lo, hi = step[0], step[1]
            if not grid.main[grid.slices(lo[0], lo[1], hi[0], hi[1], STAIR_END_REACH)].any():
                problems.append(
                    f"stairs {st.id}: its end on storey {storey} is not on reachable floor"
                )
    return problems


def known_room_types() -> tuple[str, ...]:
    """Room types a sidecar may name: those the VLM side knows plus generator v2's halls."""
    from objnav_mj.constants import ROOM_TYPES
    from objnav_mj.scenes.plan_rules import HALL_TYPES

    return ROOM_TYPES + tuple(t for t in HALL_TYPES if t not in ROOM_TYPES)


def _close_room_type(name: str) -> str:
    from difflib import get_close_matches

    close = get_close_matches(name, known_room_types(), n=1)
    return f"; did you mean {close[0]!r}?" if close else ""


def scene_file_checks(
    model: mujoco.MjModel, meta: SceneMetadata, derived: bool
) -> tuple[list[str], list[str]]:
    """(errors, warnings) a hand-made scene can have beyond `validate_model`'s checks."""
    from objnav_mj.constants import TARGET_CATEGORIES
    from objnav_mj.scenes.derive import UNKNOWN_ROOM, derive_metadata

    errors: list[str] = []
    warnings: list[str] = []
    names = geom_names(model)
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    if not floor_geoms(model, data):
        errors.append(
            "no walkable floor: no plane facing up and no geom named floor / floor_* (the "
            "agent stands on the floor; without one the views are a black void)"
        )
    for g, name in enumerate(names):
        if name.lower().startswith("obj") and not OBJECT_GEOM_RE.match(name):
            errors.append(
                f"geom {name!r} looks like an object but does not parse as "
                "obj<instance_id>_<category>[_<part>] (lower case): it would be untagged clutter"
            )
        elif not name:
            body = model.body(int(model.geom_bodyid[g])).name
            if OBJECT_GEOM_RE.match(body):
                warnings.append(
                    f"geom #{g} of body {body!r} has no name: it is untagged clutter, not part "
                    f"of the object (name it {body}_<part>)"
                )
    if not derived:
        actual = derive_metadata(model).object_by_id()
        for k, obj in enumerate(meta.objects):
            geoms = actual.get(obj.instance_id)
            if geoms is None:
                continue  # validate_model reports objects without geoms
            where = f"sidecar objects[{k}] (instance {obj.instance_id}, {obj.category})"
            box_gap = max(
                max(abs(a - b) for a, b in zip(obj.aabb_min, geoms.aabb_min, strict=True)),
                max(abs(a - b) for a, b in zip(obj.aabb_max, geoms.aabb_max, strict=True)),
            )
            if box_gap > SIDECAR_BOX_TOL:
                errors.append(
                    f"{where}: aabb_min/aabb_max differ from its geoms' box by {box_gap:.2f} m "
                    "(the sidecar disagrees with the XML)"
                )
            px, py = obj.position[0], obj.position[1]
            dx = max(geoms.aabb_min[0] - px, 0.0, px - geoms.aabb_max[0])
            dy = max(geoms.aabb_min[1] - py, 0.0, py - geoms.aabb_max[1])
            if np.hypot(dx, dy) > SIDECAR_POSITION_TOL:
                errors.append(
                    f"{where}: position ({px:.2f}, {py:.2f}) is {np.hypot(dx, dy):.2f} m from "
                    "its geoms (the sidecar disagrees with the XML)"
                )
    for k, room in enumerate(meta.rooms):
        if room.type not in known_room_types() and not (derived and room.type == UNKNOWN_ROOM):
            warnings.append(
                f"rooms[{k}].type {room.type!r} (room {room.id}) is not a known room type "
                f"({', '.join(known_room_types())}){_close_room_type(room.type)}"
            )
    present = {o.category for o in meta.objects}
    absent = [c for c in TARGET_CATEGORIES if c not in present]
    if len(absent) == len(TARGET_CATEGORIES):
        errors.append(
            f"no object of any goal category ({', '.join(TARGET_CATEGORIES)}): no episode can "
            "be sampled"
        )
    elif absent:
        warnings.append(f"goal categories absent (no episodes for them): {', '.join(absent)}")
    if derived:
        warnings.append(
            "no sidecar: metadata derived from the MJCF, room types unknown (write an editable "
            "one with `objnav-bench scene-metadata`)"
        )
    return errors, warnings


def validate_scene(xml_path: Path) -> ValidationReport:
    """Validate one scene file and its sidecar (or derived) metadata; problems name the file."""
    from objnav_mj.scenes.derive import has_sidecar, scene_metadata

    xml_path = Path(xml_path)
    derived = not has_sidecar(xml_path)
    try:
        model = load_model(xml_path)
        meta = scene_metadata(xml_path, model)
    except SceneFileError as exc:
        return ValidationReport(str(xml_path), [str(exc)])
    report = validate_model(model, meta, str(xml_path))
    errors, warnings = scene_file_checks(model, meta, derived)
    report.problems[:0] = errors  # the root causes first (no floor explains the rest)
    report.warnings = warnings
    report.derived = derived
    return report


def validate_dir(directory: Path) -> list[ValidationReport]:
    """Validate every scene under a directory, subfolders included (scenes/discover.py)."""
    from objnav_mj.scenes.discover import find_scene_files

    return [validate_scene(p) for p in find_scene_files(directory)]
