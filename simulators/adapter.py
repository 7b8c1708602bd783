"""The simulator adapter protocol.

An adapter is built from its configuration mapping (the ``adapter.config`` block of a study), declares
its inputs and outputs with units, and evaluates one design: a mapping of input name -> value, to an
:class:`Evaluation` (scalar outputs plus optional named arrays: time series and fields).

Adapters know nothing of optimisation or of the campaign store. A failure that belongs to the design
(an infeasible mission) is a normal result with ``feasible = 0`` and a ``reason``; an exception raised
by ``evaluate`` is caught by the evaluator and stored as a failed evaluation.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import numpy as np


@dataclass(frozen=True)
class Port:
    """One input or output of an adapter: its name, units (SI or the unit in its name) and meaning."""

    name: str
    units: str = "-"
    description: str = ""


@dataclass
class Evaluation:
    """What one evaluation returns.

    ``outputs``: scalar outputs by name (floats; booleans as 1.0 / 0.0, e.g. ``feasible``).
    ``series``: named 1-D (time series, all of one length) or N-D arrays (fields such as noise grids);
    stored in a file beside the campaign database, never in its rows.
    ``reason``: why the design is infeasible, when ``outputs['feasible'] == 0``.
    """

    outputs: dict[str, float]
    series: dict[str, np.ndarray] = field(default_factory=dict)
    reason: str | None = None


@dataclass(frozen=True)
class DeckBuild:
    """One independent build an adapter's ``setup`` would otherwise do in every worker (a performance
    deck, a noise database): ``function(*args)`` builds it into the on-disk cache (loads it when it is
    there already). Picklable, so that the evaluator's workers can share the builds out."""

    label: str
    function: Any
    args: tuple = ()

    def __call__(self) -> str:
        self.function(*self.args)
        return self.label


class Adapter(ABC):
    """Base class of all simulator adapters.

    Subclasses set ``name`` (the registry key) and ``version`` (bump it when the model's results change,
    so that cached evaluations are not reused), and implement the four methods below.
    """

    name: ClassVar[str]
    version: ClassVar[str] = "1"

    def __init__(self, config: Mapping[str, Any], *, base_dir: Path, source: str | None = None) -> None:
        # Keep construction cheap and free of validation logic: ``check`` validates, ``setup`` loads.
        self.config = dict(config)
        self.base_dir = Path(base_dir)
        self.source = source  # the study file, for error messages

    @abstractmethod
    def check(self) -> None:
        """Validate the configuration (and the data files it names) without simulating.

        Raise :class:`simulators.errors.InputError` naming the file, the key path (``adapter.config.X``)
        and what was expected."""

    def setup(self) -> None:
        """Load data, build or load performance decks. Called once per worker process before evaluating.

        The default does nothing: adapters without data to load need not override it."""
        return None  # noqa: B027 -- optional hook, deliberately not abstract

    def deck_builds(self) -> list[DeckBuild]:
        """The cached data ``setup`` needs that is not in the cache yet, as independent builds the
        pipeline runs on its workers before the first evaluation. Default: none."""
        return []

    @abstractmethod
    def inputs(self) -> dict[str, Port]:
        """The inputs a design may set, by name."""

    @abstractmethod
    def outputs(self) -> dict[str, Port]:
        """The scalar outputs, by name."""

    @abstractmethod
    def evaluate(self, design: Mapping[str, float]) -> Evaluation:
        """Evaluate one design (every input in ``inputs()`` that the design sets; others take defaults)."""

    def fingerprint(self) -> str:
        """A stable text that changes whenever the model's results could change: configuration plus the
        content of every data file it reads. Part of the campaign's cache key. Default: the config."""
        import json

        return json.dumps(self.config, sort_keys=True, default=str)
