# Offshore oil-and-gas mission of the thesis, chapter 6 (Table 6.4): SA 330-like; modelled, not matched
# to Table 6.5 (docs/studies.md); the design variables are for exploration.
name: oag
description: SA 330-like oil and gas mission of thesis chapter 6
adapter:
  name: rotorcraft-mission
  config:
    aircraft: aircraft/puma.yaml
    mission: missions/oag.yaml
    numerics: {time_step_s: 5, dynamic_time_step_s: 1, geodesy: wgs84, decks: true}
variables:
  cruise1_alt_m: {bounds: [300, 1200], baseline: 900, units: m, drives: [climb1.altitude_m, cruise1.altitude_m]}
  cruise1_speed_m_s: {bounds: [40, 70], baseline: 60, units: m/s, drives: [cruise1.airspeed_m_s]}
outputs:
  fuel_kg: {units: kg, sense: minimise}
  co2_kg: {units: kg}
  nox_kg: {units: kg}
  mission_time_s: {units: s}
  range_km: {units: km}
  max_power_kW: {units: kW}
pipeline:
  - {name: doe, step: doe, method: lhs, samples: 40, criterion: maximin, seed: 6}
