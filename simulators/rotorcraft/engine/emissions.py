"""Emission indices of a turboshaft operating point.

- CO2 and H2O: fixed emission indices per kg of fuel (engine file: 3160 and 1230 g/kg, the values of
  pycontrails' JetA fuel citing Lee et al. 2021, Atmos. Environ. 244; issue 3 asks for 3.16 kg/kg).
- NOx: the P3-T3 method (ICAO Doc 9889, Airport Air Quality Manual, section 3.4; Norman, Lister &
  Lecht, QinetiQ 2003): the sea-level emission index is a function of the combustor inlet
  temperature only, EI_SL(T3); at altitude EI = EI_SL(T3) (P3 / P3_SL(T3))**n, P3_SL(T3) being the
  combustor inlet pressure of the sea-level-static engine at the same T3, with n = 0.4. No humidity
  correction (dry ISA air). EI_SL(T3) = exp(a + b T3), least squares over the published reference
  modes (the FOCA / Open-ALAQS 250-C20B data), each mode being placed on the model's own sea-level
  static ISA running line at the same fraction of the take-off fuel flow as in the published data.
- CO and HC: the same reference modes, interpolated log-linearly in T3 (continued 100 K beyond the
  end modes along the end segments, then flat),
  with a pressure correction (P3 / P3_SL(T3))**m, m = -1 (the delta**-1.02 of Boeing Fuel Flow
  Method 2, DuBois & Paynter, SAE 2006-01-1987).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .definition import Engine


@dataclass(frozen=True)
class EmissionsModel:
    """Reference curves (numpy arrays over the sea-level static running line, increasing T3)."""

    ei_co2_g_per_kg: float
    ei_h2o_g_per_kg: float
    nox_exponent: float
    co_hc_exponent: float
    nox_ln_coeffs: tuple[float, float]       # ln EI_NOx,SL = a + b T3
    sls_t3_K: np.ndarray                     # running line, increasing
    sls_p3_Pa: np.ndarray
    mode_t3_K: np.ndarray                    # reference modes, increasing T3
    mode_ln_co: np.ndarray
    mode_ln_hc: np.ndarray
    mode_names: tuple[str, ...]

    def indices(self, t3_K, p3_Pa) -> dict[str, np.ndarray]:
        """Emission indices g/kg fuel at combustor inlet state (arrays broadcast)."""
        t3 = np.asarray(t3_K, dtype=float)
        p3 = np.asarray(p3_Pa, dtype=float)
        p3_sl = np.interp(t3, self.sls_t3_K, self.sls_p3_Pa)
        # beyond the running line: the isentropic-like trend P3 ~ T3**3.5 from the end points
        p3_sl = np.where(t3 < self.sls_t3_K[0], self.sls_p3_Pa[0] * (t3 / self.sls_t3_K[0]) ** 3.5, p3_sl)
        p3_sl = np.where(t3 > self.sls_t3_K[-1], self.sls_p3_Pa[-1] * (t3 / self.sls_t3_K[-1]) ** 3.5, p3_sl)
        ratio = np.clip(p3 / p3_sl, 1e-3, 1e3)
        a, b = self.nox_ln_coeffs
        nox = np.exp(a + b * t3) * ratio ** self.nox_exponent
        co = np.exp(np.interp(t3, self.mode_t3_K, self.mode_ln_co)) * ratio ** self.co_hc_exponent
        hc = np.exp(np.interp(t3, self.mode_t3_K, self.mode_ln_hc)) * ratio ** self.co_hc_exponent
        shape = np.broadcast(t3, p3).shape
        return {"ei_nox_g_per_kg": nox, "ei_co_g_per_kg": co, "ei_uhc_g_per_kg": hc,
                "ei_co2_g_per_kg": np.full(shape, self.ei_co2_g_per_kg),
                "ei_h2o_g_per_kg": np.full(shape, self.ei_h2o_g_per_kg)}


def build_emissions_model(engine: Engine, sls_line: dict[str, np.ndarray]) -> EmissionsModel:
    """Anchor the reference curves on the engine's sea-level static ISA running line.

    ``sls_line`` holds increasing arrays ``shaft_power_W``, ``fuel_flow_kg_s``, ``t3_K``, ``p3_Pa`` of
    the engine at sea level static ISA (from the direct solve or the deck). The take-off point is the
    take-off rating power (limited by its SOT limit)."""
    em = engine.emissions
    wf, t3, p3, pw = (np.asarray(sls_line[k], dtype=float)
                      for k in ("fuel_flow_kg_s", "t3_K", "p3_Pa", "shaft_power_W"))
    ref = next(m for m in em.modes if m.name == em.reference_mode_for_fuel_ratio)
    p_to = min(engine.ratings["take_off"].power_W, float(sls_line.get("take_off_power_W", np.inf)))
    wf_to = float(np.interp(p_to, pw, wf))
    mode_wf = np.array([m.fuel_flow_kg_s / ref.fuel_flow_kg_s * wf_to for m in em.modes])
    # modes whose fuel flow the model's running line does not reach (the lossy 250-C20B cycle of
    # Table 7.2 burns more at idle than FOCA's ground idle) are left out of the fits
    on_line = (mode_wf >= wf.min()) & (mode_wf <= wf.max() * (1 + 1e-9))
    used = [m for m, ok in zip(em.modes, on_line, strict=True) if ok]
    if len(used) < 2:   # the engine file's data, not a bug: one line naming the file and the key
        from simulators.errors import InputError

        expected = (f"two or more modes on the sea-level running line ({wf.min():.3g}-{wf.max():.3g} "
                    f"kg/s, fuel flows scaled to {em.reference_mode_for_fuel_ratio})")
        got = ", ".join(f"{m.name} {w:.3g}" for m, w in zip(em.modes, mode_wf, strict=True))
        raise InputError(engine.source_file or engine.name, "emissions.reference_modes", expected, got=got)
    mode_t3 = np.interp(mode_wf[on_line], wf, t3)
    ln_nox = np.log([m.ei_nox_g_per_kg for m in used])
    b, a = np.polyfit(mode_t3, ln_nox, 1)
    order = np.argsort(mode_t3)
    t3_sorted = mode_t3[order]
    ln_co = np.log([used[i].ei_co_g_per_kg for i in order])
    ln_hc = np.log([used[i].ei_hc_g_per_kg for i in order])
    # one node each side, 100 K beyond the end modes, continuing the end segments (then flat)
    t3_ext, ln_co = _extend(t3_sorted, ln_co)
    _, ln_hc = _extend(t3_sorted, ln_hc)
    return EmissionsModel(
        ei_co2_g_per_kg=em.ei_co2_g_per_kg, ei_h2o_g_per_kg=em.ei_h2o_g_per_kg,
        nox_exponent=em.nox_pressure_exponent, co_hc_exponent=em.co_hc_pressure_exponent,
        nox_ln_coeffs=(float(a), float(b)), sls_t3_K=t3, sls_p3_Pa=p3,
        mode_t3_K=t3_ext, mode_ln_co=ln_co, mode_ln_hc=ln_hc,
        mode_names=tuple(used[i].name for i in order),
    )


def _extend(x: np.ndarray, y: np.ndarray, dx: float = 100.0):
    """Add a node ``dx`` beyond each end, continuing the end segments' slopes (log-linear in T3)."""
    lo = y[0] - (y[1] - y[0]) / (x[1] - x[0]) * dx
    hi = y[-1] + (y[-1] - y[-2]) / (x[-1] - x[-2]) * dx
    return np.concatenate([[x[0] - dx], x, [x[-1] + dx]]), np.concatenate([[lo], y, [hi]])
