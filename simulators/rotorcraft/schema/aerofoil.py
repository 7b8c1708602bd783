"""Schema of a Leishman-Beddoes aerofoil constants file (``studies/aerofoils/*.yaml``; Leishman &
Beddoes 1989, Table 1; the constants' meaning in
:mod:`simulators.rotorcraft.rotor.level3.aerofoil_constants`). Time constants are in semichords of
travel and positive; angles in degrees."""

from __future__ import annotations

from simulators.schema_types import Number, Schema, Text, real

Positive = real(gt=0.0)


class IndicialSpec(Schema):
    """Circulatory indicial function 1 - A1 exp(-b1 beta^2 s) - A2 exp(-b2 beta^2 s)."""

    A1: Positive
    A2: Positive
    b1: Positive
    b2: Positive


class SeparationSpec(Schema):
    """The exponential fit of the separation point f(alpha) to the static polar (LB 1989 Eq. 19)."""

    alpha1_deg: real(gt=0.0, lt=90.0)
    S1_deg: Positive
    S2_deg: Positive


class MomentSpec(Schema):
    """C_M = [K0 + K1 (1 - f) + K2 sin(pi f^m)] C_N (LB 1989 Eq. 22)."""

    K0: Number
    K1: Number
    K2: Number
    m: Positive


class DynamicStallSpec(Schema):
    """Leading-edge separation and the shed vortex (LB 1989, section 4)."""

    CN1: Positive
    Tp: Positive
    Tf: Positive
    Tv: Positive
    Tvl: Positive


class AerofoilFile(Schema):
    name: Text | None = None
    reference_mach: real(gt=0.0, lt=1.0, description="the Mach number of the constants (subsonic)")
    lift_slope_per_deg: Positive
    zero_lift_alpha_deg: real(-20.0, 20.0)
    cm0: Number
    indicial: IndicialSpec
    separation: SeparationSpec
    moment: MomentSpec
    chord_force_recovery: real(gt=0.0, le=1.0, description="eta in C_C = eta C_N_alpha alpha_E^2 sqrt(f)")
    dynamic_stall: DynamicStallSpec
