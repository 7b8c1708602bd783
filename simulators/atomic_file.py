"""Writing a file atomically in a folder that others may have written to (a shared results folder).

The data go to a temporary file made with :func:`tempfile.mkstemp` in the target's folder (created with
``O_CREAT | O_EXCL`` under an unpredictable name, so a symbolic link planted in advance under a
predictable name such as ``summary.<pid>.tmp`` cannot redirect the write elsewhere), which is then
renamed over the target: ``rename(2)`` replaces a symbolic link at the target itself, never the file it
points to. A reader sees the old file or the new one, never half of one; the temporary file is removed
if anything fails. The file gets the permissions an ordinary ``open(..., "w")`` would give (``0o666``
less the umask), not ``mkstemp``'s ``0o600``, so a colleague sharing the folder can still read it
(docs/reliability.md, "Damaged stores and results folders"). Standard library only."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import BinaryIO


def _umask() -> int:
    """The process's umask, read without changing it where Linux tells it (``os.umask`` sets it, which
    would race with other threads creating files); 0o022 if unknown."""
    try:
        with open("/proc/self/status", encoding="ascii", errors="replace") as handle:
            for line in handle:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    return 0o022


@contextlib.contextmanager
def atomic_writer(path: str | Path) -> Iterator[BinaryIO]:
    """A binary file object whose content replaces ``path`` when the ``with`` block ends normally
    (nothing is changed if it raises)."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as handle:
            yield handle
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def write_bytes_atomically(path: str | Path, data: bytes) -> Path:
    """Replace ``path`` by a file holding ``data`` (see the module's docstring)."""
    with atomic_writer(path) as handle:
        handle.write(data)
    return Path(path)


def write_text_atomically(path: str | Path, text: str, encoding: str = "utf-8") -> Path:
    """Replace ``path`` by a file holding ``text`` encoded as ``encoding``."""
    return write_bytes_atomically(path, text.encode(encoding))
