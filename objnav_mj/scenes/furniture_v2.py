"""Furniture added for generator v2: look-alikes of the goal categories that are not goals
(armchair, bench, stool, picture frame, mirror), and everyday clutter (vases, books, bins,
coat racks, washing machines) so houses reach HM3D-like object counts.

Same conventions as `furniture.py`: model frame with the floor at z = 0 and the front facing
+y; wall-mounted models hang with their back at local y = 0 of their footprint.
"""

from __future__ import annotations

import numpy as np

from objnav_mj.scenes.furniture import chair
from objnav_mj.scenes.furniture_parts import (
    CERAMIC,
    FABRICS,
    METALS,
    MIRROR_MATERIAL,
    PAINTS,
    POTS,
    RUGS,
    WOODS,
    Builder,
    FurnitureModel,
    Part,
    box,
    cyl,
    draw,
    lathe,
    legs,
    shade,
    tone,
)

CANVAS = [(0.75, 0.55, 0.35), (0.3, 0.45, 0.6), (0.6, 0.7, 0.5), (0.85, 0.8, 0.7), (0.5, 0.3, 0.4)]


def armchair(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    """An upholstered armchair: the chair's look-alike that is not a goal 'chair'."""
    model = chair(rng, "arm")
    return FurnitureModel("armchair", variant, model.parts)


def bench(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, d, h = draw(rng, 1.0, 1.6), draw(rng, 0.35, 0.45), draw(rng, 0.42, 0.48)
    hw, hd = w / 2, d / 2
    wood = tone(rng, WOODS)
    parts = [box("seat", -hw, -hd, h - 0.05, hw, hd, h, wood)]
    parts += legs("leg", hw, hd, h - 0.05, 0.025, shade(wood, 0.85), inset=0.04)
    if rng.random() < 0.5:
        parts.append(box("back", -hw, -hd, h + 0.12, hw, -hd + 0.04, h + 0.4, wood))
        parts.append(box("post0", -hw, -hd, h, -hw + 0.04, -hd + 0.04, h + 0.12, wood))
        parts.append(box("post1", hw - 0.04, -hd, h, hw, -hd + 0.04, h + 0.12, wood))
    return FurnitureModel("bench", variant, parts)


def stool(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    h = draw(rng, 0.62, 0.76) if variant == "bar" else draw(rng, 0.42, 0.5)
    r = draw(rng, 0.16, 0.2)
    seat = tone(rng, WOODS + FABRICS)
    metal = tone(rng, METALS)
    parts = [cyl("seat", 0, 0, h - 0.03, r, 0.03, seat)]
    if rng.random() < 0.5:
        parts.append(cyl("column", 0, 0, (h - 0.06) / 2, 0.025, (h - 0.06) / 2, metal))
        parts.append(cyl("foot", 0, 0, 0.015, r * 0.9, 0.015, metal))
    else:
        parts += legs("leg", r * 0.75, r * 0.75, h - 0.06, 0.015, shade(seat, 0.8))
    return FurnitureModel("stool", variant, parts)


def picture_frame(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, h = draw(rng, 0.4, 1.0), draw(rng, 0.3, 0.75)
    z0 = draw(rng, 1.2, 1.45)
    frame = tone(rng, WOODS + [(0.1, 0.1, 0.1), (0.85, 0.75, 0.4)])
    hw, hd = w / 2, 0.015
    canvas = tone(rng, CANVAS, 0.1)
    return FurnitureModel(
        "picture_frame",
        variant,
        [
            box("frame", -hw, -hd, z0, hw, hd, z0 + h, frame),
            box("canvas", -hw + 0.04, hd, z0 + 0.04, hw - 0.04, hd + 0.004, z0 + h - 0.04, canvas),
            box(
                "motif",
                -hw * 0.4,
                hd + 0.004,
                z0 + h * 0.3,
                hw * 0.3,
                hd + 0.006,
                z0 + h * 0.7,
                tone(rng, CANVAS, 0.15),
            ),
        ],
        wall_mounted=True,
    )


def mirror(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, h = draw(rng, 0.45, 0.8), draw(rng, 0.6, 0.9)
    z0 = draw(rng, 1.1, 1.25)
    frame = tone(rng, METALS + WOODS[:2])
    hw, hd = w / 2, 0.015
    return FurnitureModel(
        "mirror",
        variant,
        [
            box("frame", -hw, -hd, z0, hw, hd, z0 + h, frame),
            box(
                "glass",
                -hw + 0.03,
                hd,
                z0 + 0.03,
                hw - 0.03,
                hd + 0.004,
                z0 + h - 0.03,
                (0.85, 0.9, 0.95, 1.0),
                material=MIRROR_MATERIAL,
            ),
        ],
        wall_mounted=True,
    )


def vase(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    """A turned vase: foot, belly, neck and lip in one revolved mesh."""
    r, h = draw(rng, 0.05, 0.09), draw(rng, 0.15, 0.32)
    col = tone(rng, POTS + [CERAMIC, (0.2, 0.35, 0.6)])
    belly, neck = draw(rng, 0.3, 0.55), draw(rng, 0.3, 0.5)
    profile = [(r * 0.6, 0.0), (r, h * belly), (r * neck, h * 0.85), (r * (neck + 0.15), h)]
    return FurnitureModel("vase", variant, [lathe("body", 0.0, 0.0, 0.0, profile, col)])


def books(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    parts = []
    z = 0.0
    for k in range(int(rng.integers(2, 5))):
        w, d, t = draw(rng, 0.16, 0.26), draw(rng, 0.12, 0.2), draw(rng, 0.02, 0.05)
        parts.append(
            box(f"book{k}", -w / 2, -d / 2, z, w / 2, d / 2, z + t, tone(rng, FABRICS + RUGS, 0.08))
        )
        z += t
    return FurnitureModel("books", variant, parts)


def trash_can(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    r, h = draw(rng, 0.12, 0.17), draw(rng, 0.3, 0.45)
    col = tone(rng, METALS + PAINTS)
    return FurnitureModel(
        "trash_can",
        variant,
        [
            lathe("bin", 0.0, 0.0, 0.0, [(r * 0.8, 0.0), (r, h)], col),
            cyl("lid", 0, 0, h + 0.01, r + 0.005, 0.01, shade(col, 0.8)),
        ],
    )


def coat_rack(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    h = draw(rng, 1.65, 1.85)
    wood = tone(rng, WOODS + [METALS[2]])
    parts = [
        cyl("foot", 0, 0, 0.015, 0.2, 0.015, wood),
        cyl("pole", 0, 0, h / 2, 0.02, h / 2, wood),
        Part("top", "sphere", (0.0, 0.0, h), (0.035,), wood),
    ]
    for k, (dx, dy) in enumerate(((1, 0), (-1, 0), (0, 1), (0, -1))):
        parts.append(
            cyl(
                f"hook{k}",
                dx * 0.08,
                dy * 0.08,
                h - 0.15,
                0.012,
                0.06,
                wood,
                axis="x" if dx else "y",
            )
        )
    if rng.random() < 0.6:
        parts.append(box("coat", -0.17, 0.04, h - 0.95, 0.17, 0.16, h - 0.17, tone(rng, FABRICS)))
    return FurnitureModel("coat_rack", variant, parts)


def washing_machine(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, d, h = 0.6, draw(rng, 0.55, 0.62), draw(rng, 0.84, 0.88)
    white = tone(rng, [CERAMIC, (0.85, 0.86, 0.88)], 0.02)
    hw, hd = w / 2, d / 2
    return FurnitureModel(
        "washing_machine",
        variant,
        [
            box("body", -hw, -hd, 0.0, hw, hd, h, white),
            box("panel", -hw, hd, h - 0.14, hw, hd + 0.01, h - 0.02, shade(white, 0.9)),
            cyl("door", 0.0, hd + 0.015, h * 0.45, 0.19, 0.015, (0.3, 0.35, 0.4, 1.0), axis="y"),
        ],
    )


V2_BUILDERS: dict[str, Builder] = {
    "armchair": armchair,
    "bench": bench,
    "stool": stool,
    "picture_frame": picture_frame,
    "mirror": mirror,
    "vase": vase,
    "books": books,
    "trash_can": trash_can,
    "coat_rack": coat_rack,
    "washing_machine": washing_machine,
}
