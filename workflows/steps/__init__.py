"""Pipeline steps, one module each. A module defines a subclass of :class:`workflows.steps.base.Step`
with a ``kind`` (the name used in a study's ``pipeline:``); :func:`step_class` finds it."""

from __future__ import annotations

import pkgutil
from functools import cache
from importlib import import_module

from workflows.steps.base import Step


@cache
def step_classes() -> dict[str, type[Step]]:
    """Every step kind that is built, by kind."""
    import workflows.steps as package

    found: dict[str, type[Step]] = {}
    for info in pkgutil.iter_modules(package.__path__):
        if info.name == "base":
            continue
        module = import_module(f"workflows.steps.{info.name}")
        for value in vars(module).values():
            is_step = isinstance(value, type) and issubclass(value, Step) and value is not Step
            if is_step and "kind" in vars(value):
                found[value.kind] = value
    return found


def step_class(kind: str) -> type[Step] | None:
    """The step class for ``kind``, or ``None`` if that step is not built."""
    return step_classes().get(kind)


def options_models() -> dict[str, type | None]:
    """Step kind -> the pydantic model of its options (a step that validates with a model of its own and
    then converts, e.g. ``surrogate``, names that model ``options_schema``; ``None``: none),
    the registry ``study schema`` exports (:mod:`workflows.schema_export`)."""
    return {kind: cls.options_schema or cls.options_model for kind, cls in sorted(step_classes().items())}
