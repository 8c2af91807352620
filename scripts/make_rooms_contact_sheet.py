"""Contact sheet docs/rooms.png: egocentric frames of every room type from generated houses.

Each tile is a 640x480 agent-camera frame (0.88 m, HFOV 79 deg) scaled down, labelled with the
room type and the target categories visible in it (read from the segmentation render, so the
labels also exercise the geom tagging).  Usage:

    MUJOCO_GL=egl python scripts/make_rooms_contact_sheet.py --out docs/rooms.png
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from objnav_mj.gl import select_gl_backend

select_gl_backend()  # before mujoco is imported

from objnav_mj.scenes.furniture import TARGET_CATEGORIES  # noqa: E402
from objnav_mj.scenes.generate import write_house  # noqa: E402
from objnav_mj.scenes.metadata import load_metadata  # noqa: E402
from objnav_mj.scenes.show import EgoRenderer, room_views  # noqa: E402
from objnav_mj.scenes.validate import load_model  # noqa: E402

ROOM_ORDER = ["living_room", "kitchen", "dining_room", "bedroom", "bathroom", "office", "corridor"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("docs/rooms.png"))
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 5, 7])
    ap.add_argument("--per-type", type=int, default=2)
    ap.add_argument("--tile", type=int, default=480, help="tile width in pixels")
    args = ap.parse_args()

    tiles: dict[str, list[Image.Image]] = {t: [] for t in ROOM_ORDER}
    with tempfile.TemporaryDirectory() as tmp:
        for seed in args.seeds:
            if all(len(v) >= args.per_type for v in tiles.values()):
                break
            xml = write_house(seed, Path(tmp))
            model = load_model(xml)
            meta = load_metadata(xml.with_suffix(".json"))
            ego = EgoRenderer(model)
            for view in room_views(model, meta, per_room=1, rng=np.random.default_rng(seed)):
                if len(tiles[view.room_type]) >= args.per_type:
                    continue
                frame = Image.fromarray(ego.render(view.x, view.y, view.heading))
                seen = [c for c in ego.visible_categories(view.x, view.y, view.heading)
                        if c in TARGET_CATEGORIES]
                label = f"{view.room_type.replace('_', ' ')} (house {seed})"
                if seen:
                    label += ": " + ", ".join(k.replace("_", " ") for k in seen)
                th = int(args.tile * 3 / 4)
                tile = frame.resize((args.tile, th), Image.Resampling.LANCZOS)
                draw = ImageDraw.Draw(tile)
                font = ImageFont.load_default(size=18)
                draw.rectangle([0, 0, args.tile, 26], fill=(0, 0, 0))
                draw.text((6, 3), label, fill=(255, 255, 255), font=font)
                tiles[view.room_type].append(tile)
            ego.close()
    ordered = [t for rt in ROOM_ORDER for t in tiles[rt]]
    cols = 4
    rows = math.ceil(len(ordered) / cols)
    tw, th = args.tile, int(args.tile * 3 / 4)
    sheet = Image.new("RGB", (cols * tw, rows * th), (20, 20, 20))
    for i, tile in enumerate(ordered):
        sheet.paste(tile, ((i % cols) * tw, (i // cols) * th))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(args.out, optimize=True)
    print(f"wrote {args.out} ({len(ordered)} frames)")


if __name__ == "__main__":
    main()
