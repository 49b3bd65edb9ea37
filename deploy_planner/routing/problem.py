"""The deployment route as a :class:`~deploy_planner.optimise.problem.RouteProblem`,
and the conversion of optimised routes into domain :class:`~deploy_planner.model.Plan` s.

One ``evaluate_partial`` call advances a whole population (one generation of a
swarm) through :meth:`RouteModel.advance`; states are rows of a float array.
"""
from __future__ import annotations

from typing import List, Optional, Sequence

import numpy as np

from ..astro.constants import DAY
from ..astro.epochs import jd_to_iso
from ..model import Constraints, Leg, Manifest, Orbit, Plan, Release
from ..transfers.analytical.estimate import estimate_dv
from ..transfers.leg import STATUS_NAMES
from . import legs as L
from .route import REC, RouteModel


class DeploymentProblem:
    """RouteProblem over a :class:`RouteModel` (docs/optimisers.md, RouteProblem)."""

    def __init__(self, model: RouteModel):
        self.model = model
        self.n_satellites = model.N
        self.leg_lower = model.leg_lower.copy()
        self.leg_upper = model.leg_upper.copy()
        self.leg_integer = model.leg_integer.copy()
        self.leg_names = list(model.free)
        self.n_calls = 0
        self.n_rows = 0

    @classmethod
    def from_manifest(cls, manifest: Manifest, constraints: Optional[Constraints] = None):
        return cls(RouteModel(manifest, constraints))

    def initial_state(self) -> np.ndarray:
        return self.model.initial_state()

    def evaluate_partial(self, prefix_state, order_block, leg_vars):
        order_block = np.atleast_2d(np.asarray(order_block, dtype=np.int64))
        n = order_block.shape[0]
        if self.model.k == 0:
            leg_vars = np.zeros((n, 0))
        S, _ = self.model.advance(np.asarray(prefix_state, dtype=float), order_block, leg_vars)
        self.n_calls += 1
        self.n_rows += n
        return self.model.objectives(S), S

    def evaluate(self, orders, leg_vars) -> np.ndarray:
        """Penalised objectives of complete routes (n, 2)."""
        return self.evaluate_partial(self.initial_state(), orders, leg_vars)[0]

    def heuristic(self) -> np.ndarray:
        """P-ACO eta (N+1, N): 1 / (1 + dv / v_ref) of the analytical estimate between the
        orbits at the start epoch (row 0 from the start orbit), v_ref = 1 km/s."""
        m = self.model
        K = m.K[:m.N]
        src = np.vstack([m.start_kep[None, :], K])
        eta = np.empty((m.N + 1, m.N))
        for a in range(m.N + 1):
            dv = estimate_dv(m.mu, m.radius, m.j2, src[a:a + 1].copy(), np.ascontiguousarray(K),
                             np.zeros(1))
            eta[a] = 1.0 / (1.0 + dv)
        return eta


def _leg_from_record(model: RouteModel, rec: np.ndarray) -> Leg:
    kind = L.KIND_NAMES[int(rec[REC["kind"]])]
    lt = model.low_thrust
    if kind == "j2_drift" and lt:
        kind = "low_thrust_j2_drift"
    elif kind == "direct":
        kind = "low_thrust" if lt else "lambert"
    elif kind == "rendezvous":
        kind = "lambert_rendezvous"
    durations = {"coast": rec[REC["coast"]] / DAY}
    if rec[REC["kind"]] == L.J2_DRIFT:
        durations.update(transfer_1=rec[REC["transfer_1"]] / DAY, drift_wait=rec[REC["drift_wait"]] / DAY,
                         transfer_2=rec[REC["transfer_2"]] / DAY)
    elif rec[REC["kind"]] in (L.DIRECT, L.RENDEZVOUS):
        durations["transfer_1"] = rec[REC["transfer_1"]] / DAY
    if rec[REC["phasing"]] > 0 or rec[REC["kind"]] == L.PHASING:
        durations["phasing"] = rec[REC["phasing"]] / DAY
    variables = {"prop_1": float(rec[REC["prop_1"]]), "prop_2": float(rec[REC["prop_2"]]),
                 "prop_phasing": float(rec[REC["prop_phasing"]])}
    if rec[REC["kind"]] == L.J2_DRIFT:
        variables["a_d"] = float(rec[REC["a_d"]] / model.body.du)
        variables["i_d"] = float(np.degrees(rec[REC["i_d"]]))
    if rec[REC["n_rev"]] > 0:
        variables["n_rev"] = int(rec[REC["n_rev"]])
    for name in ("n_rev_1", "n_rev_2"):  # shape-based low-thrust legs: revolutions per part
        if rec[REC[name]] > 0:
            variables[name] = int(rec[REC[name]])
    prop = float(rec[REC["prop_1"]] + rec[REC["prop_2"]] + rec[REC["prop_phasing"]])
    dv = [float(rec[REC["dv_1"]]), float(rec[REC["dv_2"]]), float(rec[REC["dv_phasing"]])]
    if rec[REC["not_flown"]]:  # the route stopped for lack of propellant (RouteModel): no burn
        kind = L.KIND_NAMES[L.NOT_FLOWN]
        variables["propellant_needed"] = float(rec[REC["prop_needed"]])
    return Leg(kind=kind, propellant=prop, durations={k: float(v) for k, v in durations.items()},
               dv=dv, variables=variables)


def build_plans(model: RouteModel, orders: np.ndarray, leg_vars: np.ndarray) -> List[Plan]:
    """Domain plans of complete routes (re-evaluated with per-leg records)."""
    return build_plans_and_states(model, orders, leg_vars)[0]


def build_plans_and_states(model: RouteModel, orders: np.ndarray, leg_vars: np.ndarray):
    """(plans, end states (n, S)) of complete routes: build_plans and the states of the
    same evaluation (the route model's state layout), so that callers need not evaluate
    the routes again for them."""
    orders = np.atleast_2d(np.asarray(orders, dtype=np.int64))
    n = orders.shape[0]
    if n == 0:
        return [], np.zeros((0, model.layout.size))
    leg_vars = np.asarray(leg_vars, dtype=float).reshape(n, -1)
    S, recs = model.advance(model.initial_state(), orders, leg_vars, record=True)
    T = model.totals(S)
    V, names = model.violations(S)
    plans = []
    body = model.body
    for p in range(n):
        releases = []
        for q in range(model.n_release):
            rec = recs[p, q]
            arrival = Orbit.from_kep(rec[REC["a"]:REC["nu"] + 1], body)
            releases.append(Release(satellite_id=model.ids[int(rec[REC["sat"]])],
                                    leg=_leg_from_record(model, rec),
                                    epoch=jd_to_iso(model.jd0 + rec[REC["t_release"]] / DAY),
                                    arrival=arrival, mass_after=float(rec[REC["mass_after_release"]])))
        disposal = None
        if model.has_disposal:
            disposal = _leg_from_record(model, recs[p, model.N])  # after the n_release-th release
        stop = int(S[p, model.layout.STOP])
        if stop:  # the propellant column then counts the stop leg's need: say what was short
            viol = [_shortfall_text(model, S[p], stop)]
            if model.prop_limit < model.loaded_propellant:  # a budget below the load: its excess too
                viol += [f"propellant: exceeded by {V[p, 1]:.6g}"]
            viol += [f"{nm}: exceeded by {v:.6g}" for nm, v in zip(names, V[p]) if v > 1e-9
                     and nm != "propellant"]
        else:
            viol = [f"{nm}: exceeded by {v:.6g}" for nm, v in zip(names, V[p]) if v > 1e-9]
        st = int(S[p, model.layout.STATUS])
        if st != 0:
            viol.append(f"transfer failed: {STATUS_NAMES.get(st, st)}")
        plans.append(Plan(order=[model.ids[int(x)] for x in orders[p, :model.n_release]], releases=releases,
                          propellant=float(S[p, model.layout.PROP]), duration=float(T[p, 1]),
                          feasible=not viol, violations=viol, disposal=disposal))
    return plans, S


def _shortfall_text(model: RouteModel, s: np.ndarray, stop: int) -> str:
    """Violation text of a route that stopped at leg ``stop`` (1-based) for lack of propellant."""
    ly = model.layout
    aboard = model.loaded_propellant - s[ly.PROP]
    need = s[ly.NEED_STOP]
    short = float(model.shortfall(s)[0])
    leg = "the disposal leg" if stop > model.n_release else f"leg {stop}"
    last = model.n_release + (1 if model.has_disposal else 0)
    text = f"propellant: {leg} needs {need:.2f} kg, {aboard:.6g} aboard: short by {short:.2f} kg"
    if last > stop:
        if last == stop + 1:
            later = "the disposal leg" if model.has_disposal else f"leg {last}"
            text += f"; {later} not flown either (it needs {s[ly.NEED] - need:.2f} kg more)"
        else:
            text += f"; legs {stop + 1}-{last} not flown either (they need {s[ly.NEED] - need:.2f} kg more)"
    return text


def raw_records(model: RouteModel, orders, leg_vars):
    """(states, records) of complete routes, for tests and the consistency checks."""
    return model.advance(model.initial_state(), np.atleast_2d(orders), np.atleast_2d(leg_vars),
                         record=True)


__all__ = ["DeploymentProblem", "build_plans", "build_plans_and_states", "raw_records"]
