"""Writing output files whole or not at all: a temporary file in the target's directory, fsync, rename."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from kitchen_planner.errors import ExportError


def write_text_atomically(path: str | os.PathLike, text: str, *, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` through a temporary file in the same directory, fsync, os.replace."""
    target = Path(path)
    data = text.encode(encoding)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise ExportError(f"the directory {str(directory)!r} does not exist", path=str(target), code="E714")
    if target.is_dir():
        raise ExportError("is a directory", path=str(target), code="E714")
    try:
        mode = target.stat().st_mode & 0o777
    except OSError:
        mode = 0o644
    temporary = None
    try:
        handle, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, mode)
        os.replace(temporary, target)
        temporary = None
    except OSError as error:
        raise ExportError(f"could not write: {error.strerror or error}", path=str(target), code="E714") from None
    finally:
        if temporary is not None:
            try:
                os.unlink(temporary)
            except OSError:
                pass
    try:  # make the rename itself durable; not every platform can open a directory
        directory_handle = os.open(directory, os.O_RDONLY)
    except OSError:
        return target
    try:
        os.fsync(directory_handle)
    except OSError:
        pass
    finally:
        os.close(directory_handle)
    return target
