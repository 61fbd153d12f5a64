"""Files written whole or not at all: a temporary file beside the destination, then a rename.

Every output of vofleet (JSON, PNG, Markdown) goes through :func:`write_atomic`, so that a run
killed mid-write leaves the old file or none, never a torn one.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Optional, Union

__all__ = ["write_atomic", "new_file_mode"]


_FILE_MODE: Optional[int] = None


def new_file_mode() -> int:
    """The mode a new file gets here (0o666 less the umask); mkstemp's files are 0o600."""
    global _FILE_MODE
    if _FILE_MODE is None:
        umask = None
        try:  # Linux: read it without changing it (os.umask sets it for every thread)
            with open("/proc/self/status", encoding="ascii") as status:
                for line in status:
                    if line.startswith("Umask:"):
                        umask = int(line.split()[1], 8)
        except (OSError, ValueError):
            pass
        if umask is None:
            umask = os.umask(0o022)
            os.umask(umask)
        _FILE_MODE = 0o666 & ~umask
    return _FILE_MODE


def write_atomic(path: Union[str, Path], data: Union[str, bytes]) -> Path:
    """Writes a file whole or not at all: a temporary file beside it, then a rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        # mkstemp makes the file private (0600); give it the usual permissions of a new file.
        os.fchmod(fd, new_file_mode())
        with os.fdopen(fd, mode) as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return path
