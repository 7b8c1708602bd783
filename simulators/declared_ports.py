"""Inputs and outputs declared in an adapter's configuration (the ``python`` and ``command`` adapters,
whose models cannot declare their own): a list of names, or a mapping name -> {units, default,
description}; validated by the schemas below (:mod:`simulators.schema_types`)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Annotated, Any

from pydantic import BeforeValidator, Field

from simulators.adapter import Port
from simulators.schema_types import Expected, Flag, NonEmptyText, Number, Schema, Text


class OutputPortSpec(Schema):
    units: Text = "-"
    description: Text = ""


class InputPortSpec(OutputPortSpec):
    default: Annotated[Number | Flag | Text, Expected("a finite number, a boolean or a text")] | None = None


def _names_as_mapping(value: Any) -> Any:
    if isinstance(value, list) and all(isinstance(n, str) for n in value):
        return {name: None for name in value}
    return value


_PORTS_TEXT = "a non-empty list of names or a mapping name: {units, description}"


InputPorts = Annotated[dict[NonEmptyText, InputPortSpec | None], BeforeValidator(_names_as_mapping),
                       Field(min_length=1), Expected(_PORTS_TEXT)]
OutputPorts = Annotated[dict[NonEmptyText, OutputPortSpec | None], BeforeValidator(_names_as_mapping),
                        Field(min_length=1), Expected(_PORTS_TEXT)]


def declared_ports(specs: Mapping[str, OutputPortSpec | None]) -> tuple[dict[str, Port], dict[str, Any]]:
    """Validated port declarations -> ({name: Port}, {name: default value} of the inputs that give one;
    numbers as floats)."""
    ports: dict[str, Port] = {}
    values: dict[str, Any] = {}
    for name, spec in specs.items():
        spec = spec if spec is not None else OutputPortSpec()
        if getattr(spec, "default", None) is not None:
            value = spec.default
            values[name] = float(value) if isinstance(value, int | float) and not isinstance(value, bool) \
                else value
        ports[name] = Port(name, spec.units, spec.description)
    return ports, values
