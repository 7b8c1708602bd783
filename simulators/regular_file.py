"""Reading a file of a results folder that may have been replaced by something that is not a file.

A results folder is shared and may be edited by hand, so any of its files may be a FIFO (``open``
blocks until a writer comes: the command hangs), a device (``/dev/zero`` through a symbolic link:
``read()`` never ends and takes all memory; 21 GB before the process was killed, measured) or far
larger than any file the study writes. :func:`read_regular_bytes` opens without blocking, checks on
the open descriptor that it is a regular file and reads at most ``max_bytes``; anything else is a
:class:`NotARegularFile` whose text says what was found (docs/reliability.md, "Damaged stores and
results folders"). Standard library only."""

from __future__ import annotations

import os
import stat
from pathlib import Path

_KINDS = ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
          (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))


class NotARegularFile(OSError):
    """The path is not a regular file, or a larger one than the caller reads; ``str()`` says which."""


def file_kind(mode: int) -> str:
    """What a ``st_mode`` is, in words ("a regular file", "a FIFO (named pipe)", ...)."""
    for test, words in _KINDS:
        if test(mode):
            return words
    return "a regular file" if stat.S_ISREG(mode) else "not a regular file"


def regular_file_problem(path: str | Path) -> str | None:
    """``None`` if ``path`` (symbolic links followed) is a regular file or does not exist; otherwise
    what it is instead ("a FIFO (named pipe)"). Never opens the file, so never blocks."""
    try:
        mode = os.stat(path).st_mode
    except (FileNotFoundError, NotADirectoryError):   # no such file (a parent may be a file)
        return None
    return None if stat.S_ISREG(mode) else file_kind(mode)


def read_regular_bytes(path: str | Path, max_bytes: int) -> bytes:
    """The bytes of the regular file ``path``, at most ``max_bytes`` of them; :class:`NotARegularFile`
    for anything else (a folder, FIFO, device, socket, or a larger file); ``FileNotFoundError`` and
    other ``OSError`` as ``open`` raises them."""
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise NotARegularFile(f"{file_kind(info.st_mode)}, not a regular file")
        if info.st_size > max_bytes:
            raise NotARegularFile(f"a file of {info.st_size / 2**20:.3g} MB, more than the "
                                  f"{max_bytes / 2**20:g} MB read")
        with os.fdopen(fd, "rb", closefd=False) as handle:
            data = handle.read(max_bytes + 1)
    finally:
        os.close(fd)
    if len(data) > max_bytes:  # it grew since fstat
        raise NotARegularFile(f"a file of more than the {max_bytes / 2**20:g} MB read")
    return data
