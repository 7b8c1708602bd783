"""A data-only encoding of fitted estimators and step results: a JSON tree for the structure and a
mapping of named numeric arrays (saved as ``.npz``), never a pickle.

What it encodes: ``None``, booleans, integers, floats (non-finite ones as tagged strings, so the JSON
is strict), strings, lists, tuples, dicts, numeric numpy arrays (bool, integer, float, complex, text:
never ``object``), numpy scalars (as Python numbers), dataclass instances and *estimators* (instances
of a class with ``to_data()`` and a classmethod ``from_data(data)``, see :mod:`surrogates.surface`).
Special nodes are dicts with the key ``"$"``: ``{"$": "array", "ref": "a3"}``, ``{"$": "float",
"value": "nan"}``, ``{"$": "tuple", "items": [...]}``, ``{"$": "dict", "items": [[key, value], ...]}``
(a dict with non-text keys or a ``"$"`` key), ``{"$": "dataclass", "class": "module:Name", "fields":
{...}}`` and ``{"$": "estimator", "class": "module:Name", "data": ...}``.

Decoding rebuilds a class only if its module is in the caller's allow-list of package prefixes (e.g.
``("surrogates.", "workflows.")``), the class is defined in that very module (not merely imported
there) and it is a dataclass (dataclass nodes) or defines ``from_data`` (estimator nodes). Anything
else raises :class:`CodecError`: decoding never runs code that is not ours. The JSON and npz formats
carry no code; ``numpy.load`` is called with ``allow_pickle=False`` by :mod:`surrogates.persistence`.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Mapping
from importlib import import_module
from typing import Any

import numpy as np

_ARRAY_KINDS = "biufcU"  # bool, signed / unsigned integer, float, complex, unicode text
_MODULE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
_QUALNAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
_NON_FINITE = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}


class CodecError(ValueError):
    """Content that this codec refuses to decode (or an object it cannot encode); one-line message."""


#: what :func:`python_scalar` returns for a value that is not a scalar
NOT_SCALAR = object()


def python_scalar(obj: Any) -> Any:
    """``obj`` as a Python scalar if it is one: ``None``, a bool, a text, an int or a float, numpy's
    bool, integer and floating scalars converted to the Python type (floats possibly non-finite);
    :data:`NOT_SCALAR` for anything else."""
    if obj is None or isinstance(obj, (bool, str)):
        return obj
    if isinstance(obj, np.bool_):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj)
    return NOT_SCALAR


def class_name(cls: type) -> str:
    """``module:QualName`` of a class."""
    return f"{cls.__module__}:{cls.__qualname__}"


def encode(obj: Any) -> tuple[Any, dict[str, np.ndarray]]:
    """``obj`` as a JSON-serialisable tree and the arrays it refers to (by name)."""
    arrays: dict[str, np.ndarray] = {}
    return _encode(obj, arrays), arrays


def _encode(obj: Any, arrays: dict[str, np.ndarray]) -> Any:
    value = python_scalar(obj)
    if value is not NOT_SCALAR:
        if isinstance(value, float) and not math.isfinite(value):
            return {"$": "float", "value": repr(value)}
        return value
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind not in _ARRAY_KINDS:
            raise CodecError(f"cannot store an array of dtype {obj.dtype} (numeric or text arrays only)")
        ref = f"a{len(arrays)}"
        arrays[ref] = np.ascontiguousarray(obj)
        return {"$": "array", "ref": ref}
    if isinstance(obj, tuple) and not hasattr(obj, "_fields"):
        return {"$": "tuple", "items": [_encode(v, arrays) for v in obj]}
    if isinstance(obj, list):
        return [_encode(v, arrays) for v in obj]
    if isinstance(obj, Mapping):
        if all(isinstance(k, str) for k in obj) and "$" not in obj:
            return {k: _encode(v, arrays) for k, v in obj.items()}
        return {"$": "dict", "items": [[_encode(k, arrays), _encode(v, arrays)] for k, v in obj.items()]}
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        fields = {f.name: _encode(getattr(obj, f.name), arrays) for f in dataclasses.fields(obj)}
        return {"$": "dataclass", "class": class_name(type(obj)), "fields": fields}
    if callable(getattr(obj, "to_data", None)) and callable(getattr(type(obj), "from_data", None)):
        return {"$": "estimator", "class": class_name(type(obj)), "data": _encode(obj.to_data(), arrays)}
    raise CodecError(f"cannot store a {type(obj).__module__}.{type(obj).__qualname__} (not data)")


def decode(tree: Any, arrays: Mapping[str, np.ndarray], allowed: tuple[str, ...]) -> Any:
    """The object that :func:`encode` turned into ``tree`` and ``arrays``; classes are rebuilt only
    from modules under the package prefixes ``allowed`` (see the module docstring)."""
    try:
        return _decode(tree, arrays, allowed)
    except RecursionError:
        raise CodecError("nested too deeply") from None


def _decode(node: Any, arrays: Mapping[str, np.ndarray], allowed: tuple[str, ...]) -> Any:
    if node is None or isinstance(node, (bool, int, float, str)):
        return node
    if isinstance(node, list):
        return [_decode(v, arrays, allowed) for v in node]
    if not isinstance(node, dict):
        raise CodecError(f"unexpected JSON value of type {type(node).__name__}")
    if "$" not in node:
        return {k: _decode(v, arrays, allowed) for k, v in node.items()}
    tag = node["$"]
    if tag == "array":
        ref = node.get("ref")
        if not isinstance(ref, str) or ref not in arrays:
            raise CodecError(f"array {str(ref)[:40]!r} missing from the npz file")
        return arrays[ref]
    if tag == "float":
        if node.get("value") not in _NON_FINITE:
            raise CodecError(f"bad float {str(node.get('value'))[:40]!r}")
        return _NON_FINITE[node["value"]]
    if tag == "tuple":
        return tuple(_decode(v, arrays, allowed) for v in _items(node))
    if tag == "dict":
        pairs = _items(node)
        if not all(isinstance(p, list) and len(p) == 2 for p in pairs):
            raise CodecError("dict items must be [key, value] pairs")
        return {_hashable(_decode(k, arrays, allowed)): _decode(v, arrays, allowed) for k, v in pairs}
    if tag == "dataclass":
        return _dataclass(node, arrays, allowed)
    if tag == "estimator":
        cls = resolve(node.get("class"), allowed)
        if "from_data" not in _own_attributes(cls):
            raise CodecError(f"{node['class']} is not an estimator with from_data")
        data = _decode(node.get("data"), arrays, allowed)
        try:
            return cls.from_data(data)
        except Exception as error:  # noqa: BLE001 - any failure of our own rebuild is a refusal
            reason = f"{type(error).__name__}: {str(error)[:80]}"
            raise CodecError(f"{node['class']}: bad data ({reason})") from None
    raise CodecError(f"unknown node type {str(tag)[:40]!r}")


def _items(node: dict) -> list:
    items = node.get("items")
    if not isinstance(items, list):
        raise CodecError(f"{node['$']} node without a list of items")
    return items


def _hashable(key: Any) -> Any:
    try:
        hash(key)
    except TypeError:
        raise CodecError(f"unhashable dict key of type {type(key).__name__}") from None
    return key


def _own_attributes(cls: type) -> set[str]:
    """Attribute names defined by ``cls`` or a base class of our own packages (not ``object``)."""
    return {name for base in cls.__mro__ if base is not object for name in vars(base)}


def _dataclass(node: dict, arrays: Mapping[str, np.ndarray], allowed: tuple[str, ...]) -> Any:
    cls = resolve(node.get("class"), allowed)
    if not dataclasses.is_dataclass(cls):
        raise CodecError(f"{node['class']} is not a dataclass")
    raw = node.get("fields")
    if not isinstance(raw, dict):
        raise CodecError(f"{node['class']}: fields must be a mapping")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(raw) - set(fields))
    if unknown:
        raise CodecError(f"{node['class']} has no field {unknown[0][:40]!r}")
    values = {k: _decode(v, arrays, allowed) for k, v in raw.items()}
    try:
        obj = cls(**{k: v for k, v in values.items() if fields[k].init})
    except Exception as error:  # noqa: BLE001 - a dataclass refusing these fields is a refusal
        raise CodecError(f"{node['class']}: {str(error)[:120]}") from None
    for k, v in values.items():
        if not fields[k].init:
            object.__setattr__(obj, k, v)
    return obj


def resolve(name: Any, allowed: tuple[str, ...]) -> type:
    """The class named ``module:QualName`` if its module is under a prefix in ``allowed`` and the class
    is defined there; else :class:`CodecError`. Only modules of the allowed packages are imported."""
    if not isinstance(name, str) or name.count(":") != 1:
        raise CodecError(f"bad class name {str(name)[:80]!r}")
    module_name, qualname = name.split(":")
    if not _MODULE.match(module_name) or not _QUALNAME.match(qualname):
        raise CodecError(f"bad class name {name[:80]!r}")
    if not any(module_name == p.rstrip(".") or module_name.startswith(p) for p in allowed):
        raise CodecError(f"class {name[:80]} is outside the allowed packages")
    if any(part.startswith("_") for part in module_name.split(".")):
        # private and special modules (``workflows.__main__`` runs the command line when imported)
        raise CodecError(f"class {name[:80]} is in a private or special module")
    try:
        value: Any = import_module(module_name)
    except ImportError:
        raise CodecError(f"no module {module_name[:80]} in this version") from None
    for part in qualname.split("."):
        value = getattr(value, part, None)
    if not isinstance(value, type) or value.__module__ != module_name or value.__qualname__ != qualname:
        raise CodecError(f"{name[:80]} is not a class defined in {module_name[:80]}")
    return value
