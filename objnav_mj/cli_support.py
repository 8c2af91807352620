"""What every layer's click commands share: the one-line error exit.

Kept to click and the standard library so that importing a `commands.py` stays fast.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import NoReturn

import click

EXIT_USAGE = 2
"""Exit code for bad input (a file, field or value the message names)."""


def fail(message: str, code: int = EXIT_USAGE) -> NoReturn:
    """Print `error: <message>` on stderr and exit (2 unless told otherwise)."""
    click.echo(f"error: {message}", err=True)
    sys.exit(code)


def one_line(exc: BaseException) -> str:
    """The first line of an exception's message (its type name if the message is empty)."""
    lines = str(exc).strip().splitlines()
    return lines[0] if lines else type(exc).__name__


def _limits_at(path: Path) -> tuple[int, int]:
    """(NAME_MAX, PATH_MAX) of the file system the path would be on (its nearest existing
    ancestor's); the POSIX defaults where they cannot be asked."""
    probe = path.absolute()
    while not os.path.exists(probe) and probe != probe.parent:  # exists: False on any OSError
        probe = probe.parent
    try:
        return os.pathconf(probe, "PC_NAME_MAX"), os.pathconf(probe, "PC_PATH_MAX")
    except (OSError, ValueError):
        return 255, 4096


def output_path(_ctx: click.Context, param: click.Parameter, value: Path | None) -> Path | None:
    """Click callback for an output path: a one-line error (exit 2) when a component is longer
    than the file system allows or the whole path is, before anything is read or written
    (otherwise an OSError halfway through the command)."""
    if value is None:
        return None
    name_max, path_max = _limits_at(Path(value))
    flag = f"--{param.name}" if param.name else "path"
    for part in Path(value).parts:
        size = len(os.fsencode(part))
        if size > name_max:
            shown = part if len(part) <= 40 else f"{part[:40]}..."
            fail(f"{flag}: component {shown!r} is {size} bytes; the file system allows {name_max}")
    size = len(os.fsencode(str(Path(value).absolute())))
    if size >= path_max:
        fail(f"{flag}: the path is {size} bytes; the file system allows {path_max - 1}")
    return value
