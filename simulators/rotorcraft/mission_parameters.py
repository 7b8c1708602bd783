"""Data-file parameters of the ``rotorcraft-mission`` adapter (uncertainty studies): the numeric keys of
the aircraft and engine files, overridable per evaluation (:mod:`simulators.data_parameters`), the model
rebuilt from the overridden files, the check of a value against the files' loaders, and the noise-source
database of changed aircraft parameters (:mod:`simulators.rotorcraft.noise.parameter_source`).
A mixin of :class:`simulators.rotorcraft.mission_adapter.MissionAdapter` (it uses the adapter's
``_path``, ``_load_aircraft``, ``_engine_path``, ``_numerics`` and ``_noise_settings``)."""

from __future__ import annotations

import contextlib
import json
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import yaml

from simulators.adapter import Port
from simulators.data_file import load_yaml_mapping
from simulators.errors import InputError
from simulators.rotorcraft.performance import PowerModel


@contextlib.contextmanager
def _named_as(tmp: str, files: Mapping[str, Path]) -> Iterator[None]:
    """Re-raise a loader's :class:`InputError` about an overridden copy in the temporary folder ``tmp``
    as one about the data file it copies (``files``: {file kind: path}; the copy's line numbers are not
    the file's, so no line), the parameter values named: the temporary file is gone by then."""
    try:
        yield
    except InputError as exc:
        if exc.file is None or not exc.file.startswith(tmp):
            raise
        name = Path(exc.file).name
        original = next((str(p) for p in files.values() if p.name == name), exc.file)
        raise InputError(original, exc.key, f"{exc.expected} (with the parameter values)",
                         got=exc.got) from None


class DataFileParameters:
    """The mission adapter's data-file parameters (see the module docstring)."""

    def _data_files(self) -> dict[str, Path]:
        return {"aircraft": self._path("aircraft"), "engine": self._engine_path(self._load_aircraft())}

    def parameters(self) -> dict[str, Port]:
        """Numeric keys of the aircraft and engine files, ``aircraft:<path>`` / ``engine:<path>``
        (:mod:`simulators.data_parameters`), overridable per evaluation (uncertainty studies)."""
        from simulators.data_parameters import parameter_ports

        files = self._data_files()
        return parameter_ports({k: load_yaml_mapping(p, f"{k} file").data for k, p in files.items()})

    def _with_parameters(self, inputs: Mapping[str, float]):
        """(mission inputs, aircraft, power model, powerplant) for an evaluation's inputs: the set-up
        model, or one rebuilt from the data files with the inputs' ``aircraft:`` / ``engine:`` values
        (kept for later evaluations with the same values; solved directly, without decks)."""
        import tempfile

        from simulators.data_parameters import overridden, split_inputs
        from simulators.rotorcraft.engine import Powerplant, load_engine

        design, overrides = split_inputs(inputs)
        if not overrides:
            return design, self._aircraft, self._power_model, self._powerplant
        token = json.dumps(overrides, sort_keys=True)
        models = self.__dict__.setdefault("_parameter_models", {})
        if token not in models:
            files = self._data_files()
            unknown = sorted(set(overrides) - set(files))
            if unknown:
                raise KeyError(f"no data file {unknown[0]!r} (aircraft, engine)")
            raws = {k: overridden(load_yaml_mapping(p, f"{k} file").data, overrides.get(k, {}))
                    for k, p in files.items()}
            with tempfile.TemporaryDirectory(prefix="rotorstudy-parameters-") as tmp:
                engine_file = Path(tmp) / files["engine"].name
                engine_file.write_text(yaml.safe_dump(raws["engine"]))
                raws["aircraft"]["powerplant"]["engine_file"] = str(engine_file)
                aircraft_file = Path(tmp) / files["aircraft"].name
                aircraft_file.write_text(yaml.safe_dump(raws["aircraft"]))
                with _named_as(tmp, files):
                    aircraft = self._load_aircraft_from(aircraft_file)
                    engine = load_engine(engine_file)
            # direct solution, no decks: a parameter set serves a few designs, and building a deck for each
            # set would cost minutes (the decks of the file's model are unchanged)
            decks = False
            while len(models) >= 4:  # a few parameter sets at a time: a sample row's designs come together
                models.pop(next(iter(models)))
            models[token] = (aircraft, PowerModel(aircraft, decks=decks),
                             Powerplant(engine, aircraft.n_engines, decks=decks))
        return (design, *models[token])

    def check_parameters(self, values: Mapping[str, float]) -> None:
        """Raise the loader's :class:`InputError` if the aircraft or engine file with the parameter
        ``values`` (``aircraft:<path>`` / ``engine:<path>``) is not valid (schema ranges)."""
        from simulators.data_parameters import split_inputs

        overrides = split_inputs(values)[1]
        if "aircraft" in overrides:
            self._aircraft_with(overrides["aircraft"])
        if "engine" in overrides:
            self._with_parameters({f"engine:{k}": v for k, v in overrides["engine"].items()})

    def _aircraft_with(self, values: Mapping[str, float]):
        """The aircraft of the file with the aircraft-file parameters ``values`` {key path: value}."""
        import tempfile

        from simulators.data_parameters import overridden

        raw = overridden(load_yaml_mapping(self._path("aircraft"), "aircraft file").data, values)
        raw["powerplant"]["engine_file"] = str(Path(self._load_aircraft().engine_file).resolve())
        with tempfile.TemporaryDirectory(prefix="rotorstudy-parameters-") as tmp:
            path = Path(tmp) / self._path("aircraft").name
            path.write_text(yaml.safe_dump(raw))
            with _named_as(tmp, {"aircraft": self._path("aircraft")}):
                return self._load_aircraft_from(path)

    def _noise_database(self, inputs: Mapping[str, Any]):
        """Noise-source database of an evaluation that sets aircraft-file parameters, interpolated in them
        between node databases (:mod:`simulators.rotorcraft.noise.parameter_source`, node spacing
        ``numerics.source_parameter_step``); None for the set-up model or a hemisphere file."""
        from simulators.data_parameters import numeric_leaves, split_inputs

        settings = self._noise_settings
        values = split_inputs(inputs)[1].get("aircraft", {})
        if not values or settings is None or settings.source.hemispheres is not None:
            return None
        token = json.dumps(values, sort_keys=True)
        cache = self.__dict__.setdefault("_parameter_sources", {})
        if token not in cache:
            from simulators.rotorcraft.noise.parameter_source import interpolated_database
            from simulators.rotorcraft.noise.rotor_source import source_database

            leaves = numeric_leaves(load_yaml_mapping(self._path("aircraft"), "aircraft file").data)
            while len(cache) >= 4:
                cache.pop(next(iter(cache)))
            cache[token] = interpolated_database(
                self._aircraft_with, {k: leaves[k] for k in values}, values,
                lambda aircraft: source_database(aircraft, settings.source),
                float(self._numerics()["source_parameter_step"]))
        return cache[token]

    def _load_aircraft_from(self, path: Path):
        """The aircraft of ``path`` with the study's rotor model and fuselage interference (``_select``)."""
        from simulators.rotorcraft.aircraft import load_aircraft

        return self._select(load_aircraft(path))
