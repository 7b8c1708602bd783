"""Surfaces refitted when first read: the per-output mapping of a refitted :class:`SurfaceSet`.

A search step refits every surface of its set after each round of simulations (docs/search.md, the
infill loop) but reads only its objective, tie-breaks and constraints: on the police study 3 of 8
surfaces (docs/search.md, "Session 9"). Each surface here is refitted the first time it is read, by
the same calls on the same data as the eager refits were (a set refitted from a refitted set applies
both refits in turn), so that what is read is the same surface to the bit; one never read is never
refitted. Reading every value (``items``, ``values``, ``dict(...)``, pickling) refits all of them.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, MutableMapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from surrogates.surface import Surface


@dataclass(frozen=True)
class PendingRefit:
    """``root`` refitted on each ``(X, y, keywords)`` of ``steps`` in turn (:meth:`Surface.refit`)."""

    root: Surface
    steps: tuple[tuple[np.ndarray, np.ndarray, dict[str, Any]], ...]

    def run(self) -> Surface:
        surface = self.root
        for X, y, keywords in self.steps:
            surface = surface.refit(X, y, **keywords)
        return surface


class LazySurfaces(MutableMapping):
    """Output name -> surface, each produced by its :class:`PendingRefit` when first read and kept;
    surfaces assigned directly (``SurfaceSet.add``) are stored as they are."""

    def __init__(self, pending: Mapping[str, PendingRefit]) -> None:
        self._pending = dict(pending)
        self._done: dict[str, Surface] = {}
        self._order = list(pending)

    @classmethod
    def refitted(cls, source: Mapping[str, Surface], X: np.ndarray, Y: Mapping[str, np.ndarray],
                 keywords: Mapping[str, dict[str, Any]]) -> LazySurfaces:
        """The surface of ``source`` of every output of ``keywords`` refitted on ``X``, ``Y[name]`` with
        ``keywords[name]``, when read.
        An unread surface of a lazy ``source`` is not refitted to make this one: its pending refits
        are carried over (no reference to ``source`` is kept)."""
        pending = {}
        for name in keywords:
            step = (np.array(X, dtype=float), np.array(Y[name], dtype=float), dict(keywords[name]))
            earlier = source.pending(name) if isinstance(source, LazySurfaces) else None
            pending[name] = (PendingRefit(earlier.root, (*earlier.steps, step)) if earlier is not None
                             else PendingRefit(source[name], (step,)))
        return cls(pending)

    def pending(self, name: str) -> PendingRefit | None:
        """The refits still to run for ``name`` (None once its surface exists)."""
        return self._pending.get(name)

    def template(self, name: str) -> Surface:
        """A surface of the same class and options as ``name``'s, without refitting it: its own if it
        exists, else the root of its pending refits (a refit keeps the class and options)."""
        return self._done[name] if name in self._done else self._pending[name].root

    def __getitem__(self, name: str) -> Surface:
        if name not in self._done:
            self._done[name] = self._pending[name].run()  # KeyError for an unknown output, as a dict
            del self._pending[name]
        return self._done[name]

    def __setitem__(self, name: str, surface: Surface) -> None:
        self._pending.pop(name, None)
        self._done[name] = surface
        if name not in self._order:
            self._order.append(name)

    def __delitem__(self, name: str) -> None:
        self._order.remove(name)  # ValueError -> KeyError below
        self._pending.pop(name, None)
        self._done.pop(name, None)

    def __iter__(self) -> Iterator[str]:
        return iter(list(self._order))

    def __len__(self) -> int:
        return len(self._order)

    def __contains__(self, name: object) -> bool:
        return name in self._order

    def existing(self) -> tuple[str, ...]:
        """The outputs whose surface exists (read, or assigned)."""
        return tuple(n for n in self._order if n in self._done)

    def __reduce__(self):  # pickled as a plain dict of every surface (all refitted)
        return (dict, (dict(self.items()),))
