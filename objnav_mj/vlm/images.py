"""Image hashing and (de)coding for exchange logs and OpenAI-style data URLs."""

from __future__ import annotations

import base64
import binascii
import hashlib
import io

import numpy as np
from PIL import Image

from objnav_mj.vlm.base import VLMError


def image_sha256(image: np.ndarray) -> str:
    """Hash of the pixels and shape (independent of any file encoding)."""
    arr = np.ascontiguousarray(image, dtype=np.uint8)
    h = hashlib.sha256(str(arr.shape).encode())
    h.update(arr.tobytes())
    return h.hexdigest()


def encode_image(image: np.ndarray, fmt: str = "png") -> bytes:
    """uint8 HxWx3 RGB -> PNG or JPEG bytes (deterministic for the same pixels)."""
    arr = np.ascontiguousarray(image[..., :3], dtype=np.uint8)
    buf = io.BytesIO()
    if fmt == "jpeg":
        Image.fromarray(arr).save(buf, format="JPEG", quality=92)
    elif fmt == "png":
        Image.fromarray(arr).save(buf, format="PNG", compress_level=6)
    else:
        raise ValueError(f"image format {fmt!r} unknown; use 'png' or 'jpeg'")
    return buf.getvalue()


def to_data_url(image: np.ndarray, fmt: str = "png") -> str:
    """The `image_url.url` an OpenAI-compatible server accepts."""
    mime = "image/jpeg" if fmt == "jpeg" else "image/png"
    return f"data:{mime};base64," + base64.b64encode(encode_image(image, fmt)).decode("ascii")


def from_data_url(url: str) -> np.ndarray:
    """Decode a base64 data URL back to uint8 HxWx3 RGB; VLMError naming the problem if not."""
    if not url.startswith("data:") or ";base64," not in url:
        raise VLMError(f"image_url must be a base64 data URL, got {url[:40]!r}")
    try:
        raw = base64.b64decode(url.split(";base64,", 1)[1], validate=True)
        with Image.open(io.BytesIO(raw)) as img:
            return np.asarray(img.convert("RGB"), dtype=np.uint8)
    except (binascii.Error, OSError, ValueError) as exc:
        raise VLMError(f"image_url is not a decodable image: {exc}") from exc
