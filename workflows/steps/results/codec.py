"""The one (de)serialiser of step results: a result dataclass <-> its ``summary.json`` entry.

:func:`to_entry` turns a result (a dataclass, nested dataclasses, lists, tuples, dicts, numbers,
strings, ``None``) into JSON-ready data, field names as keys; a field declared with
:func:`omitted_if_none` is left out when it is ``None`` (keys that today's entries only write when
they apply, e.g. the refinement of an optimum). :func:`from_entry` is the strict inverse: every
required field must be there with a value of its declared type (an ``int`` is accepted where a
``float`` is declared and kept as it is; nothing is converted), no unknown key is accepted, and an
entry written by another result version is refused; each failure is one :class:`ResultError` naming
the key path.

Supported annotations: ``int``, ``float``, ``str``, ``bool``, ``None``, ``Any`` (any JSON value),
``X | Y``, ``list[X]``, ``tuple[X, ...]``, ``dict[str, X]``, ``Literal[...]`` and dataclasses. The
annotations are resolved with :func:`typing.get_type_hints`, so result modules may use
``from __future__ import annotations``.
"""

from __future__ import annotations

import dataclasses
import functools
import types
import typing
from collections.abc import Mapping
from typing import Any, TypeVar

from simulators.errors import InputError

T = TypeVar("T")

_OMIT = "omit_if_none"


def omitted_if_none(**kwargs: Any) -> Any:
    """A dataclass field (default ``None``) that :func:`to_entry` leaves out of the entry when None."""
    return dataclasses.field(default=None, metadata={_OMIT: True}, **kwargs)


class ResultError(InputError):
    """A ``summary.json`` entry that is not the result its step writes (missing or mistyped field,
    unknown key, another result version): one line naming the key path, ending in what to do."""

    def __init__(self, file: Any, key: str, expected: str, got: Any = InputError._MISSING) -> None:
        super().__init__(file, key, f"{expected} (rerun the step)", got=got)


# ----------------------------------------------------------------------------------------- encoding


def to_entry(value: Any) -> Any:
    """``value`` as JSON-ready data (dataclasses -> dicts of their fields, tuples -> lists, numpy
    scalars and arrays -> Python numbers and lists)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        out = {tag: getattr(value, tag) for tag in getattr(value, "entry_tags", ())}
        for f in dataclasses.fields(value):
            item = getattr(value, f.name)
            if item is None and f.metadata.get(_OMIT):
                continue
            out[f.name] = to_entry(item)
        return out
    if isinstance(value, Mapping):
        return {str(k): to_entry(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [to_entry(v) for v in value]
    if hasattr(value, "tolist") and not isinstance(value, str | bytes):  # numpy scalars and arrays
        return to_entry(value.tolist())
    return value


# ----------------------------------------------------------------------------------------- decoding


@functools.cache
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _describe(tp: Any) -> str:
    if tp is Any:
        return "any value"
    if tp is type(None):
        return "null"
    if dataclasses.is_dataclass(tp):
        return "a mapping"
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_describe(a) for a in typing.get_args(tp))
    if origin is typing.Literal:
        return "one of " + ", ".join(repr(a) for a in typing.get_args(tp))
    if origin in (list, tuple):
        return "a list"
    if origin is dict:
        return "a mapping"
    return {int: "an integer", float: "a number", str: "a string", bool: "true or false"}.get(tp, str(tp))


def _decode(tp: Any, data: Any, path: str, file: Any) -> Any:
    """``data`` checked against the annotation ``tp`` and rebuilt (dataclasses, tuples)."""
    if tp is Any:
        return data
    if tp is type(None):
        if data is None:
            return None
        raise ResultError(file, path, "null", got=data)
    if dataclasses.is_dataclass(tp):
        return from_entry(tp, data, file=file, path=path)
    origin, args = typing.get_origin(tp), typing.get_args(tp)
    if origin in (typing.Union, types.UnionType):
        if data is None and type(None) in args:
            return None
        errors = []
        for arg in args:
            if arg is type(None):
                continue
            try:
                return _decode(arg, data, path, file)
            except ResultError as error:
                errors.append(error)
        if len(errors) == 1:  # X | None: the one real alternative says what is wrong, and where
            raise errors[0]
        raise ResultError(file, path, _describe(tp), got=data)
    if origin is typing.Literal:
        if data in args:
            return data
        raise ResultError(file, path, _describe(tp), got=data)
    if origin in (list, tuple):
        if not isinstance(data, list | tuple):
            raise ResultError(file, path, "a list", got=data)
        item = args[0] if args else Any
        items = [_decode(item, v, f"{path}[{i}]", file) for i, v in enumerate(data)]
        return tuple(items) if origin is tuple else items
    if origin is dict:
        if not isinstance(data, Mapping):
            raise ResultError(file, path, "a mapping", got=data)
        item = args[1] if len(args) == 2 else Any
        return {str(k): _decode(item, v, f"{path}.{k}", file) for k, v in data.items()}
    if tp is bool:
        if isinstance(data, bool):
            return data
    elif tp is int:
        if isinstance(data, int) and not isinstance(data, bool):
            return data
    elif tp is float:
        if isinstance(data, int | float) and not isinstance(data, bool):
            return data  # an int stays an int: the entry written again is the entry read
    elif tp is str:
        if isinstance(data, str):
            return data
    else:
        raise TypeError(f"result annotation not supported by the codec: {tp!r} at {path}")
    raise ResultError(file, path, _describe(tp), got=data)


def from_entry(cls: type[T], data: Any, *, file: Any = "summary.json", path: str = "") -> T:
    """The ``cls`` instance that ``data`` (a ``summary.json`` entry, or part of one) holds; strict
    (module docstring). ``path`` is the entry's key path in ``file``, e.g. ``steps.fuel_opt``."""
    if not isinstance(data, Mapping):
        raise ResultError(file, path or "entry", "a mapping", got=data)
    tags = getattr(cls, "entry_tags", ())
    for tag in tags:  # class-level constants the entry repeats (kind, result_version); absent: today's
        if tag in data and data[tag] != getattr(cls, tag):
            what = ("an entry written by this version of rotorstudy" if tag == "result_version"
                    else f"the entry of a {getattr(cls, tag)} step")
            raise ResultError(file, f"{path}.{tag}".lstrip("."), f"{what} ({tag} {getattr(cls, tag)!r})",
                              got=data[tag])
    hints = _hints(cls)
    known = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(map(str, data)) - set(known) - set(tags))
    if unknown:
        raise ResultError(file, f"{path}.{unknown[0]}".lstrip("."), f"a key of a {cls.__name__}",
                          got=unknown[0])
    values = {}
    for name, f in known.items():
        key = f"{path}.{name}".lstrip(".")
        if name in data:
            values[name] = _decode(hints[name], data[name], key, file)
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise ResultError(file, key, f"{_describe(hints[name])} (missing)")
    return cls(**values)
