"""Seconds per generated house (target <= 2 s on one core) plus the scene acceptance figures.

    python benchmarks/bench_scene_generation.py --seeds 0-49 [--generator-version 2|3] [--out DIR]

Generation includes the validation every house passes before it is returned. With --out the
files are written and validated again from disk (as `objnav-bench validate` does). Prints the
per-house time, the seconds MuJoCo takes to compile each house (the hard tier's bound: 5 s),
the corridor rule, per-category presence over the seeds and the geom counts; for generators 2
and 3 also the house figures (navigable area, rooms, storeys, objects), for 2 against the v2
targets.
Run pinned to one core for the one-core figure: `taskset -c 0 python benchmarks/...`.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import Counter
from pathlib import Path

from objnav_mj.constants import TARGET_CATEGORIES
from objnav_mj.mj import mujoco
from objnav_mj.scenes.commands import parse_seeds
from objnav_mj.scenes.generate import generate_house, write_house
from objnav_mj.scenes.metadata import load_metadata
from objnav_mj.scenes.stats import house_stats, summary, target_failures
from objnav_mj.scenes.validate import validate_scene
from objnav_mj.scenes.version import GENERATOR_VERSIONS


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0-49")
    ap.add_argument("--out", type=Path, default=None, help="also write and re-validate files")
    ap.add_argument("--generator-version", type=int, default=1, choices=(1, 2, 3))
    args = ap.parse_args()
    version = args.generator_version
    house_figures = []
    seeds = parse_seeds(args.seeds)
    times: list[float] = []
    compile_s: list[float] = []
    presence: Counter[str] = Counter()
    sizes: Counter[int] = Counter()
    geoms: list[int] = []
    corridor_ok = 0
    big = 0
    for seed in seeds:
        t0 = time.perf_counter()
        if args.out is not None:
            xml_path = write_house(seed, args.out, version)
            times.append(time.perf_counter() - t0)
            report = validate_scene(xml_path)
            if not report.ok:
                print(f"INVALID {xml_path}: {report.problems}")
            xml = xml_path.read_text()
            meta = load_metadata(xml_path.with_suffix(".json"))
        else:
            xml, meta = generate_house(seed, version)
            times.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        model = mujoco.MjModel.from_xml_string(xml)
        compile_s.append(time.perf_counter() - t0)
        if version >= 2:
            house_figures.append(house_stats(model, meta))
        cats = {o.category for o in meta.objects}
        presence.update(c for c in TARGET_CATEGORIES if c in cats)
        n = len(meta.rooms)
        sizes[n] += 1
        if n >= 6:
            big += 1
            corridor_ok += any(r.type == "corridor" for r in meta.rooms)
        geoms.append(xml.count("<geom"))
    n = len(seeds)
    print(f"generator {GENERATOR_VERSIONS[version]}, {n} houses (seeds {args.seeds})")
    print(
        f"seconds per house: mean {statistics.mean(times):.3f}  median "
        f"{statistics.median(times):.3f}  max {max(times):.3f}  (target <= 2.0)"
    )
    print(f"compile seconds per house: max {max(compile_s):.3f}  (hard-tier bound 5.0)")
    print(f"rooms per house: {dict(sorted(sizes.items()))}")
    print(f"houses with >= 6 rooms that have a corridor: {corridor_ok}/{big}")
    if house_figures:
        figures = summary(house_figures)
        print("house figures: " + ", ".join(f"{k} {v:.2f}" for k, v in figures.items()))
        if version == 2:
            misses = target_failures(figures)
            print("v2 targets: " + ("all met" if not misses else "; ".join(misses)))
    print(
        "target presence: "
        + ", ".join(f"{c} {100 * presence[c] / n:.0f}%" for c in TARGET_CATEGORIES)
        + "  (target >= 80%)"
    )
    print(f"geoms per house: mean {statistics.mean(geoms):.0f}  max {max(geoms)}")


if __name__ == "__main__":
    main()
