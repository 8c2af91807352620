"""House generation: floor plan -> furnishing -> MJCF + metadata, resampled until valid.

`generate_house(seed)` is a pure function of the seed and GENERATOR_VERSION: attempt k uses
`numpy.random.default_rng([seed, k])` (and per-room streams derived from it), so retries are
deterministic too.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np

from objnav_mj.errors import ObjnavError
from objnav_mj.mj import mujoco
from objnav_mj.scenes.metadata import Room, SceneMetadata, save_metadata
from objnav_mj.scenes.mjcf import build_spec
from objnav_mj.scenes.placement import ObjectInstance, furnish_room
from objnav_mj.scenes.plan_model import FloorPlan
from objnav_mj.scenes.plan_v1 import generate_floor_plan
from objnav_mj.scenes.priors import default_priors
from objnav_mj.scenes.sidecar_entries import door_entries, object_entry, rounded
from objnav_mj.scenes.validate import validate_model
from objnav_mj.scenes.version import GENERATOR_VERSION, GENERATOR_VERSIONS

log = logging.getLogger(__name__)
MAX_ATTEMPTS = 20


class GenerationError(ObjnavError, RuntimeError):
    """No valid house came out of MAX_ATTEMPTS tries for a seed."""


class GeneratorVersionError(ObjnavError, ValueError):
    """A generator version that does not exist was asked for."""


def _metadata(seed: int, plan: FloorPlan, objects: list[ObjectInstance]) -> SceneMetadata:
    """The sidecar metadata (numbers rounded so the JSON bytes are stable)."""
    b = plan.bounds
    rooms = [
        Room(id=r.id, type=r.type, polygon=[(rounded(x), rounded(y)) for x, y in r.rect.polygon()])
        for r in plan.rooms
    ]
    doors = door_entries(plan.doors)
    objs = [object_entry(inst) for inst in objects]
    return SceneMetadata(
        generator_version=GENERATOR_VERSION,
        seed=seed,
        floor_z=0.0,
        bounds_min=(rounded(b.x0), rounded(b.y0)),
        bounds_max=(rounded(b.x1), rounded(b.y1)),
        rooms=rooms,
        doors=doors,
        objects=objs,
    )


def _attempt(seed: int, attempt: int) -> tuple[str, SceneMetadata, list[str]]:
    """One deterministic sample for (seed, attempt): MJCF text, metadata, validation problems."""
    rng = np.random.default_rng([seed, attempt])
    plan = generate_floor_plan(rng)
    priors = default_priors()
    instances: list[ObjectInstance] = []
    for room in plan.rooms:
        room_rng = np.random.default_rng([seed, attempt, 1000 + room.id])
        for placed in furnish_room(room, plan, priors.get(room.type), room_rng):
            instances.append(ObjectInstance(len(instances) + 1, placed))
    style_rng = np.random.default_rng([seed, attempt, 999])
    spec = build_spec(plan, instances, style_rng, f"house_{seed}")
    xml = spec.to_xml()
    meta = _metadata(seed, plan, instances)
    model = mujoco.MjModel.from_xml_string(xml)
    report = validate_model(model, meta, f"house_{seed} attempt {attempt}")
    return xml, meta, report.problems


def check_generator_version(version: int) -> int:
    """`version` if a generator of that number exists, else GenerationVersionError."""
    if version not in GENERATOR_VERSIONS:
        raise GeneratorVersionError(
            f"generator version {version!r} does not exist (choose from "
            f"{', '.join(str(v) for v in sorted(GENERATOR_VERSIONS))})"
        )
    return version


def generate_house(seed: int, generator_version: int = 1) -> tuple[str, SceneMetadata]:
    """MJCF text and metadata of house `seed` by generator `generator_version` (1 or 2);
    invalid samples are redrawn deterministically."""
    if seed < 0:
        raise ValueError(f"seed must be non-negative, got {seed}")
    check_generator_version(generator_version)
    if generator_version == 2:
        from objnav_mj.scenes.generate_v2 import attempt_v2 as attempt_fn
    else:
        attempt_fn = _attempt
    problems: list[str] = []
    for attempt in range(MAX_ATTEMPTS):
        xml, meta, problems = attempt_fn(seed, attempt)
        if not problems:
            return xml, meta
        log.info("house %d attempt %d invalid: %s", seed, attempt, "; ".join(problems[:3]))
    raise GenerationError(f"seed {seed}: no valid house in {MAX_ATTEMPTS} attempts: {problems[:3]}")


def write_house(seed: int, out_dir: Path, generator_version: int = 1) -> Path:
    """Write DIR/house_<seed>.xml and .json by generator `generator_version`; returns the XML
    path (the splits code calls this with the version its split names)."""
    out_dir = Path(out_dir)
    xml, meta = generate_house(seed, generator_version)
    out_dir.mkdir(parents=True, exist_ok=True)
    xml_path = out_dir / f"house_{seed}.xml"
    xml_path.write_text(xml)
    save_metadata(meta, xml_path.with_suffix(".json"))
    return xml_path
