"""What the report says about the study file: its variables, outputs, pipeline, adapter and the data
files the adapter configuration names (with content hashes), the populated areas of a mission study
(``adapter.config.noise.areas``) and the route corridors its waypoint variables span (Fig. 7.3 of
Goulos 2012). The study is :func:`workflows.study.read_study`'s validated :class:`~workflows.study.Study`
(the adapter-independent half of ``load_study``: nothing here parses the study file); the noise
settings and the mission are read by their own validating loaders, the ones the adapter uses.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from simulators.data_file import load_yaml
from simulators.rotorcraft.noise.settings import Area
from workflows.study import OutputSpec, Study, Variable, read_study

#: the report's design variables and outputs are the study's validated ones (:mod:`workflows.study`)
VariableInfo = Variable
OutputInfo = OutputSpec


NAME_UNITS = {"kg": "kg", "s": "s", "km": "km", "m": "m", "kW": "kW", "W": "W", "K": "K", "db": "dB",
              "dB": "dB", "pct": "%", "ft": "ft", "kt": "kt", "deg": "deg", "rad": "rad", "N": "N",
              "Pa": "Pa", "kg_s": "kg/s", "m_s": "m/s", "min": "min", "h": "h"}


def units_from_name(name: str) -> str:
    """The unit a name ends with (``fuel_kg`` -> ``kg``, ``epnl_db`` -> ``dB``, ``speed_m_s`` -> ``m/s``)."""
    parts = name.split("_")
    for n in (2, 1):
        if len(parts) > n and "_".join(parts[-n:]) in NAME_UNITS:
            return NAME_UNITS["_".join(parts[-n:])]
    return ""


@dataclass(frozen=True)
class StudyInfo:
    """The report's view of the validated study (:func:`workflows.study.read_study`: the same objects
    the adapter is built from, no parsing here) and the provenance of its files: the file as named, its
    SHA-256 and the data files its adapter configuration names (config key path, file, sha256 prefix)."""

    study: Study
    file: str
    sha256: str
    data_files: tuple[tuple[str, str, str], ...]

    name = property(lambda self: self.study.name)
    variables = property(lambda self: self.study.variables)
    outputs = property(lambda self: self.study.outputs)
    #: the pipeline's steps (:class:`workflows.study.StepSpec`; ``raw``: the options as written)
    pipeline = property(lambda self: self.study.pipeline)
    adapter = property(lambda self: self.study.adapter.name)
    adapter_config = property(lambda self: self.study.adapter.config)
    base_dir = property(lambda self: self.study.base_dir)

    @property
    def description(self) -> str:
        return self.study.description.strip()

    def output_units(self, name: str) -> str:
        """The study's units of an output, or else the unit its name ends with (the project names
        units in public names: ``initial_fuel_kg``, ``range_km``), or ``""``."""
        for out in self.outputs:
            if out.name == name and out.units not in ("", "-"):
                return out.units
        return units_from_name(name)

    def variable_units(self, name: str) -> str:
        for var in self.variables:
            if var.name == name:
                return var.units
        return ""


# --------------------------------------------------------------------------------------------- study


def _sha256(path: Path) -> str:
    with open(path, "rb") as handle:   # streamed: a data file named in the config may be large
        return hashlib.file_digest(handle, "sha256").hexdigest()


def as_float(value: Any, default: float = math.nan) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return default


def _data_files(config: Any, base_dir: Path, prefix: str) -> list[tuple[str, str, str]]:
    """Every string in the adapter configuration that names an existing file (aircraft, engine,
    mission, noise settings...), with its content hash."""
    found: list[tuple[str, str, str]] = []
    if isinstance(config, Mapping):
        for key, value in config.items():
            found += _data_files(value, base_dir, f"{prefix}.{key}")
    elif isinstance(config, list):
        for i, value in enumerate(config):
            found += _data_files(value, base_dir, f"{prefix}[{i}]")
    elif isinstance(config, str) and len(config) < 4096 and "\n" not in config:
        path = Path(config) if Path(config).is_absolute() else base_dir / config
        try:
            if path.is_file():
                found.append((prefix, config, _sha256(path)[:12]))
        except OSError:
            pass
    return found


def _referenced_files(found: list[tuple[str, str, str]], base_dir: Path) -> list[tuple[str, str, str]]:
    """Files that the YAML data files name under keys ending in ``_file`` (an aircraft file's
    ``engine_file``), relative to the naming file, one level deep (read by the common safe loader,
    :func:`simulators.data_file.load_yaml`, for the provenance table only)."""
    more: list[tuple[str, str, str]] = []

    def walk(node: Any, folder: Path, prefix: str) -> None:
        if isinstance(node, Mapping):
            for key, value in node.items():
                if str(key).endswith("_file") and isinstance(value, str):
                    path = Path(value) if Path(value).is_absolute() else folder / value
                    if path.is_file():
                        shown = os.path.relpath(path.resolve(), base_dir)
                        more.append((f"{prefix}.{key}", shown, _sha256(path)[:12]))
                else:
                    walk(value, folder, f"{prefix}.{key}")

    for key, name, _digest in found:
        path = Path(name) if Path(name).is_absolute() else base_dir / name
        if path.suffix in (".yaml", ".yml"):
            walk(load_yaml(path, "data file").data, path.parent, key)
    return more


def load_study_info(path: str | Path) -> StudyInfo:
    """The study file for the report header, validated by :func:`workflows.study.read_study` (the
    adapter is not built, so a report can be written without the simulator), with the file's SHA-256
    and the data files its configuration names."""
    path = Path(path)
    study = read_study(path)
    files = _data_files(dict(study.adapter.config), study.base_dir, "adapter.config")
    return StudyInfo(study=study, file=str(path), sha256=_sha256(path),
                     data_files=tuple(files + _referenced_files(files, study.base_dir)))


def _config_path(study: StudyInfo, key: str) -> Path:
    value = study.adapter_config[key]
    return Path(value) if Path(value).is_absolute() else study.base_dir / value


def noise_areas(study: StudyInfo) -> tuple[Area, ...]:
    """The populated areas of a rotorcraft-mission study: ``adapter.config.noise.areas`` (inline, or in
    the file that ``adapter.config.noise`` names), validated by the noise settings schema; none when
    the study has no noise settings. Bad settings are an :class:`InputError`."""
    from simulators.rotorcraft.noise.settings import load_noise_settings, parse_noise_settings

    noise = study.adapter_config.get("noise")
    if noise is None:
        return ()
    if isinstance(noise, str):
        return load_noise_settings(_config_path(study, "noise")).areas
    return parse_noise_settings(noise, study.file, "adapter.config.noise").areas


@dataclass(frozen=True)
class Corridor:
    """The range a design variable gives a route point (a waypoint or loiter centre) on the map, as in
    Fig. 7.3 of Goulos 2012: a latitude range at fixed longitude, or the reverse, or a box when two
    variables move the same point."""

    point: str
    variables: tuple[str, ...]
    lat_deg: tuple[float, float]
    lon_deg: tuple[float, float]


_POINT = re.compile(r"^([\w-]+)\.(waypoints\[(\d+)\]|centre)\.(lat|lon)_deg$")


def route_corridors(study: StudyInfo) -> tuple[Corridor, ...]:
    """Corridors of the variables that drive route coordinates (``<element>.waypoints[i].lat_deg``,
    ``<element>.centre.lon_deg``: the rotorcraft-mission adapter's input paths), with the other
    coordinate from the validated mission that ``adapter.config.mission`` names (an InputError if it is
    bad). Empty when the study names no mission or has no such variable."""
    from simulators.rotorcraft.mission.mission_file import load_mission

    if not isinstance(study.adapter_config.get("mission"), str):
        return ()
    targets = [(var, _POINT.match(t)) for var in study.variables for t in var.drives]
    targets = [(var, m) for var, m in targets if m]
    if not targets:
        return ()
    mission = load_mission(_config_path(study, "mission"))
    elements = {e.id: e for e in mission.elements}
    points: dict[str, dict[str, Any]] = {}
    for var, m in targets:
        element = elements.get(m.group(1))
        index = None if m.group(3) is None else int(m.group(3))
        if element is None or (index is None and "centre" not in element.points) or (
                index is not None and index >= len(element.waypoints)):
            continue      # not a point of the mission: the study loader reports such a tie
        point = element.points["centre"] if index is None else element.waypoints[index]
        name = f"{m.group(1)}.{m.group(2)}"
        entry = points.setdefault(name, {"lat": (point.lat_deg,) * 2, "lon": (point.lon_deg,) * 2,
                                         "vars": []})
        entry[m.group(4)] = (var.lower, var.upper)
        if var.name not in entry["vars"]:
            entry["vars"].append(var.name)
    return tuple(Corridor(name, tuple(e["vars"]), e["lat"], e["lon"]) for name, e in points.items())
