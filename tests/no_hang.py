"""A guard for tests of input that could block (FIFOs, devices): fail instead of waiting for ever."""

from __future__ import annotations

import contextlib
import signal


@contextlib.contextmanager
def no_hang(seconds: int = 30):
    """Fail (instead of blocking for ever) when the body does not return within ``seconds``."""
    def hung(*_):
        raise AssertionError(f"hung for {seconds} s")

    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
