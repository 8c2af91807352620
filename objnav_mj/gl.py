"""Headless OpenGL backend selection for MuJoCo (EGL by default, OSMesa as fallback).

MuJoCo decides its GL backend from `MUJOCO_GL` when `mujoco` is first imported, and a missing
library otherwise surfaces as an obscure error deep inside PyOpenGL. This module picks a backend
that exists on the machine and turns a failure into a message saying what to install.

It also owns the one GL context of a process. MuJoCo's `GLContext.__del__` frees it when the
object is collected; at interpreter exit that happens after PyOpenGL's modules are torn down,
and OSMesa then prints `Exception ignored in: GLContext.__del__ ... ctypes.ArgumentError`. So
the context is reference counted (every renderer acquires and releases it: env `close()`,
worker shutdown) and freed by an `atexit` hook for whatever is still open at exit.

A GL driver does not survive `fork`: a child that touches the parent's context or display
waits for driver threads that exist only in the parent. So before every `os.fork` (gymnasium's
AsyncVectorEnv default, multiprocessing's `fork`) the renderers drop their GPU resources, the
context is freed and the EGL display terminated; parent and child then each build a fresh
context and re-upload their scene on next use (`gl_generation` tells a renderer to). OSMesa
has no such teardown: a child forked after its parent rendered needs LP_NUM_THREADS=0, and is
told so instead of hanging.
"""

from __future__ import annotations

import atexit
import ctypes.util
import logging
import os
import weakref
from typing import Any

from objnav_mj.errors import ObjnavError

INSTALL_HINT = (
    "Headless rendering needs Mesa's EGL or OSMesa. On Debian/Ubuntu install "
    "`libegl1 libgl1-mesa-dri` (for MUJOCO_GL=egl) or `libosmesa6` (for MUJOCO_GL=osmesa)."
)


log = logging.getLogger(__name__)


class GLBackendError(ObjnavError, RuntimeError):
    """No usable headless OpenGL backend; the message says what to install."""


def _library_present(name: str) -> bool:
    return ctypes.util.find_library(name) is not None


def select_gl_backend() -> str:
    """Set MUJOCO_GL to an available headless backend unless the user chose one; return it."""
    chosen = os.environ.get("MUJOCO_GL", "").strip().lower()
    if chosen:
        return chosen
    if _library_present("EGL"):
        backend = "egl"
    elif _library_present("OSMesa"):
        backend = "osmesa"
    else:
        backend = "egl"  # fails later in make_gl_context with INSTALL_HINT
    os.environ["MUJOCO_GL"] = backend
    if backend == "osmesa":
        os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    elif backend == "egl":
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    return backend


def make_gl_context(width: int, height: int) -> object:
    """Create and make current a MuJoCo GLContext, raising GLBackendError with an install hint."""
    backend = os.environ.get("MUJOCO_GL", "")
    lib = {"egl": "EGL", "osmesa": "OSMesa"}.get(backend)
    if lib is not None and not _library_present(lib):
        raise GLBackendError(f"MUJOCO_GL={backend} but lib{lib} was not found. {INSTALL_HINT}")
    try:
        import mujoco

        ctx = mujoco.GLContext(width, height)
        ctx.make_current()
    except Exception as exc:  # PyOpenGL raises many unrelated types here
        raise GLBackendError(
            f"could not create a MuJoCo OpenGL context with MUJOCO_GL={backend!r}: {exc}. "
            f"{INSTALL_HINT}"
        ) from exc
    return ctx


_context: Any = None
_holders = 0
_owner_pid = 0
_generation = 0
_users: weakref.WeakSet[Any] = weakref.WeakSet()
_inherited: list[Any] = []


_rendered_pid = 0
"""The process that last created a context (inherited by forked children)."""


def _check_osmesa_after_fork() -> None:
    """OSMesa has no display to terminate: its llvmpipe screen, created with the first
    context, keeps waiting for rasteriser threads that a forked child does not have. Say so
    instead of hanging, unless llvmpipe runs without threads (LP_NUM_THREADS=0)."""
    if (
        os.environ.get("MUJOCO_GL", "") == "osmesa"
        and _rendered_pid not in (0, os.getpid())
        and os.environ.get("LP_NUM_THREADS", "").strip() != "0"
    ):
        raise GLBackendError(
            "MUJOCO_GL=osmesa cannot render in a process forked from one that already rendered "
            "(Mesa's llvmpipe threads do not survive fork): set LP_NUM_THREADS=0 before the "
            "first render, use MUJOCO_GL=egl, or start workers with 'spawn'"
        )


def _adopt_after_fork() -> None:
    """In a child forked without the hook below (a fork from C): the parent's context is
    unusable here and freeing it would act on the parent's driver state; keep it referenced
    (never collected) and start a new generation."""
    global _context, _owner_pid, _generation
    if _owner_pid and _owner_pid != os.getpid():
        if _context is not None:
            _inherited.append(_context)
        _context, _owner_pid = None, 0
        _generation += 1


def gl_generation() -> int:
    """Changes whenever the process context was torn down (before a fork) or inherited by a
    forked child: a renderer holding GPU resources of an older generation rebuilds them."""
    _adopt_after_fork()
    return _generation


def abandon_gl_object(obj: Any) -> None:  # noqa: ANN401 - an MjrContext of a parent
    """Keep a GPU object inherited from the parent referenced for ever: freeing (or
    collecting) it in a forked child would act on the parent's driver state."""
    _inherited.append(obj)


def unregister_gl_user(user: Any) -> None:  # noqa: ANN401
    """The user closed: nothing to drop before a fork."""
    _users.discard(user)


def register_gl_user(user: Any) -> None:  # noqa: ANN401 - anything with drop_gl_resources()
    """`user.drop_gl_resources()` is called, with the context current, before a fork tears
    the context down (renderers free their MjrContext there)."""
    _users.add(user)


def acquire_gl_context(width: int, height: int) -> Any:  # noqa: ANN401 - mujoco.GLContext
    """The process-wide GL context (created on first use, made current); release it after."""
    global _holders
    ctx = current_gl_context(width, height)
    _holders += 1
    return ctx


def current_gl_context(width: int, height: int) -> Any:  # noqa: ANN401 - mujoco.GLContext
    """The process GL context made current, created anew after a fork (holds unchanged)."""
    global _context, _owner_pid, _rendered_pid
    _adopt_after_fork()
    if _context is None:
        _check_osmesa_after_fork()
        _owner_pid = _rendered_pid = os.getpid()
        _context = make_gl_context(width, height)
    else:
        _context.make_current()
    return _context


def release_gl_context() -> None:
    """Drop one hold on the process GL context; the last one frees it."""
    global _holders
    _holders = max(_holders - 1, 0)
    if _holders == 0:
        free_gl_context()


def _terminate_egl_display() -> None:
    """Terminate MuJoCo's EGL display, so that its driver state (Mesa's rasteriser threads,
    a GPU driver's) is gone before a fork and the child initialises its own; a child that
    reused the parent's initialised display waits for threads that do not exist in it."""
    import sys

    egl = sys.modules.get("mujoco.egl")
    if egl is None or getattr(egl, "EGL_DISPLAY", None) is None:
        return
    egl.EGL.eglTerminate(egl.EGL_DISPLAY)
    egl.EGL_DISPLAY = None


def _before_fork() -> None:
    """os.fork hook (AsyncVectorEnv's default start method, multiprocessing's `fork`): free
    every renderer's GPU resources and the context, so that both processes rebuild theirs
    on next use (a scene upload) instead of the child hanging in the parent's driver state."""
    global _context, _generation
    _adopt_after_fork()
    if _context is None and not _users:
        _terminate_egl_display()
        return
    try:
        if _context is not None:
            _context.make_current()
        for user in list(_users):
            user.drop_gl_resources()
        if _context is not None:
            _context.free()
    except Exception:  # a context current in another thread: leave it to the child's rebuild
        log.warning("could not free the GL context before fork", exc_info=True)
        return
    _context = None
    _generation += 1
    _terminate_egl_display()


os.register_at_fork(before=_before_fork)


@atexit.register
def free_gl_context() -> None:
    """Free the process GL context now (idempotent), while PyOpenGL is still importable."""
    global _context, _holders
    ctx, _context, _holders = _context, None, 0
    if ctx is not None and _owner_pid == os.getpid():
        ctx.free()
