"""The one place objnav_mj imports mujoco: GL backend chosen first, failures explained.

MuJoCo picks its GL backend from MUJOCO_GL at import time, and with a missing library the
import itself fails deep inside PyOpenGL; this turns that into a GLBackendError with a hint.
"""

from __future__ import annotations

from objnav_mj.gl import INSTALL_HINT, GLBackendError, select_gl_backend

BACKEND = select_gl_backend()

try:
    import mujoco
except (ImportError, AttributeError) as _exc:
    raise GLBackendError(
        f"cannot import mujoco with MUJOCO_GL={BACKEND!r}: {_exc}. {INSTALL_HINT}"
    ) from _exc

__all__ = ["BACKEND", "mujoco"]
