"""Generator v1's furniture catalogue: the models of the goal categories and their companions,
varied in size, shape and colour per instance.

A model is plain data (a list of `Part`s, see `furniture_parts.py`); the MJCF writer turns parts
into geoms named `obj<id>_<category>_<part>`. A model placed against a wall looks into the room
(its front faces local +y).
"""

from __future__ import annotations

import numpy as np

from objnav_mj.scenes.furniture_parts import (
    CERAMIC,
    COVERS,
    FABRICS,
    GREENS,
    LAMPSHADE_MATERIAL,
    METALS,
    MIRROR_MATERIAL,
    PAINTS,
    POTS,
    RGBA,
    RUGS,
    SCREEN_MATERIAL,
    STONE,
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


def chair(rng: np.random.Generator, variant: str = "dining") -> FurnitureModel:
    if variant == "arm":
        w, d = draw(rng, 0.75, 0.9), draw(rng, 0.75, 0.88)
        fab = tone(rng, FABRICS)
        hw, hd = w / 2, d / 2
        arm_w = draw(rng, 0.10, 0.16)
        parts = [
            box("base", -hw, -hd, 0.06, hw, hd, 0.40, fab),
            box(
                "seat", -hw + arm_w, -hd + 0.18, 0.40, hw - arm_w, hd - 0.02, 0.47, shade(fab, 1.1)
            ),
            box("back", -hw, -hd, 0.40, hw, -hd + 0.18, draw(rng, 0.85, 1.0), shade(fab, 0.9)),
            box("arm0", -hw, -hd + 0.18, 0.40, -hw + arm_w, hd, 0.62, fab),
            box("arm1", hw - arm_w, -hd + 0.18, 0.40, hw, hd, 0.62, fab),
        ]
        parts += legs("leg", hw, hd, 0.06, 0.025, tone(rng, WOODS), round_legs=True)
        return FurnitureModel("chair", variant, parts)
    if variant == "office":
        w = draw(rng, 0.5, 0.6)
        hw = w / 2
        col = tone(rng, [(0.12, 0.12, 0.14), (0.25, 0.3, 0.45), (0.45, 0.12, 0.12)])
        metal = tone(rng, METALS)
        seat_z = draw(rng, 0.45, 0.5)
        return FurnitureModel(
            "chair",
            variant,
            [
                cyl("base", 0, 0, 0.03, hw, 0.03, metal),
                cyl("column", 0, 0, seat_z / 2, 0.03, seat_z / 2, metal),
                box("seat", -hw, -hw, seat_z, hw, hw, seat_z + 0.08, col),
                box(
                    "back", -hw + 0.03, -hw, seat_z + 0.12, hw - 0.03, -hw + 0.07, seat_z + 0.6, col
                ),
                box("backpost", -0.03, -hw, seat_z + 0.05, 0.03, -hw + 0.04, seat_z + 0.14, metal),
            ],
        )
    w, d = draw(rng, 0.42, 0.50), draw(rng, 0.44, 0.52)
    hw, hd = w / 2, d / 2
    seat_z = draw(rng, 0.43, 0.48)
    wood = tone(rng, WOODS)
    seat_col = tone(rng, FABRICS) if rng.random() < 0.5 else shade(wood, 1.1)
    back_top = seat_z + draw(rng, 0.38, 0.50)
    parts = [box("seat", -hw, -hd, seat_z - 0.05, hw, hd, seat_z, seat_col)]
    parts += legs("leg", hw, hd, seat_z - 0.05, 0.02, wood, round_legs=bool(rng.random() < 0.5))
    if rng.random() < 0.5:
        parts.append(box("back", -hw, -hd, seat_z, hw, -hd + 0.04, back_top, wood))
    else:
        parts.append(box("backpost0", -hw, -hd, seat_z, -hw + 0.04, -hd + 0.04, back_top, wood))
        parts.append(box("backpost1", hw - 0.04, -hd, seat_z, hw, -hd + 0.04, back_top, wood))
        parts.append(box("back", -hw, -hd, back_top - 0.16, hw, -hd + 0.035, back_top, seat_col))
    return FurnitureModel("chair", variant, parts)


def sofa(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, d = draw(rng, 1.6, 2.3), draw(rng, 0.82, 0.95)
    hw, hd = w / 2, d / 2
    fab = tone(rng, FABRICS)
    arm_w, back_d = draw(rng, 0.12, 0.22), draw(rng, 0.18, 0.25)
    seat_top, back_top, arm_top = draw(rng, 0.42, 0.47), draw(rng, 0.78, 0.9), draw(rng, 0.55, 0.65)
    parts = [
        box("base", -hw, -hd, 0.08, hw, hd, seat_top - 0.1, shade(fab, 0.85)),
        box("back", -hw, -hd, seat_top - 0.1, hw, -hd + back_d, back_top, fab),
        box("arm0", -hw, -hd + back_d, seat_top - 0.1, -hw + arm_w, hd, arm_top, fab),
        box("arm1", hw - arm_w, -hd + back_d, seat_top - 0.1, hw, hd, arm_top, fab),
    ]
    n_cush = 3 if w > 2.0 else 2
    span = (w - 2 * arm_w) / n_cush
    for k in range(n_cush):
        x0 = -hw + arm_w + k * span
        parts.append(
            box(
                f"cushion{k}",
                x0 + 0.01,
                -hd + back_d,
                seat_top - 0.1,
                x0 + span - 0.01,
                hd - 0.01,
                seat_top,
                shade(fab, 1.12),
            )
        )
    parts += legs("leg", hw, hd, 0.08, 0.025, tone(rng, WOODS), inset=0.02, round_legs=True)
    return FurnitureModel("sofa", variant, parts)


def bed(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w = float(rng.choice([0.95, 1.2, 1.45, 1.65, 1.85]))
    length = draw(rng, 2.05, 2.2)
    hw, hl = w / 2, length / 2
    wood = tone(rng, WOODS)
    sheet = tone(rng, [(0.95, 0.95, 0.93), (0.85, 0.88, 0.92), (0.93, 0.9, 0.82)], 0.02)
    cover = tone(rng, COVERS)
    frame_top = draw(rng, 0.25, 0.32)
    mat_top = frame_top + draw(rng, 0.18, 0.24)
    head_top = draw(rng, 0.95, 1.25)
    parts = [
        box("frame", -hw, -hl + 0.06, 0.05, hw, hl, frame_top, wood),
        box("headboard", -hw - 0.02, -hl, 0.0, hw + 0.02, -hl + 0.06, head_top, shade(wood, 0.9)),
        box("mattress", -hw + 0.03, -hl + 0.08, frame_top, hw - 0.03, hl - 0.03, mat_top, sheet),
        box(
            "blanket",
            -hw + 0.01,
            -hl + 0.7,
            mat_top - 0.08,
            hw - 0.01,
            hl - 0.01,
            mat_top + 0.03,
            cover,
        ),
    ]
    parts += legs("leg", hw, hl, 0.05, 0.03, wood, round_legs=False)
    n_pillows = 1 if w < 1.3 else 2
    pw = (w - 0.2) / n_pillows / 2
    for k in range(n_pillows):
        x = -hw + 0.1 + pw * (2 * k + 1)
        parts.append(
            Part(
                f"pillow{k}",
                "ellipsoid",
                (x, -hl + 0.3, mat_top + 0.05),
                (pw - 0.03, 0.17, 0.07),
                sheet,
            )
        )
    if rng.random() < 0.4:
        parts.append(box("footboard", -hw, hl - 0.05, 0.0, hw, hl, mat_top + 0.08, wood))
    return FurnitureModel("bed", variant, parts)


def toilet(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    white = tone(rng, [CERAMIC], 0.02)
    seat = white if rng.random() < 0.6 else tone(rng, [(0.2, 0.2, 0.2), (0.6, 0.45, 0.3)])
    tw, td = draw(rng, 0.36, 0.44), draw(rng, 0.16, 0.2)
    bowl_r = draw(rng, 0.17, 0.2)
    by = -0.33 + td + bowl_r
    return FurnitureModel(
        "toilet",
        variant,
        [
            box("tank", -tw / 2, -0.33, 0.38, tw / 2, -0.33 + td, draw(rng, 0.74, 0.82), white),
            box("tanklid", -tw / 2 - 0.01, -0.34, 0.78, tw / 2 + 0.01, -0.32 + td, 0.8, white),
            box("base", -0.11, -0.33 + td - 0.05, 0.0, 0.11, by + 0.1, 0.3, white),
            Part("bowl", "ellipsoid", (0.0, by, 0.3), (bowl_r, bowl_r * 1.2, 0.12), white),
            cyl("seat", 0.0, by, 0.41, bowl_r + 0.01, 0.012, seat),
        ],
    )


def tv_monitor(rng: np.random.Generator, variant: str = "tv") -> FurnitureModel:
    if variant == "monitor":
        w = draw(rng, 0.5, 0.65)
    else:
        w = draw(rng, 0.85, 1.3)
    h = w * 9 / 16
    hw = w / 2
    bez = tone(rng, [(0.05, 0.05, 0.06), (0.2, 0.2, 0.22), (0.8, 0.8, 0.82)], 0.02)
    z0 = 0.06 if variant == "tv" else 0.12
    screen = tone(rng, [(0.35, 0.55, 0.8), (0.55, 0.7, 0.85), (0.3, 0.6, 0.55)], 0.05)
    return FurnitureModel(
        "tv_monitor",
        variant,
        [
            box("foot", -hw * 0.4, -0.11, 0.0, hw * 0.4, 0.11, 0.02, bez),
            box("neck", -0.03, -0.03, 0.02, 0.03, 0.0, z0 + 0.05, bez),
            box("bezel", -hw, -0.03, z0, hw, 0.01, z0 + h, bez),
            box(
                "screen",
                -hw + 0.02,
                0.01,
                z0 + 0.02,
                hw - 0.02,
                0.016,
                z0 + h - 0.02,
                screen,
                material=SCREEN_MATERIAL,
            ),
        ],
    )


def plant(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    if variant == "small":  # a pot plant on a table or shelf (generator v2)
        return _small_plant(rng)
    pot_r, pot_h = draw(rng, 0.12, 0.2), draw(rng, 0.22, 0.4)
    pot = tone(rng, POTS)
    green = tone(rng, GREENS, 0.05)
    parts = [
        cyl("pot", 0, 0, pot_h / 2, pot_r, pot_h / 2, pot),
        cyl("soil", 0, 0, pot_h, pot_r * 0.9, 0.01, (0.25, 0.17, 0.1, 1.0)),
    ]
    style = int(rng.integers(3))
    top = pot_h + draw(rng, 0.35, 1.0)
    if style == 0:  # bush: a few spheres
        for k in range(int(rng.integers(3, 5))):
            r = draw(rng, 0.14, 0.24)
            ang = 2 * np.pi * k / 4 + rng.uniform(-0.3, 0.3)
            off = min(pot_r, 0.12)
            parts.append(
                Part(
                    f"leaves{k}",
                    "sphere",
                    (
                        round(off * np.cos(ang), 3),
                        round(off * np.sin(ang), 3),
                        round(pot_h + r + rng.uniform(0.0, 0.25), 3),
                    ),
                    (r,),
                    shade(green, float(rng.uniform(0.85, 1.15))),
                )
            )
    else:  # tree or tall: stem and ellipsoid crowns
        parts.append(
            cyl("stem", 0, 0, (pot_h + top) / 2, 0.02, (top - pot_h) / 2, (0.35, 0.25, 0.15, 1.0))
        )
        n = 1 if style == 1 else 3
        for k in range(n):
            r = draw(rng, 0.2, 0.32) if n == 1 else draw(rng, 0.14, 0.22)
            z = top - k * 0.25 if n > 1 else top
            parts.append(
                Part(
                    f"leaves{k}",
                    "ellipsoid",
                    (0.0, 0.0, round(z, 3)),
                    (r, r, round(r * 1.3, 3)),
                    shade(green, 1.0 - 0.1 * k),
                )
            )
    return FurnitureModel("plant", variant, parts)


def _pot_profile(r: float, h: float) -> list[tuple[float, float]]:
    """A flower pot: tapered body under a rim."""
    return [(r * 0.7, 0.0), (r * 0.92, h * 0.8), (r, h * 0.8), (r, h)]


def _small_plant(rng: np.random.Generator) -> FurnitureModel:
    pot_r, pot_h = draw(rng, 0.06, 0.09), draw(rng, 0.08, 0.14)
    green = tone(rng, GREENS, 0.05)
    parts = [
        lathe("pot", 0.0, 0.0, 0.0, _pot_profile(pot_r, pot_h), tone(rng, POTS)),
        cyl("soil", 0, 0, pot_h, pot_r * 0.9, 0.005, (0.25, 0.17, 0.1, 1.0)),
    ]
    for k in range(int(rng.integers(1, 3))):
        r = draw(rng, 0.07, 0.11)
        dx = round((k - 0.5) * 0.05, 3) if k else 0.0
        parts.append(
            Part(
                f"leaves{k}",
                "sphere",
                (dx, 0.0, round(pot_h + r * 0.8, 3)),
                (r,),
                shade(green, 1.0 - 0.1 * k),
            )
        )
    return FurnitureModel("plant", "small", parts)


def table(rng: np.random.Generator, variant: str = "dining") -> FurnitureModel:
    wood = tone(rng, WOODS)
    if variant == "coffee":
        w, d, h = draw(rng, 0.9, 1.2), draw(rng, 0.5, 0.65), draw(rng, 0.38, 0.45)
    elif variant == "small":
        w, d, h = draw(rng, 0.8, 1.0), draw(rng, 0.6, 0.75), draw(rng, 0.74, 0.77)
    else:
        w, d, h = draw(rng, 1.2, 1.8), draw(rng, 0.8, 0.95), draw(rng, 0.74, 0.77)
    hw, hd = w / 2, d / 2
    top_t = draw(rng, 0.03, 0.05)
    parts = [box("top", -hw, -hd, h - top_t, hw, hd, h, wood)]
    if variant != "coffee" and rng.random() < 0.25:
        parts.append(cyl("pedestal", 0, 0, (h - top_t) / 2, 0.06, (h - top_t) / 2, wood))
        parts.append(box("foot", -hw * 0.5, -hd * 0.5, 0, hw * 0.5, hd * 0.5, 0.04, wood))
    else:
        parts += legs(
            "leg",
            hw,
            hd,
            h - top_t,
            0.025,
            shade(wood, 0.85),
            inset=0.03,
            round_legs=bool(rng.random() < 0.5),
        )
    if variant == "coffee" and rng.random() < 0.5:
        parts.append(box("shelf", -hw + 0.06, -hd + 0.06, 0.1, hw - 0.06, hd - 0.06, 0.12, wood))
    return FurnitureModel("table", variant, parts)


def _fronted_box(
    category: str,
    variant: str,
    rng: np.random.Generator,
    w: float,
    d: float,
    h: float,
    body: RGBA,
    n_doors: int,
    plinth: float = 0.06,
    top: RGBA | None = None,
    handle: RGBA | None = None,
) -> FurnitureModel:
    """A cabinet-like box with door panels and handles on its front (+y) face."""
    hw, hd = w / 2, d / 2
    handle = handle or tone(rng, METALS)
    parts = [
        box("plinth", -hw + 0.03, -hd, 0.0, hw - 0.03, hd - 0.04, plinth, shade(body, 0.6)),
        box("body", -hw, -hd, plinth, hw, hd - 0.02, h - (0.03 if top else 0.0), body),
    ]
    if top is not None:
        parts.append(box("top", -hw, -hd, h - 0.03, hw, hd + 0.01, h, top))
    span = w / n_doors
    front = shade(body, 1.06)
    for k in range(n_doors):
        x0 = -hw + k * span
        parts.append(
            box(
                f"door{k}",
                x0 + 0.01,
                hd - 0.02,
                plinth + 0.01,
                x0 + span - 0.01,
                hd,
                h - 0.04,
                front,
            )
        )
        hx = x0 + span - 0.06 if k % 2 == 0 else x0 + 0.06
        parts.append(
            box(f"handle{k}", hx - 0.01, hd, h - 0.2, hx + 0.01, hd + 0.02, h - 0.1, handle)
        )
    return FurnitureModel(category, variant, parts)


def cabinet(rng: np.random.Generator, variant: str = "storage") -> FurnitureModel:
    body = tone(rng, WOODS + PAINTS)
    if variant == "tv_stand":
        w, d, h = draw(rng, 1.2, 1.8), draw(rng, 0.4, 0.46), draw(rng, 0.42, 0.55)
        return _fronted_box("cabinet", variant, rng, w, d, h, body, 2 if w < 1.5 else 3, 0.05)
    if variant == "dresser":
        w, d, h = draw(rng, 0.9, 1.3), draw(rng, 0.45, 0.52), draw(rng, 0.8, 0.95)
        return _fronted_box("cabinet", variant, rng, w, d, h, body, 2, 0.06)
    if variant == "bathroom":
        w, d, h = draw(rng, 0.5, 0.8), draw(rng, 0.35, 0.45), draw(rng, 0.8, 0.9)
        return _fronted_box("cabinet", variant, rng, w, d, h, tone(rng, PAINTS), 2, 0.08)
    w, d, h = draw(rng, 0.7, 1.2), draw(rng, 0.4, 0.5), draw(rng, 0.85, 1.1)
    return _fronted_box("cabinet", variant, rng, w, d, h, body, 2, 0.06)


def counter(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w = round(0.6 * int(rng.integers(2, 5)), 2)
    body = tone(rng, PAINTS + WOODS[:3])
    model = _fronted_box(
        "counter", variant, rng, w, 0.62, 0.91, body, int(w / 0.6), 0.1, top=tone(rng, STONE)
    )
    if rng.random() < 0.7:  # wall cupboards above the worktop
        hw, hd = w / 2, 0.31
        z0, z1 = draw(rng, 1.45, 1.55), draw(rng, 2.05, 2.2)
        model.parts += [
            box("upper", -hw, -hd, z0, hw, -hd + 0.33, z1, body),
            box(
                "upperfront",
                -hw + 0.01,
                -hd + 0.33,
                z0 + 0.01,
                hw - 0.01,
                -hd + 0.35,
                z1 - 0.01,
                shade(body, 1.08),
            ),
        ]
    return model


def sink(rng: np.random.Generator, variant: str = "kitchen") -> FurnitureModel:
    metal = tone(rng, METALS[:2])
    if variant == "kitchen":
        model = _fronted_box(
            "sink", variant, rng, 0.8, 0.62, 0.91, tone(rng, PAINTS), 2, 0.1, top=tone(rng, STONE)
        )
        model.parts += [
            box("basin", -0.28, -0.2, 0.84, 0.28, 0.2, 0.912, shade(metal, 0.8)),
            cyl("faucet", 0.0, -0.26, 1.0, 0.015, 0.09, metal),
            cyl("spout", 0.0, -0.19, 1.08, 0.012, 0.07, metal, axis="y"),
        ]
        return model
    white = tone(rng, [CERAMIC], 0.02)
    w = draw(rng, 0.5, 0.65)
    return FurnitureModel(
        "sink",
        variant,
        [
            cyl("pedestal", 0, -0.05, 0.4, 0.08, 0.4, white),
            box("basin", -w / 2, -0.22, 0.78, w / 2, 0.22, 0.88, white),
            box("bowl", -w / 2 + 0.06, -0.12, 0.84, w / 2 - 0.06, 0.16, 0.882, shade(white, 0.85)),
            cyl("faucet", 0.0, -0.18, 0.94, 0.014, 0.06, metal),
            box(
                "mirror",
                -w / 2,
                -0.24,
                1.15,
                w / 2,
                -0.22,
                1.7,
                (0.75, 0.82, 0.88, 1.0),
                material=MIRROR_MATERIAL,
            ),
        ],
    )


def bathtub(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, d, h = draw(rng, 1.5, 1.75), draw(rng, 0.7, 0.8), draw(rng, 0.5, 0.58)
    hw, hd = w / 2, d / 2
    white = tone(rng, [CERAMIC], 0.02)
    metal = tone(rng, METALS[:2])
    return FurnitureModel(
        "bathtub",
        variant,
        [
            box("shell", -hw, -hd, 0.0, hw, hd, h - 0.04, white),
            box("rim", -hw, -hd, h - 0.04, hw, hd, h, shade(white, 1.02)),
            box(
                "water",
                -hw + 0.08,
                -hd + 0.08,
                h - 0.1,
                hw - 0.08,
                hd - 0.08,
                h + 0.003,
                (0.55, 0.72, 0.85, 1.0),
            ),
            cyl("faucet", -hw + 0.06, -hd + 0.04, h + 0.08, 0.015, 0.08, metal),
            cyl("spout", -hw + 0.06, -hd + 0.1, h + 0.15, 0.012, 0.06, metal, axis="y"),
        ],
    )


def shower(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    s = draw(rng, 0.85, 1.0)
    hs = s / 2
    metal = tone(rng, METALS[:2])
    glass = (0.75, 0.88, 0.92, 0.35)
    return FurnitureModel(
        "shower",
        variant,
        [
            box("tray", -hs, -hs, 0.0, hs, hs, 0.07, tone(rng, [CERAMIC], 0.02)),
            box("glass0", -hs, hs - 0.02, 0.07, hs, hs, 2.0, glass),
            box("glass1", hs - 0.02, -hs, 0.07, hs, hs - 0.02, 2.0, glass),
            cyl("pipe", -hs + 0.05, -hs + 0.05, 1.05, 0.015, 0.95, metal),
            cyl("head", -hs + 0.15, -hs + 0.15, 1.95, 0.09, 0.015, metal),
        ],
    )


def refrigerator(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, d, h = draw(rng, 0.6, 0.85), draw(rng, 0.62, 0.7), draw(rng, 1.7, 1.95)
    hw, hd = w / 2, d / 2
    body = tone(rng, [(0.93, 0.93, 0.93), (0.72, 0.73, 0.75), (0.15, 0.15, 0.17)], 0.02)
    split = round(h * draw(rng, 0.6, 0.68), 3)
    handle = tone(rng, METALS)
    return FurnitureModel(
        "refrigerator",
        variant,
        [
            box("body", -hw, -hd, 0.0, hw, hd - 0.02, h, body),
            box(
                "door0",
                -hw + 0.005,
                hd - 0.02,
                0.03,
                hw - 0.005,
                hd,
                split - 0.01,
                shade(body, 1.04),
            ),
            box(
                "door1",
                -hw + 0.005,
                hd - 0.02,
                split + 0.01,
                hw - 0.005,
                hd,
                h - 0.01,
                shade(body, 1.04),
            ),
            box("handle0", hw - 0.07, hd, split - 0.5, hw - 0.05, hd + 0.04, split - 0.1, handle),
            box("handle1", hw - 0.07, hd, split + 0.05, hw - 0.05, hd + 0.04, split + 0.3, handle),
        ],
    )


def stove(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w = float(rng.choice([0.6, 0.75, 0.9]))
    hw, hd = w / 2, 0.31
    body = tone(rng, [(0.92, 0.92, 0.9), (0.7, 0.71, 0.73), (0.2, 0.2, 0.22)], 0.02)
    black = (0.06, 0.06, 0.07, 1.0)
    parts = [
        box("body", -hw, -hd, 0.0, hw, hd, 0.88, body),
        box("hob", -hw, -hd, 0.88, hw, hd, 0.9, black),
        box("window", -hw + 0.08, hd, 0.2, hw - 0.08, hd + 0.01, 0.6, (0.12, 0.12, 0.14, 1.0)),
        box("knobs", -hw + 0.05, hd, 0.75, hw - 0.05, hd + 0.025, 0.82, shade(body, 0.8)),
    ]
    for k, (sx, sy) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
        parts.append(
            cyl(
                f"burner{k}",
                sx * hw * 0.5,
                sy * 0.14,
                0.905,
                0.08 if k % 2 else 0.06,
                0.006,
                (0.3, 0.3, 0.32, 1.0),
            )
        )
    if rng.random() < 0.6:  # extractor hood and its chimney
        metal = tone(rng, METALS[:2])
        parts += [
            box("hood", -hw, -hd, 1.5, hw, -hd + 0.45, 1.62, metal),
            box("chimney", -0.13, -hd, 1.62, 0.13, -hd + 0.25, 2.5, metal),
        ]
    return FurnitureModel("stove", variant, parts)


def wardrobe(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, d, h = draw(rng, 0.9, 1.6), draw(rng, 0.55, 0.62), draw(rng, 1.9, 2.15)
    return _fronted_box("wardrobe", variant, rng, w, d, h, tone(rng, WOODS + PAINTS), 2, 0.06)


def desk(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, d, h = draw(rng, 1.1, 1.5), draw(rng, 0.6, 0.72), draw(rng, 0.73, 0.76)
    hw, hd = w / 2, d / 2
    wood = tone(rng, WOODS + PAINTS[:2])
    side = shade(wood, 0.85)
    return FurnitureModel(
        "desk",
        variant,
        [
            box("top", -hw, -hd, h - 0.03, hw, hd, h, wood),
            box("side0", -hw, -hd, 0.0, -hw + 0.03, hd - 0.03, h - 0.03, side),
            box("drawers", hw - 0.42, -hd, 0.0, hw, hd - 0.03, h - 0.03, side),
            box(
                "drawerfront",
                hw - 0.4,
                hd - 0.03,
                h - 0.2,
                hw - 0.02,
                hd - 0.01,
                h - 0.05,
                shade(wood, 1.1),
            ),
            box("modesty", -hw + 0.03, -hd, 0.35, hw - 0.42, -hd + 0.02, h - 0.03, side),
        ],
    )


def shelf(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, d, h = draw(rng, 0.7, 1.2), draw(rng, 0.3, 0.38), draw(rng, 1.2, 2.0)
    hw, hd = w / 2, d / 2
    wood = tone(rng, WOODS + PAINTS[:3])
    parts = [
        box("back", -hw, -hd, 0.0, hw, -hd + 0.02, h, shade(wood, 0.8)),
        box("side0", -hw, -hd, 0.0, -hw + 0.025, hd, h, wood),
        box("side1", hw - 0.025, -hd, 0.0, hw, hd, h, wood),
    ]
    n = max(2, int(h / 0.4))
    gap = h / n
    for k in range(n + 1):
        z = min(k * gap, h - 0.025)
        parts.append(box(f"board{k}", -hw + 0.025, -hd + 0.02, z, hw - 0.025, hd, z + 0.025, wood))
        if k < n and rng.random() < 0.8:
            fill = draw(rng, 0.4, 0.9) * (w - 0.06)
            x0 = -hw + 0.03 + draw(rng, 0.0, w - 0.06 - fill)
            parts.append(
                box(
                    f"books{k}",
                    x0,
                    -hd + 0.03,
                    z + 0.025,
                    x0 + fill,
                    hd - 0.04,
                    z + 0.025 + min(gap - 0.05, draw(rng, 0.18, 0.3)),
                    tone(rng, FABRICS + RUGS, 0.08),
                )
            )
    return FurnitureModel("shelf", variant, parts)


def nightstand(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    w, d, h = draw(rng, 0.4, 0.55), draw(rng, 0.35, 0.45), draw(rng, 0.5, 0.62)
    hw, hd = w / 2, d / 2
    wood = tone(rng, WOODS + PAINTS)
    return FurnitureModel(
        "nightstand",
        variant,
        [
            box("body", -hw, -hd, 0.04, hw, hd - 0.02, h, wood),
            box(
                "drawer",
                -hw + 0.02,
                hd - 0.02,
                h - 0.18,
                hw - 0.02,
                hd,
                h - 0.03,
                shade(wood, 1.1),
            ),
            box("handle", -0.05, hd, h - 0.12, 0.05, hd + 0.015, h - 0.1, tone(rng, METALS)),
            *legs("leg", hw, hd - 0.02, 0.04, 0.02, shade(wood, 0.7)),
        ],
    )


def lamp(rng: np.random.Generator, variant: str = "floor") -> FurnitureModel:
    metal = tone(rng, METALS + [(0.7, 0.55, 0.3)])
    shade_col = tone(rng, [(0.98, 0.95, 0.85), (0.95, 0.9, 0.8), (0.9, 0.92, 0.95)], 0.02)
    if variant == "table":
        h, r = draw(rng, 0.35, 0.5), draw(rng, 0.1, 0.15)
        base_r = 0.07
    else:
        h, r = draw(rng, 1.4, 1.7), draw(rng, 0.17, 0.24)
        base_r = 0.14
    return FurnitureModel(
        "lamp",
        variant,
        [
            cyl("base", 0, 0, 0.015, base_r, 0.015, metal),
            cyl("pole", 0, 0, h / 2, 0.012, h / 2 - 0.02, metal),
            cyl(
                "shade",
                0,
                0,
                h - 0.05,
                r,
                0.11 if variant != "table" else 0.07,
                shade_col,
                material=LAMPSHADE_MATERIAL,
            ),
        ],
    )


def rug(rng: np.random.Generator, variant: str = "") -> FurnitureModel:
    if variant == "mat":  # bath mat
        w, d = draw(rng, 0.5, 0.8), draw(rng, 0.4, 0.55)
    else:
        w, d = draw(rng, 1.4, 2.4), draw(rng, 1.0, 1.7)
    col = tone(rng, RUGS)
    parts = [box("base", -w / 2, -d / 2, 0.0, w / 2, d / 2, 0.004, col)]
    if variant != "mat" and rng.random() < 0.6:
        parts.append(
            box(
                "pattern",
                -w / 2 + 0.15,
                -d / 2 + 0.15,
                0.004,
                w / 2 - 0.15,
                d / 2 - 0.15,
                0.006,
                shade(col, 1.3),
            )
        )
    return FurnitureModel("rug", variant, parts, collide=False)


V1_BUILDERS: dict[str, Builder] = {
    "chair": chair,
    "sofa": sofa,
    "bed": bed,
    "toilet": toilet,
    "tv_monitor": tv_monitor,
    "plant": plant,
    "table": table,
    "cabinet": cabinet,
    "counter": counter,
    "sink": sink,
    "bathtub": bathtub,
    "shower": shower,
    "refrigerator": refrigerator,
    "stove": stove,
    "wardrobe": wardrobe,
    "desk": desk,
    "shelf": shelf,
    "nightstand": nightstand,
    "lamp": lamp,
    "rug": rug,
}
