"""Off-design performance by component matching on the scaled generic maps.

The gas generator (one spool carrying one or two compressors, the combustor and the gas-generator
turbine) and the free power turbine are matched in the manner of TURBOMATCH / GSP (thesis sections
6.2.2 and 7.2.2; Walsh & Fletcher 2004, chapter 7 "off-design matching"; Saravanamuttoo et al.,
*Gas Turbine Theory*, section 8.3 "free turbine engine"):

unknowns  the gas-generator spool speed N (relative to design), the flow coefficient phi of each
          compressor and, when the shaft power is prescribed, the stator outlet temperature SOT;
equations (1) the second compressor swallows the first one's flow (two-compressor engines),
          (2) the gas-generator turbine passes W4 sqrt(T4)/P4 at its expansion ratio, which itself
          follows from the spool work balance, (3) the power turbine passes W45 sqrt(T45)/P45 at
          the expansion ratio left to ambient through the exhaust, and (4) the shaft power equals
          the demand. The power turbine runs at its governed (design) physical speed.

The equations of all operating points are solved together by a multi-point Newton-Raphson (each
point's small Jacobian by finite differences, solved as one batch with ``numpy.linalg.solve``; step
limiting and backtracking), and any point it does not converge is retried alone with
``scipy.optimize.root`` (MINPACK hybrd). Initial guesses come from the design-condition running line.
Every function here is vectorised.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import root

from simulators.rotorcraft.atmosphere import P0_PA, T0_K, isa

from . import components as cmp
from . import gas_properties as gp
from .definition import Engine
from .design_point import DesignPoint, design_point
from .maps import GENERIC_SHAPES, compressor_map, turbine_efficiency_rel, turbine_flow_capacity_rel

_LOWER = {"N": 0.25, "phi": 0.6, "tau": 0.25}
_UPPER = {"N": 1.4, "phi": 1.4, "tau": 1.6}
_TOL = 1e-9
_TURBINE_ITER = 5


@dataclass(frozen=True)
class InletState:
    """Engine-face total state and the ambient pressure the exhaust discharges to (arrays)."""

    T2_K: np.ndarray
    p2_Pa: np.ndarray
    p_amb_Pa: np.ndarray


def flatten(inlet: InletState, value) -> tuple[InletState, np.ndarray, tuple[int, ...]]:
    """Broadcast an inlet state with a per-point value; return flat float arrays and the shape."""
    T2, p2, pa, v = np.broadcast_arrays(inlet.T2_K, inlet.p2_Pa, inlet.p_amb_Pa, np.asarray(value, float))
    flat = InletState(T2.ravel().astype(float), p2.ravel().astype(float), pa.ravel().astype(float))
    return flat, v.ravel().astype(float), T2.shape


def inlet_state(engine: Engine, altitude_m, mach, isa_dev_K=0.0) -> InletState:
    """Engine-face state at flight condition (ISA + deviation; intake ram recovery and loss)."""
    atm = isa(altitude_m, isa_dev_K)
    T0, p0, m = np.broadcast_arrays(atm.temperature_K, atm.pressure_Pa, np.asarray(mach, dtype=float))
    T2, p2 = cmp.intake(T0, p0, m, engine.ram_recovery, engine.intake_pressure_loss)
    return InletState(np.asarray(T2, dtype=float), np.asarray(p2, dtype=float), np.asarray(p0, dtype=float))


class OffDesignModel:
    """The matched engine: design point, scaled maps and the off-design solver.

    ``OffDesignModel(engine)`` computes the design point; ``solve_sot`` and ``solve_power`` return
    dicts of arrays (the operating points) with a boolean ``converged``."""

    def __init__(self, engine: Engine):
        self.engine = engine
        self.design: DesignPoint = design_point(engine)
        self.shapes = tuple(GENERIC_SHAPES[c.map_shape] for c in engine.compressors)
        self.n_comp = len(engine.compressors)
        self.tau_design = self.design.sot_K / self.design.T2_K
        self._line = None

    # ----------------------------------------------------------------------------------------------
    def _compressors(self, N: np.ndarray, xc: np.ndarray, T2: np.ndarray, p2: np.ndarray, res: list,
                     state: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The compressors in series at gas-generator speed ``N`` and map lines ``xc[:, 1:]``: their
        mass flow (the first's; the flow-matching residuals of the others are appended to ``res``),
        absorbed power and exit temperature / pressure; each one's map point goes into ``state``."""
        d, e = self.design, self.engine
        T_in, p_in = T2, p2
        comp_power = np.zeros_like(T2)
        w = None
        for i, (spec, shape) in enumerate(zip(e.compressors, self.shapes, strict=True)):
            nc = N * np.sqrt(d.compressor_inlet_T_K[i] / T_in)
            mp = compressor_map(shape, nc, xc[:, 1 + i])
            w_i = (mp.corrected_flow_rel * d.compressor_corrected_flow_kg_s[i]
                   * (p_in / P0_PA) / np.sqrt(T_in / T0_K))
            if w is None:
                w = w_i
            else:
                res.append(w_i / w - 1.0)
            dh_is = np.maximum(mp.work_coefficient_rel * d.compressor_work_coefficient[i] * T_in, 1.0)
            eta = np.clip(mp.efficiency_rel * d.compressor_efficiency[i], 0.05, 1.0)
            T_out, pr = cmp.compressor_exit(T_in, dh_is, eta)
            comp_power = comp_power + w * (gp.enthalpy(T_out) - gp.enthalpy(T_in))
            state[f"{spec.name}_corrected_speed_rel"] = nc
            state[f"{spec.name}_beta"] = mp.beta
            state[f"{spec.name}_pressure_ratio"] = pr
            state[f"{spec.name}_corrected_flow_kg_s"] = w * np.sqrt(T_in / T0_K) / (p_in / P0_PA)
            state[f"{spec.name}_efficiency"] = eta
            T_in, p_in = T_out, p_in * pr
        return w, comp_power, T_in, p_in

    def cycle(self, inlet: InletState, x: np.ndarray, sot_K=None, power_W=None):
        """Evaluate the cycle at unknowns ``x`` (n, k): [N, phi_1..phi_c, (tau_rel if power given)].

        Returns (residuals (n, k), state dict)."""
        d, e = self.design, self.engine
        x = np.asarray(x, dtype=float)
        kinds = ["N"] + ["phi"] * self.n_comp + ([] if power_W is None else ["tau"])
        lo = np.array([_LOWER[k] for k in kinds])
        hi = np.array([_UPPER[k] for k in kinds])
        xc = np.clip(x, lo, hi)
        penalty = 10.0 * (x - xc)
        N = xc[:, 0]
        T2, p2, p_amb = inlet.T2_K, inlet.p2_Pa, inlet.p_amb_Pa
        res = []
        state: dict[str, np.ndarray] = {}
        w, comp_power, t3, p3 = self._compressors(N, xc, T2, p2, res, state)
        if power_W is None:
            sot = np.broadcast_to(np.asarray(sot_K, dtype=float), T2.shape)
        else:
            sot = xc[:, -1] * self.tau_design * T2
        f_ov = cmp.overall_fuel_air_ratio(t3, sot, e.combustion_efficiency, e.fuel_lhv_J_kg)
        f_ov = np.maximum(f_ov, 1e-5)
        wf = f_ov * w
        f_comb = f_ov / (1.0 - e.ngv_cooling_fraction)
        tet = cmp.combustor_exit_temperature(t3, f_comb, e.combustion_efficiency, e.fuel_lhv_J_kg,
                                             T_guess_K=sot)
        p4 = p3 * (1.0 - e.combustor_pressure_loss)
        w4 = w + wf
        work = comp_power / e.spool_mechanical_efficiency / w4
        t45 = cmp.turbine_exit_for_work(sot, f_ov, work)
        eta_ggt = np.full_like(T2, e.ggt_isentropic_efficiency)
        for _ in range(_TURBINE_ITER):
            dh_is = work / eta_ggt
            nu_rel = N * np.sqrt(d.ggt_isentropic_drop_J_kg / dh_is)
            eta_ggt = e.ggt_isentropic_efficiency * turbine_efficiency_rel(nu_rel)
        dh_is = work / eta_ggt
        h_max = gp.enthalpy(sot, f_ov) - gp.enthalpy(np.full_like(sot, 250.0), f_ov)
        dh_is = np.minimum(dh_is, 0.95 * h_max)
        pr_ggt = cmp.turbine_pressure_ratio_for_drop(sot, dh_is, f_ov)
        q4 = w4 * np.sqrt(sot) / p4
        res.append(q4 / (d.ggt_flow_capacity * turbine_flow_capacity_rel(pr_ggt, d.ggt_pressure_ratio)) - 1.0)
        p45 = p4 / pr_ggt
        p5 = cmp.exhaust_turbine_exit_pressure(p_amb, e.exhaust_pressure_loss)
        pr_pt_raw = p45 / p5
        pr_pt = np.maximum(pr_pt_raw, 1.0005)
        q45 = w4 * np.sqrt(t45) / p45
        res.append(q45 / (d.pt_flow_capacity * turbine_flow_capacity_rel(pr_pt, d.pt_pressure_ratio)) - 1.0
                   - 5.0 * (pr_pt - pr_pt_raw))
        dh_is_pt = cmp.turbine_isentropic_drop(t45, pr_pt, f_ov)
        nu_pt = np.sqrt(d.pt_isentropic_drop_J_kg / dh_is_pt)
        eta_pt = e.pt_isentropic_efficiency * turbine_efficiency_rel(nu_pt)
        dh_pt = eta_pt * dh_is_pt
        egt = cmp.turbine_exit_for_work(t45, f_ov, dh_pt)
        power = w4 * dh_pt * e.pt_mechanical_efficiency
        if power_W is not None:
            res.append(power / np.asarray(power_W, dtype=float) - 1.0)
        r = np.stack(res, axis=1) + penalty
        state.update(
            shaft_power_W=power, fuel_flow_kg_s=wf, air_mass_flow_kg_s=w, sot_K=sot, tet_K=tet, egt_K=egt,
            t45_K=t45, p45_Pa=p45, t3_K=t3, p3_Pa=p3, opr=p3 / p2, far_overall=f_ov, far_combustor=f_comb,
            ngg_rel=N, ngg_corrected_rel=N * np.sqrt(d.T2_K / T2), ggt_pressure_ratio=pr_ggt,
            pt_pressure_ratio=pr_pt_raw, ggt_efficiency=eta_ggt, pt_efficiency=eta_pt,
            T2_K=T2, p2_Pa=p2, p_amb_Pa=p_amb,
        )
        return r, state

    # ----------------------------------------------------------------------------------------------
    def _solve(self, inlet: InletState, x0: np.ndarray, sot_K=None, power_W=None):
        """Newton-Raphson on all points at once (block-diagonal finite-difference Jacobian, step
        limiting and backtracking), then ``scipy.optimize.root`` (hybr) point by point for any point
        Newton did not converge."""
        n, k = x0.shape
        x = x0.astype(float).copy()

        def sub(idx, arr):
            return None if arr is None else np.broadcast_to(np.asarray(arr, dtype=float), (n,))[idx]

        def inlet_of(idx):
            return InletState(inlet.T2_K[idx], inlet.p2_Pa[idx], inlet.p_amb_Pa[idx])

        def resid(idx, z):
            with np.errstate(all="ignore"):
                r, _ = self.cycle(inlet_of(idx), z, sub(idx, sot_K), sub(idx, power_W))
            return np.where(np.isfinite(r), r, 1e3)

        all_idx = np.arange(n)
        r = resid(all_idx, x)
        norm = np.max(np.abs(r), axis=1)
        for _ in range(40):
            act = np.flatnonzero(norm >= _TOL)
            if act.size == 0:
                break
            xa, ra = x[act], r[act]
            J = np.empty((act.size, k, k))
            h = 1e-7
            for j in range(k):
                zp = xa.copy()
                zp[:, j] += h
                J[:, :, j] = (resid(act, zp) - ra) / h
            try:
                dx = np.linalg.solve(J, -ra[:, :, None])[:, :, 0]
            except np.linalg.LinAlgError:
                dx = -ra * 0.1
            dx = np.where(np.isfinite(dx), dx, 0.0)
            big = np.max(np.abs(dx), axis=1)
            dx *= np.minimum(1.0, 0.15 / np.maximum(big, 1e-300))[:, None]
            lam = np.ones(act.size)
            for _ in range(6):
                xt = xa + lam[:, None] * dx
                rt = resid(act, xt)
                nt = np.max(np.abs(rt), axis=1)
                better = (nt < norm[act] * (1.0 - 1e-4 * lam)) | (lam < 0.02)
                if np.all(better):
                    break
                lam = np.where(better, lam, 0.5 * lam)
            x[act], r[act], norm[act] = xt, rt, nt
        converged = norm < _TOL
        for i in np.flatnonzero(~converged):          # scipy fallback, one point at a time
            idx = np.array([i])
            sol = root(lambda z, idx=idx: resid(idx, z[None, :])[0], x0[i], method="hybr",
                       options={"xtol": 1e-12, "maxfev": 150})
            ri = resid(idx, sol.x[None, :])[0]
            if np.max(np.abs(ri)) < _TOL:
                x[i], converged[i] = sol.x, True
        with np.errstate(all="ignore"):
            r, state = self.cycle(inlet, x, sot_K, power_W)
        kinds = ["N"] + ["phi"] * self.n_comp + ([] if power_W is None else ["tau"])
        inside = np.all((x >= np.array([_LOWER[q] for q in kinds]))
                        & (x <= np.array([_UPPER[q] for q in kinds])), axis=1)
        state["converged"] = converged & inside & (state["pt_pressure_ratio"] > 1.001)
        return state

    # ----------------------------------------------------------------------------------------------
    def running_line(self) -> dict[str, np.ndarray]:
        """The design-condition running line from 30 % to 125 % of the design SOT/T2 (guess table).

        Marched outwards from the design point in steps, each step solved from the previous one."""
        if self._line is None:
            d = self.design
            one = InletState(np.array([d.T2_K]), np.array([d.p2_Pa]), np.array([d.p_amb_Pa]))
            taus, powers, xs = [1.0], [d.shaft_power_W], [np.ones(1 + self.n_comp)]
            for direction in (-1.0, 1.0):
                x = np.ones((1, 1 + self.n_comp))
                tau = 1.0
                step = 0.05
                while True:
                    tau_next = tau + direction * step
                    if tau_next < 0.3 or tau_next > 1.25:
                        break
                    st = self._solve(one, x.copy(), sot_K=tau_next * self.tau_design * d.T2_K)
                    if not st["converged"][0] or st["shaft_power_W"][0] <= 0.0:
                        break
                    x = np.concatenate([st["ngg_rel"][:, None], self._phis(st)], axis=1)
                    tau = tau_next
                    taus.append(tau)
                    powers.append(st["shaft_power_W"][0])
                    xs.append(x[0])
            order = np.argsort(taus)
            self._line = {"tau_rel": np.array(taus)[order],
                          "power_rel": np.array(powers)[order] / d.shaft_power_W,
                          "x": np.array(xs)[order]}
        return self._line

    def _phis(self, state) -> np.ndarray:
        cols = []
        for c, s in zip(self.engine.compressors, self.shapes, strict=True):
            cols.append(s.phi_surge + state[f"{c.name}_beta"] * (s.phi_choke - s.phi_surge))
        return np.stack(cols, axis=1)

    def _guess(self, inlet: InletState, tau_rel=None, referred_power_rel=None) -> np.ndarray:
        line = self.running_line()
        theta = inlet.T2_K / self.design.T2_K
        if tau_rel is not None:
            key, q = line["tau_rel"], tau_rel
        else:
            key, q = line["power_rel"], referred_power_rel
        cols = [np.interp(q, key, line["x"][:, j]) for j in range(line["x"].shape[1])]
        x = np.stack(cols, axis=1)
        x[:, 0] = x[:, 0] * np.sqrt(theta)                # corrected -> physical speed
        if referred_power_rel is not None:
            x = np.concatenate([x, np.interp(q, key, line["tau_rel"])[:, None]], axis=1)
        return x

    # ----------------------------------------------------------------------------------------------
    def solve_sot(self, inlet: InletState, sot_K) -> dict[str, np.ndarray]:
        """Operating points at prescribed stator outlet temperature (arrays broadcast)."""
        inl, sot, shape = flatten(inlet, sot_K)
        x0 = self._guess(inl, tau_rel=sot / (self.tau_design * inl.T2_K))
        st = self._solve(inl, x0, sot_K=sot)
        return {k: v.reshape(shape) for k, v in st.items()}

    def solve_power(self, inlet: InletState, power_W) -> dict[str, np.ndarray]:
        """Operating points at prescribed shaft power per engine (arrays broadcast)."""
        inl, pw, shape = flatten(inlet, power_W)
        d = self.design
        referred = pw / ((inl.p2_Pa / d.p2_Pa) * np.sqrt(inl.T2_K / d.T2_K)) / d.shaft_power_W
        x0 = self._guess(inl, referred_power_rel=referred)
        st = self._solve(inl, x0, power_W=pw)
        return {k: v.reshape(shape) for k, v in st.items()}
