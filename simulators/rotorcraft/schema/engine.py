"""Schema of an engine file (``studies/engines/*.yaml``; docs/engine.md): design point, components,
power ratings and emission reference modes of a turboshaft engine. Efficiencies and pressure losses are
fractions; the ranges bound what a component-matching model of a turboshaft can mean."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from simulators.rotorcraft.engine.maps import GENERIC_SHAPES
from simulators.schema_types import NonEmptyText, Schema, Text, input_error, real

MapShape = Literal[tuple(sorted(GENERIC_SHAPES))]  # type: ignore[valid-type]
#: the range of each fraction, the same for every component that has it
PressureLoss = real(0.0, 0.3)
IsentropicEfficiency = real(0.3, 1.0)
MechanicalEfficiency = real(0.5, 1.0)


class DesignPoint(Schema):
    altitude_m: real(-500.0, 10000.0) = 0.0
    isa_dev_K: real(-60.0, 60.0) = 0.0
    mach: real(0.0, 0.6) = 0.0
    air_mass_flow_kg_s: real(gt=0.0)
    sot_K: real(800.0, 2000.0)


class Intake(Schema):
    pressure_loss: PressureLoss
    ram_recovery: real(0.0, 1.0)


class Compressor(Schema):
    name: Text | int
    map: MapShape
    pressure_ratio: real(gt=1.0, le=40.0)
    isentropic_efficiency: IsentropicEfficiency


class Spool(Schema):
    mechanical_efficiency: MechanicalEfficiency
    speed_limit_rel: real(0.8, 1.5)


class Combustor(Schema):
    pressure_loss: PressureLoss
    efficiency: real(0.5, 1.0)
    fuel_lhv_MJ_per_kg: real(10.0, 130.0)
    ngv_cooling_fraction: real(0.0, 0.3)


class Turbine(Schema):
    isentropic_efficiency: IsentropicEfficiency


class PowerTurbine(Turbine):
    mechanical_efficiency: MechanicalEfficiency


class Exhaust(Schema):
    pressure_loss: PressureLoss


class RatingEntry(Schema):
    power_kW: real(gt=0.0)
    sot_limit_K: real(500.0, 2000.0)
    note: Any = None


class Ratings(Schema):
    take_off: RatingEntry
    max_continuous: RatingEntry
    max_contingency: RatingEntry


class EmissionMode(Schema):
    name: Text | int
    fuel_flow_kg_s: real(gt=0.0)
    ei_nox_g_per_kg: real(gt=0.0)
    ei_hc_g_per_kg: real(gt=0.0)
    ei_co_g_per_kg: real(gt=0.0)


class Emissions(Schema):
    ei_co2_g_per_kg: real(gt=0.0)
    ei_h2o_g_per_kg: real(gt=0.0)
    nox_pressure_exponent: real(0.0, 1.0)
    co_hc_pressure_exponent: real(-3.0, 0.0)
    reference_mode_for_fuel_ratio: Text | int
    reference_modes: Annotated[tuple[EmissionMode, ...], Field(min_length=2)]

    @model_validator(mode="after")
    def _known_reference_mode(self):
        names = [str(m.name) for m in self.reference_modes]
        if str(self.reference_mode_for_fuel_ratio) not in names:
            raise input_error("reference_mode_for_fuel_ratio", f"one of the reference mode names {names}",
                              self.reference_mode_for_fuel_ratio)
        return self


class EngineFile(Schema):
    name: NonEmptyText
    description: Any = None
    design_point: DesignPoint
    intake: Intake
    compressors: Annotated[tuple[Compressor, ...], Field(min_length=1, max_length=2)]
    gas_generator_spool: Spool
    combustor: Combustor
    gas_generator_turbine: Turbine
    power_turbine: PowerTurbine
    exhaust: Exhaust
    ratings: Ratings
    idle_power_fraction_of_max_contingency: real(gt=0.0, le=1.0)
    emissions: Emissions
    calibration_targets: Any = None
