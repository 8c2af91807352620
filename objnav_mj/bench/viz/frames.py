"""One video frame: egocentric RGB | the map the VLM saw | the VLM's answer and the step's facts.

Panels (left to right, all PANEL_H pixels high): the re-rendered RGB the agent acted on (a
caption strip on top: step, the storey the agent is on in runs that record storeys, target
pixels), the VLM map image scaled to a square (nearest neighbour, so cells stay
crisp), and a text panel: step, action, mode, the VLM's room / can-be-found / found /
recommended action, the four action scores as bars, detections, ground truth (target pixels,
distance to goal, collision) and the start of the response text.
"""

from __future__ import annotations

import os
import textwrap
from functools import lru_cache
from typing import Any

import numpy as np

from objnav_mj.bench.viz.replay import ReplayFrame
from objnav_mj.constants import SCORE_KEYS

PANEL_H = 480
TEXT_W = 416
CAPTION_H = 24
BG = (250, 250, 250)
INK = (20, 20, 20)
MUTED = (110, 110, 110)
GOOD = (30, 140, 60)
BAD = (200, 40, 40)
BAR = (60, 110, 200)


@lru_cache(maxsize=8)
def font(size: int, bold: bool = False) -> Any:  # noqa: ANN401 - PIL font
    """DejaVu Sans from matplotlib's data (always installed with it), or PIL's default."""
    from PIL import ImageFont

    try:
        import matplotlib

        name = "DejaVuSans-Bold.ttf" if bold else "DejaVuSans.ttf"
        return ImageFont.truetype(os.path.join(matplotlib.get_data_path(), "fonts/ttf", name), size)
    except (ImportError, OSError):
        return ImageFont.load_default(size=size)


def _yes_no(value: object) -> str:
    return "?" if value is None else ("yes" if value else "no")


def rgb_panel(frame: ReplayFrame, width: int) -> np.ndarray:
    """The egocentric RGB scaled to PANEL_H high, with a caption strip on top."""
    from PIL import Image, ImageDraw

    img = Image.fromarray(frame.rgb)
    if img.height != PANEL_H:
        img = img.resize((width, PANEL_H), Image.Resampling.BILINEAR)
    draw = ImageDraw.Draw(img)
    draw.rectangle((0, 0, img.width, CAPTION_H), fill=(0, 0, 0))
    draw.text((6, 4), rgb_caption(frame), fill=(255, 255, 255), font=font(14))
    return np.asarray(img)


def rgb_caption(frame: ReplayFrame) -> str:
    """The RGB panel's caption: step, the storey the agent is on (runs with storeys), target
    pixels."""
    tp = frame.info.get("target_pixels", 0)
    storey = "" if frame.storey is None else f"   storey {frame.storey}"
    return f"egocentric RGB  step {frame.step}{storey}   target pixels {tp}"


def map_panel(frame: ReplayFrame) -> np.ndarray:
    """The map image square, PANEL_H x PANEL_H, captioned with whether the VLM was shown it."""
    from PIL import Image, ImageDraw

    img = Image.fromarray(frame.map_image).resize((PANEL_H, PANEL_H), Image.Resampling.NEAREST)
    draw = ImageDraw.Draw(img)
    draw.rectangle((0, 0, PANEL_H, CAPTION_H), fill=(0, 0, 0))
    if frame.exchange is not None and frame.exchange.get("with_map", True):
        caption = "map the VLM saw"
        if frame.map_matches is not None:
            caption += "  (replay == sent)" if frame.map_matches else "  (replay differs!)"
    else:
        caption = "agent's map (not sent to a VLM)"
    draw.text((6, 4), caption, fill=(255, 255, 255), font=font(14))
    return np.asarray(img)


def text_lines(frame: ReplayFrame, n_steps: int) -> list[tuple[str, tuple[int, int, int], bool]]:
    """(text, colour, bold) lines of the text panel above the score bars."""
    r, ex = frame.record, frame.exchange
    mode = f"mode {r.get('mode')}"
    if r.get("num_frontiers") is not None:
        mode += f"   frontiers {r['num_frontiers']}"
    lines: list[tuple[str, tuple[int, int, int], bool]] = [
        (f"step {frame.step + 1}/{n_steps}   action {r.get('action')}", INK, True),
        (mode, INK, False),
    ]
    wp = r.get("waypoint")
    if wp is not None:
        value = r.get("waypoint_value")
        text = f"waypoint ({float(wp[0]):.2f}, {float(wp[1]):.2f}) m, agent frame"
        lines.append((text + ("" if value is None else f", value {float(value):.2f}"), INK, False))
    if r.get("stuck"):
        lines.append((f"stuck: {r.get('stuck_reason')}", BAD, False))
    if ex is None:
        lines.append(("no VLM call this step", MUTED, False))
    else:
        p = ex.get("parsed") or {}
        lines.append((f"VLM ({ex.get('model') or ex.get('backend')})", INK, True))
        lines.append((f"room: {p.get('room_type') or '?'}", INK, False))
        lines.append(
            (
                f"can be found: {_yes_no(p.get('can_be_found'))}   "
                f"found: {_yes_no(p.get('found'))}",
                GOOD if p.get("found") else INK,
                False,
            )
        )
        lines.append((f"recommended: {p.get('recommended_action') or '?'}", INK, False))
        if ex.get("error"):
            lines.append((f"error: {ex['error']}", BAD, False))
        elif not p.get("ok", True) or p.get("fallback_used"):
            lines.append(("answer not parsed: fallback scores", BAD, False))
    return lines


def text_panel(frame: ReplayFrame, n_steps: int) -> np.ndarray:
    """The right-hand panel: the step's decision, the VLM's answer, detections, ground truth."""
    from PIL import Image, ImageDraw

    img = Image.new("RGB", (TEXT_W, PANEL_H), BG)
    draw = ImageDraw.Draw(img)
    y = 8
    for text, colour, bold in text_lines(frame, n_steps):
        draw.text((10, y), text, fill=colour, font=font(15, bold))
        y += 21
    ex = frame.exchange
    scores = ((ex or {}).get("parsed") or {}).get("scores") or {}
    if scores:
        y += 4
        for name in SCORE_KEYS:
            s = scores.get(name)
            draw.text((10, y), name.replace("_", " "), fill=INK, font=font(13))
            x0, x1 = 110, TEXT_W - 60
            draw.rectangle((x0, y + 3, x1, y + 15), outline=(200, 200, 200))
            if s is not None:
                draw.rectangle((x0, y + 3, x0 + int((x1 - x0) * float(s)), y + 15), fill=BAR)
            draw.text((x1 + 6, y), "-" if s is None else f"{float(s):.2f}", fill=INK, font=font(13))
            y += 19
    y += 6
    dets = frame.record.get("detections") or []
    draw.text((10, y), f"detections ({len(dets)})", fill=INK, font=font(13, True))
    y += 18
    for d in dets[:3]:
        text = (
            f"  {d.get('category')}  conf {float(d.get('confidence', 0)):.2f}  "
            f"{float(d.get('distance') or 0):.1f} m  {d.get('pixel_area')} px"
        )
        draw.text((10, y), text, fill=INK, font=font(12))
        y += 16
    y += 4
    info = frame.info
    dtg = info.get("distance_to_goal")
    truth = (
        f"ground truth: distance to goal {'-' if dtg is None else f'{float(dtg):.2f} m'}"
        f"{'   COLLIDED' if info.get('collided') else ''}"
    )
    draw.text((10, y), truth, fill=MUTED, font=font(12))
    y += 20
    response = str((ex or {}).get("response_text") or "")
    if response:
        draw.text((10, y), "response:", fill=INK, font=font(12, True))
        y += 16
        for para in response.splitlines():
            for line in textwrap.wrap(para, 58) or [""]:
                if y > PANEL_H - 16:
                    break
                draw.text((10, y), line, fill=MUTED, font=font(11))
                y += 14
    return np.asarray(img)


def compose_frame(frame: ReplayFrame, n_steps: int) -> np.ndarray:
    """The full video frame (PANEL_H x (RGB width + PANEL_H + TEXT_W) x 3)."""
    h, w = frame.rgb.shape[:2]
    width = int(round(w * PANEL_H / h))
    width -= width % 16  # H.264 macro blocks: keep the frame width a multiple of 16
    panels = [rgb_panel(frame, width), map_panel(frame), text_panel(frame, n_steps)]
    return np.concatenate([p[:, :, :3] for p in panels], axis=1)


def outcome_banner(image: np.ndarray, record: dict[str, Any]) -> np.ndarray:
    """The last frame with the episode's outcome written across the top (held at the end)."""
    from PIL import Image, ImageDraw

    img = Image.fromarray(image)
    draw = ImageDraw.Draw(img)
    ok = bool(record.get("success"))
    text = "SUCCESS" if ok else f"FAILURE: {record.get('failure_mode') or 'untagged'}"
    text += f"   SPL {100 * float(record.get('spl', 0)):.1f}%"
    draw.rectangle((0, PANEL_H - 64, img.width, PANEL_H), fill=GOOD if ok else BAD)
    draw.text((12, PANEL_H - 58), text, fill=(255, 255, 255), font=font(22, True))
    reason = str(record.get("failure_reason") or "")
    if reason:
        draw.text((12, PANEL_H - 26), reason[:150], fill=(255, 255, 255), font=font(13))
    return np.asarray(img)
