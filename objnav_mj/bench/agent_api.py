"""The interface a custom agent implements to be evaluated like the built-in ones.

An agent sees observations only and answers one `objnav_mj.types.Action` per step:

    class MyAgent:
        needs_semantic = False                # optional: see below
        def reset(self, episode: EpisodeStart) -> None: ...
        def act(self, obs: Observation) -> Action | int: ...

    def make_agent() -> MyAgent: ...        # objnav-bench run --agent my_pkg.my_module:make_agent

`EpisodeStart` (at `reset`): `episode_id: str`; `objectgoal: str` (a category name, e.g.
"chair"); `intrinsics: CameraIntrinsics`; `camera_height: float` (metres above the floor);
`seed: int` (draw every random choice of the episode from it); `max_steps: int` (the episode
ends after this many actions, STOP included).

`objnav_mj.types.Observation` (at every `act`): `rgb: np.ndarray` (uint8, H x W x 3);
`depth: np.ndarray` (float32, H x W, metres along the optical axis, 0.0 outside
[min_depth, max_depth]); `semantic: np.ndarray` (int32, H x W, instance ids, -1 for none);
`gps: np.ndarray` (float32, (2,) x, y metres from the start in the start frame, x forward,
y left; (3,) with z when `sim.gps_dimensionality=3`); `compass: float` (radians, heading
relative to the start, counter-clockwise positive); `objectgoal: str`; `intrinsics:
CameraIntrinsics` (`width: int`, `height: int` pixels, `hfov: float` radians, `min_depth`,
`max_depth: float` metres; properties `fx`, `fy`, `cx`, `cy`); `camera_height: float`
(metres); `semantic_categories: dict[int, str]` (instance id -> category, for detectors of
the semantic image); `camera_pitch: float` (radians, positive up; 0 unless look actions are
on).

The gym env (`gym.make("objnav_mj/ObjectNav-v0")`) gives the same data as a dict of arrays,
because gymnasium spaces (and vector envs, which stack them) need fixed-shape arrays and
integers: `objectgoal` is an int index into `env.unwrapped.categories`, `compass` a float32
array of shape (1,), `camera_pitch` (with look actions) a (1,) array, and there are no
`intrinsics`, `camera_height` or `semantic_categories` keys (constants of the env:
`env.unwrapped.intrinsics`, `env.unwrapped.config.camera_height`).
`env.unwrapped.agent_observation(obs)` turns that dict into this `Observation`; the runner
does exactly that for every agent.

`needs_semantic`: the semantic image costs a second render pass of the whole frame, about as
much as the RGB-D frame itself (docs/simulator.md, "Render only what is used"). The runner
asks `objnav_mj.types.needs_semantic(agent)` before every step and the simulator renders it
only when True; an agent that declares nothing is assumed to read it. An agent that never
reads `obs.semantic` (its own RGB-D model, or the built-in learned detector) should set
`needs_semantic = False` (an attribute or a property, which may change per step); the image
is then all -1. The built-in detectors are usable from any agent:
`objnav_mj.agent.make_detector(DetectorConfig())` is the benchmark's learned RGB-D net
(`needs_semantic` False), `SemanticDetector(DetectorConfig(kind="gt_noisy"))` the semantic
sensor through its noise model (True); both have `detect(obs, rng) -> list[Detection]`
(`category: str`, `confidence: float`, `mask: np.ndarray` bool H x W).
`examples/learned_detector_agent.py` is an agent built on the learned one.

The factory is called once per worker process, with no arguments; `reset` starts every
episode. Workers are separate processes, so the factory is passed to them by name
(`module:attribute`) and must be importable there: defined at the top level of a module on
`sys.path` (the current directory is added), not a lambda, a closure or `__main__`. The
run's identity records the factory's source (`factory_source`): a changed agent module is
refused on an existing run directory, like a changed configuration.

Optional hooks, read after every step or at the episode's end when the agent has them:

- `step_info() -> dict`: what the agent decided this step, stored in the episode's step file.
  The failure tags read `num_frontiers` (exploration_exhausted needs an agent that reports
  frontiers; without the key the step records hold null and no tag claims anything about
  frontiers) and the pictures read `mode` and `waypoint`; any other JSON-able keys are kept.
- `stats() -> dict`: episode totals for the record (`vlm_calls`, `vlm_latency_s`,
  `vlm_tokens`, `parse_failures`).
- `map_snapshot() -> dict`: the agent's top-down maps for `show episode` (see
  `objnav_mj.agent.policy.Agent.map_snapshot` for the keys).
"""

from __future__ import annotations

import importlib
import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from objnav_mj.errors import ObjnavError
from objnav_mj.types import Action, CameraIntrinsics, Observation, needs_semantic


class AgentFactoryError(ObjnavError, ValueError):
    """A custom agent factory cannot be found, imported or called; names the factory."""


@dataclass(frozen=True)
class EpisodeStart:
    """What an agent may know when an episode starts (no map, no positions)."""

    episode_id: str
    objectgoal: str  # one of the goal categories, e.g. "chair"
    intrinsics: CameraIntrinsics
    camera_height: float  # metres above the floor
    seed: int  # seed every random choice of the episode from this
    max_steps: int  # the episode ends after this many actions


@runtime_checkable
class BenchAgent(Protocol):
    """The two methods every evaluated agent has."""

    def reset(self, episode: EpisodeStart) -> None:
        """Forget the last episode and start this one."""
        ...

    def act(self, obs: Observation) -> Action | int:
        """The next action (STOP ends the episode) for this observation."""
        ...


STEP_INFO_KEYS = ("mode", "waypoint", "waypoint_value", "num_frontiers", "detections")
"""Keys of `step_info()` that the step records, failure tags and pictures understand."""


def resolve_factory(spec: str) -> Callable[[], Any]:
    """Import `module:attribute`; AgentFactoryError (one line) when that is impossible."""
    module_name, sep, attr = spec.partition(":")
    if not sep or not module_name or not attr:
        raise AgentFactoryError(
            f"agent factory {spec!r} is not of the form module:attribute "
            "(e.g. examples.depth_wanderer:make_agent)"
        )
    cwd = str(Path.cwd())
    if cwd not in sys.path:  # `objnav-bench` (a console script) does not add it itself
        sys.path.insert(0, cwd)
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise AgentFactoryError(
            f"agent factory {spec!r}: cannot import {module_name}: {exc}"
        ) from None
    target: Any = module
    for part in attr.split("."):
        if not hasattr(target, part):
            raise AgentFactoryError(f"agent factory {spec!r}: {module_name} has no {attr!r}")
        target = getattr(target, part)
    if not callable(target):
        raise AgentFactoryError(f"agent factory {spec!r} is not callable")
    return target


def factory_spec(factory: Callable[[], Any] | str) -> str:
    """The importable name of a factory, checked: workers re-import it by this name."""
    if isinstance(factory, str):
        resolve_factory(factory)
        return factory
    module = getattr(factory, "__module__", None)
    qualname = getattr(factory, "__qualname__", None)
    why = "worker processes import the agent factory by name"
    if not module or not qualname or "<" in qualname:
        raise AgentFactoryError(
            f"agent factory {factory!r} has no importable name ({why}): define it at the top "
            "level of a module and pass it, or pass 'module:attribute'"
        )
    if module == "__main__":
        raise AgentFactoryError(
            f"agent factory {qualname!r} is defined in __main__ ({why}, and a resumed run "
            "must find it again): move it into a module and pass it from there"
        )
    spec = f"{module}:{qualname}"
    if resolve_factory(spec) is not factory:
        raise AgentFactoryError(f"agent factory {spec!r} does not import as the object given")
    return spec


def _installed(path: Path) -> bool:
    """Whether a module file was installed from a package (site- or dist-packages), not a
    source tree the user edits (an editable install points into the tree)."""
    return any(part in ("site-packages", "dist-packages") for part in path.parts)


def factory_source(spec: str) -> dict[str, str]:
    """What identifies a custom agent's code, for the run directory's identity check: the
    sha256 of the factory's module file (its path shown, not compared), or, for a module
    installed from a package, the distribution's name and version. A run on a changed agent
    is refused like a run on a changed configuration (rundir.py)."""
    import hashlib
    from importlib import metadata

    resolve_factory(spec)  # imported here, so sys.modules has it
    module_name = spec.partition(":")[0]
    file = getattr(sys.modules[module_name], "__file__", None)
    path = Path(file) if file else None
    if path is None or _installed(path):
        top = module_name.split(".", 1)[0]
        for dist in metadata.packages_distributions().get(top, []):
            return {"package": dist, "version": metadata.version(dist)}
    if path is None or not path.is_file():
        return {"module": module_name, "sha256": "unknown (no source file)"}
    try:
        shown = str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        shown = str(path)
    return {"file": shown, "sha256": hashlib.sha256(path.read_bytes()).hexdigest()}


def factory_label(spec: str) -> str:
    """Short name of a factory for run labels: its module's last part (plus a non-default attr)."""
    module_name, _, attr = spec.partition(":")
    last = module_name.rsplit(".", 1)[-1]
    return last if attr in ("make_agent", "agent", "make") else f"{last}.{attr}"


def _json_value(value: Any) -> Any:  # noqa: ANN401 - whatever the agent reported
    """A step_info value as plain JSON data (numpy scalars and arrays become lists / floats)."""
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, dict):
        return {str(k): _json_value(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_json_value(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _frontier_count(value: Any) -> int | None:  # noqa: ANN401 - whatever the agent reported
    """A reported frontier count as an int; None when the agent reports none (the failure
    tags then claim nothing about frontiers)."""
    return None if value is None else int(value)


class CustomAgentRunner:
    """Wraps a `BenchAgent` into the shape the episode worker drives (the built-in agent's).

    It validates every action, and turns the optional hooks into the step records, stats and
    map snapshot the built-in agent provides, so records and failure tags are computed alike.
    """

    def __init__(self, spec: str, max_steps: int) -> None:
        self.spec = spec
        self.max_steps = max_steps
        try:
            self.agent = resolve_factory(spec)()
        except AgentFactoryError:
            raise
        except Exception as exc:
            raise AgentFactoryError(
                f"agent factory {spec!r} raised {type(exc).__name__}: {exc}"
            ) from exc
        for method in ("reset", "act"):
            if not callable(getattr(self.agent, method, None)):
                raise AgentFactoryError(
                    f"agent factory {spec!r} returned {type(self.agent).__name__}, which has no "
                    f"{method}() (see objnav_mj.bench.agent_api.BenchAgent)"
                )
        self.step_records: list[Any] = []
        self.episode_id = ""

    @property
    def needs_semantic(self) -> bool:
        """The wrapped agent's `needs_semantic` (undeclared: True): the runner renders the
        semantic image only for an agent that reads it."""
        return needs_semantic(self.agent)

    def start(self, episode_id: str) -> None:
        """The next reset belongs to this episode."""
        self.episode_id = episode_id

    def reset(
        self, objectgoal: str, intrinsics: CameraIntrinsics, camera_height: float, seed: int
    ) -> None:
        """Start an episode for the wrapped agent."""
        self.step_records = []
        self.agent.reset(
            EpisodeStart(
                episode_id=self.episode_id,
                objectgoal=objectgoal,
                intrinsics=intrinsics,
                camera_height=float(camera_height),
                seed=int(seed),
                max_steps=self.max_steps,
            )
        )

    def act(self, obs: Observation) -> Action:
        """The wrapped agent's action, checked, with this step's record."""
        from objnav_mj.agent.records import StepRecord

        raw = self.agent.act(obs)
        try:
            action = Action(int(raw))
        except (TypeError, ValueError):
            names = ", ".join(f"{a.name}={a.value}" for a in Action)
            raise AgentFactoryError(
                f"agent {self.spec!r} returned {raw!r} from act(), not an action ({names})"
            ) from None
        info = self.agent.step_info() if hasattr(self.agent, "step_info") else None
        info = dict(info or {})
        record = StepRecord(
            step=len(self.step_records),
            gps=(float(obs.gps[0]), float(obs.gps[1])),
            compass=float(obs.compass),
            action=action.name,
            mode=str(info.pop("mode", "custom")),
            waypoint=info.pop("waypoint", None),
            waypoint_value=info.pop("waypoint_value", None),
            num_frontiers=_frontier_count(info.pop("num_frontiers", None)),
            detections=list(info.pop("detections", [])),
        )
        self.step_records.append(_ExtraStepRecord(record, _json_value(info)))
        return action

    def stats(self) -> dict[str, Any]:
        """The wrapped agent's episode totals, or none."""
        return dict(self.agent.stats()) if hasattr(self.agent, "stats") else {}

    def map_snapshot(self) -> dict[str, Any] | None:
        """The wrapped agent's maps, when it draws any."""
        return self.agent.map_snapshot() if hasattr(self.agent, "map_snapshot") else None


@dataclass
class _ExtraStepRecord:
    """A StepRecord plus the agent's own step_info keys under `extra`."""

    record: Any  # StepRecord
    extra: dict[str, Any]

    def to_dict(self) -> dict[str, Any]:
        """StepRecord.to_dict() with the extra keys (when any) under `extra`."""
        out = self.record.to_dict()
        if self.extra:
            out["extra"] = self.extra
        return out
