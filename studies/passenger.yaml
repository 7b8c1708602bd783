# Passenger (air-taxi) mission of the thesis, chapter 7 (Tables 7.4, 7.7): Bo105-like, 14 design variables.
# Design space (ties, corridors, populated area) and pipeline choices: docs/studies.md.
name: passenger
description: >
  Bo105-like air-taxi mission (thesis chapter 7, Tables 7.4, 7.7): Hannover airport -> Messe (3
  passengers board) -> Isernhagen -> airport; 14 design variables.
adapter:
  name: rotorcraft-mission
  config:
    aircraft: aircraft/bo105.yaml
    mission: missions/passenger.yaml
    noise: noise/passenger.yaml         # populated area(s) for EPNL (documented in that file)
    numerics: {time_step_s: 5, dynamic_time_step_s: 1, geodesy: wgs84, decks: true}
variables:
  climb1_alt_ft: {bounds: [1000, 2000], baseline: 1500, units: ft, drives: [climb1.altitude_ft, cruise1.altitude_ft]}
  cruise1_speed_kt: {bounds: [100, 140], baseline: 120, units: kt, drives: [cruise1.airspeed_kt]}
  climb2_alt_ft: {bounds: [1000, 2000], baseline: 1500, units: ft, drives: [climb2.altitude_ft, cruise2.altitude_ft]}
  cruise2_speed_kt: {bounds: [100, 140], baseline: 120, units: kt, drives: [cruise2.airspeed_kt]}
  climb3_alt_ft: {bounds: [1000, 1800], baseline: 1200, units: ft, drives: [climb3.altitude_ft, cruise3.altitude_ft]}
  cruise3_speed_kt: {bounds: [100, 140], baseline: 120, units: kt, drives: [cruise3.airspeed_kt]}
  c1_wp1_lon_deg: {bounds: [9.65408, 9.75408], baseline: 9.70408, units: deg, drives: ["cruise1.waypoints[0].lon_deg"]}
  c1_wp2_lon_deg: {bounds: [9.67306, 9.77306], baseline: 9.72306, units: deg, drives: ["cruise1.waypoints[1].lon_deg"]}
  c1_wp3_lon_deg: {bounds: [9.69204, 9.79204], baseline: 9.74204, units: deg, drives: ["cruise1.waypoints[2].lon_deg"]}
  c1_wp4_lon_deg: {bounds: [9.71102, 9.81102], baseline: 9.76102, units: deg, drives: ["cruise1.waypoints[3].lon_deg"]}
  c2_wp1_lon_deg: {bounds: [9.74900, 9.84900], baseline: 9.79900, units: deg, drives: ["cruise2.waypoints[0].lon_deg"]}
  c2_wp2_lon_deg: {bounds: [9.76800, 9.86800], baseline: 9.81800, units: deg, drives: ["cruise2.waypoints[1].lon_deg"]}
  c2_wp3_lon_deg: {bounds: [9.78700, 9.88700], baseline: 9.83700, units: deg, drives: ["cruise2.waypoints[2].lon_deg"]}
  c2_wp4_lon_deg: {bounds: [9.80600, 9.90600], baseline: 9.85600, units: deg, drives: ["cruise2.waypoints[3].lon_deg"]}
outputs:
  fuel_kg: {units: kg, sense: minimise}
  co2_kg: {units: kg, sense: minimise}
  nox_kg: {units: kg, sense: minimise}
  epnl_db: {units: dB, sense: minimise}
  mission_time_s: {units: s}
  range_km: {units: km}
  max_power_kW: {units: kW}
pipeline:
  # section 7.5; cubic RBF (KPLS degenerated on this DOE: correlation ~0, docs/studies.md)
  - {name: doe, step: doe, method: lhs, samples: 600, criterion: maximin, seed: 2}
  - {name: rsm, step: surrogate, data: doe, method: rbf, per_output: {epnl_db: kriging}}
  - {name: fuel_opt, step: optimise, surrogate: rsm, objective: fuel_kg, tie_break: [epnl_db], refine: true}
  - {name: nox_opt, step: optimise, surrogate: rsm, objective: nox_kg, tie_break: [fuel_kg, epnl_db], refine: true}
  - {name: epnl_opt, step: optimise, surrogate: rsm, objective: epnl_db, tie_break: [fuel_kg], refine: {budget: 60}}
  - {name: rsm_front, step: surrogate, data: [doe, fuel_opt, nox_opt, epnl_opt], method: rbf, per_output: {epnl_db: kriging}, hyperparameters_from: rsm}
  - {name: front, step: pareto, surrogate: rsm_front, objectives: [fuel_kg, epnl_db], points: 21, verify: 21, anchors_from_optima: false, refine: {budget: 150}}
  - {name: front_model, step: pareto_model, pareto: front}
  - {name: pick, step: select, pareto_model: front_model, accept_fuel_increase_pct: 3}
  - {name: report, step: report, contour: {output: fuel_kg, x: cruise1_speed_kt, y: cruise2_speed_kt}}   # Fig. 7.4-style fuel surface
