"""Progress of a run on stderr (tqdm on a terminal, log lines elsewhere)."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable


class Progress:
    """Progress on stderr: a tqdm bar (done / failed / remaining and tqdm's ETA) on a terminal; elsewhere
    (logs, CI), with ``log`` given, one line at most every ``log_every_s`` seconds with the same counts."""

    def __init__(
        self,
        total: int,
        *,
        label: str,
        enabled: bool | None = None,
        log: Callable[[str], None] | None = None,
        log_every_s: float = 30.0,
        unit: str = "eval",
    ) -> None:
        from tqdm import tqdm

        self.done = 0
        self.failed = 0
        self.total = total
        self.label = label
        disable = (not sys.stderr.isatty()) if enabled is None else not enabled
        self._bar = tqdm(
            total=total,
            desc=label,
            unit=unit,
            file=sys.stderr,
            disable=disable,
            dynamic_ncols=True,
            mininterval=0.2,
        )
        self._log = log if disable and enabled is None else None
        self._every = log_every_s
        self._t0 = self._last = time.monotonic()

    def update(self, status: str) -> None:
        self.done += 1
        self.failed += status == "failed"
        self._bar.set_postfix(
            done=self.done, failed=self.failed, remaining=self.total - self.done, refresh=False
        )
        self._bar.update(1)
        now = time.monotonic()
        if self._log is not None and now - self._last >= self._every and self.done < self.total:
            self._last = now
            eta = (now - self._t0) / self.done * (self.total - self.done)
            self._log(
                f"{self.label}: {self.done} done, {self.failed} failed, {self.total - self.done} remaining, "
                f"ETA {time.strftime('%H:%M:%S', time.gmtime(eta))}"
            )

    def close(self) -> None:
        self._bar.close()
