"""Route model: release order + continuous leg variables -> mission totals, for a population.

A :class:`RouteModel` is built once from a :class:`~deploy_planner.model.Manifest`
and :class:`~deploy_planner.model.Constraints`. It advances whole populations of
partial routes leg by leg: for each position of a block it chooses every row's
leg type from the two orbits (:mod:`.legs`, seed 001 §3.3), calls one batched
kernel per leg type for the rows of that type, appends a phasing manoeuvre where
a slot must be reached, releases the satellite and updates the vehicle state.

State rows (float64, one per candidate; layout in :class:`StateLayout`): time
since the start epoch [s], vehicle mass [kg], propellant burnt [kg], total
delta-v [km/s], vehicle Keplerian elements (km, rad), the orbit group the
vehicle is on, the number of leg positions done (released, or not flown after a
stop), the first failure status, the leg the route stopped at for lack of propellant
(1-based, 0: none), the propellant that leg needed and that of every leg not flown [kg],
per orbit group
the slot reference (mean argument of latitude [rad] and its time [s]) and per
satellite its release time [s] (NaN until released).

Targets are at their epoch-dependent states: a target orbit given at the start
epoch (RAAN from LTAN at that epoch for sun-synchronous targets) is drifted by
the secular J2 rates to every epoch of use (seed 000 §2.1.3, eq. 2.3).

Mass that cannot go negative (docs/routing.md "Propellant shortfall"): a leg whose
propellant exceeds what is still aboard (loaded minus burnt) is not flown, and nor is
any later leg (disposal included). Such legs are still laid out (times, orbits, delta-v
as planned, at the vehicle's mass when it stopped) but burn nothing and release nothing:
the vehicle mass stays, their propellant is counted as needed (state NEED), not burnt.
The propellant objective is the burnt plus the needed propellant, so the penalty
measures the shortfall beyond what was loaded; the duration is the whole route's.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from ..astro.constants import DAY, DEG
from ..model import Constraints, Manifest, ModelError
from ..transfers import leg as _leg
from ..transfers.phasing import MODELS as PHASING_MODELS
from ..transfers.shape_based._multirev import ETA_RTOL
from . import legs as L
from .penalties import violation

#: Shape-based work-array length (arcs per leg) and peak-thrust tolerance used by routing.
LT_MAX_ARCS = 20000
LT_ETA_RTOL = ETA_RTOL

#: Leg variables a route can carry, with their interface units.
LEG_VARIABLES = ("a_d", "i_d", "tof1", "tof2", "sweep", "coast", "launch")
#: What the optimiser minimises (RouteSettings.objective).
OBJECTIVES = ("propellant_duration", "delta_v")
LEG_UNITS = {"a_d": "DU", "i_d": "deg", "tof1": "period|day", "tof2": "period|day",
             "sweep": "deg", "coast": "day", "launch": "day"}

#: Per-leg record fields (``RouteModel.advance(..., record=True)``).
REC_FIELDS = ("kind", "status", "sat", "t_start", "coast", "transfer_1", "drift_wait", "transfer_2",
              "phasing", "prop_1", "prop_2", "prop_phasing", "dv_1", "dv_2", "dv_phasing",
              "a_d", "i_d", "n_rev", "mass_before_release", "mass_after_release", "released_mass",
              "t_release", "a", "e", "i", "raan", "argp", "nu", "n_rev_1", "n_rev_2", "prop_needed",
              "not_flown")
REC = {name: k for k, name in enumerate(REC_FIELDS)}


@dataclass
class RouteSettings:
    """Route-model options read from ``Constraints.optimiser`` (docs/routing.md).

    leg_bounds: name -> (lower, upper) in interface units (LEG_UNITS); names not
    given are fixed at their default. tof_unit: "period" (fraction of the larger
    period of the leg's orbits, seed 000 Table 3.3) or "day". exploit_j2: use the
    J2-drift strategy when the RAAN differs (seed 001 §3.3). raan_tol_deg: RAAN
    difference below which the planes count as equal. phasing_f_bound /
    phasing_model: the phasing kernel's a2 > f a1 bound and reading.
    r_min_km: minimum periapsis of transfer arcs (default: body radius).
    start_on_first_orbit: the vehicle starts on the orbit of the first satellite it
    releases, whichever that is (seed 001 §2.1); the manifest's start orbit is then unused.
    same_orbit_tol: relative tolerance of "same orbit" on a, e and absolute [deg] on i, RAAN.
    lt_fidelity: low-thrust leg model, "shape_based" (default, as seed 000 ch. 4-5) or
    "analytical" (``optimiser.low_thrust.fidelity``); lt_n_nodes: shape nodes per
    revolution (``low_thrust.n_nodes``, default 50); lt_gravity_loss_pct: gravity loss [%]
    of low-thrust phasing (``low_thrust.gravity_loss_pct``; None: measured per manoeuvre
    when shape-based, 0 when analytical).
    workers: threads over which a population's shape-based legs are split
    (``optimiser.workers``; default: the machine's cores, at most 8).
    n_release: how many of the N satellites a route releases (``optimiser.n_release``,
    seed 000 §5.3.2 "n of N"; default N). The satellites after the first n_release of an
    order are not carried: their legs are no-ops. Needs equal satellite masses (the start
    mass would otherwise depend on the subset chosen).
    launch_vinf_kms: hyperbolic excess speed [km/s] the launcher gives the first leg
    (``optimiser.launch_vinf_kms``, default 0): the first Lambert leg's departure impulse
    counts only above it (GTOC5, seed 000 §3.4: up to 5 km/s from Earth for free).
    Impulsive routes only.
    allow_hyperbolic: hyperbolic Lambert arcs are valid legs (``optimiser.allow_hyperbolic``;
    default: True for the ``rendezvous`` strategy, heliocentric, where nothing escapes, and
    False otherwise, where such an arc leaves the central body's sphere).
    objective: what the optimiser minimises (``optimiser.objective``): "propellant_duration"
    (default, the two objectives of seed 000 §2.2.1) or "delta_v": total delta-v alone, seed
    000 §3.4's single objective (both objective columns are then the penalised total delta-v
    [km/s], so a MOPSO repository holds only the best route: its global-best leader).
    Not with P-ACO (its limits are on propellant and duration).
    lambert_max_revs: impulsive Lambert legs (direct and rendezvous) also try the arcs of
    1..lambert_max_revs complete revolutions, both branches, and fly the cheapest
    (``optimiser.lambert_max_revs``, default 0: the zero-revolution arc only). Every solve
    counts in ``RouteModel.counters["lambert"]`` (1 + 2 lambert_max_revs per leg).
    """

    leg_bounds: Dict[str, Tuple[float, float]] = field(default_factory=dict)
    tof_unit: str = "period"
    exploit_j2: bool = True
    raan_tol_deg: float = 0.1
    phasing_f_bound: Optional[float] = None
    phasing_model: Optional[str] = None
    r_min_km: Optional[float] = None
    same_orbit_tol: float = 1e-6
    start_on_first_orbit: bool = False
    lt_fidelity: str = "shape_based"
    lt_n_nodes: int = 50
    lt_gravity_loss_pct: Optional[float] = None
    workers: int = field(default_factory=lambda: max(1, min(8, os.cpu_count() or 1)))
    n_release: Optional[int] = None
    launch_vinf_kms: float = 0.0
    allow_hyperbolic: Optional[bool] = None
    objective: str = "propellant_duration"
    lambert_max_revs: int = 0

    @classmethod
    def from_optimiser(cls, opt: dict) -> "RouteSettings":
        opt = dict(opt or {})
        bounds = {}
        for name, b in dict(opt.get("leg_variables", {})).items():
            if name not in LEG_VARIABLES:
                raise ModelError(f"optimiser.leg_variables.{name}",
                                 f"unknown leg variable; known: {list(LEG_VARIABLES)}")
            if isinstance(b, (int, float)):
                b = (b, b)
            lo, hi = (float(x) for x in b)
            if not (math.isfinite(lo) and math.isfinite(hi)) or hi < lo:
                raise ModelError(f"optimiser.leg_variables.{name}", "need finite [lower, upper], lower <= upper")
            bounds[name] = (lo, hi)
        tof_unit = str(opt.get("tof_unit", "period"))
        if tof_unit not in ("period", "day"):
            raise ModelError("optimiser.tof_unit", "must be 'period' or 'day'")
        ph = dict(opt.get("phasing", {}))
        model = ph.get("model")
        if model is not None and model not in PHASING_MODELS:
            raise ModelError("optimiser.phasing.model", f"must be one of {sorted(PHASING_MODELS)}")
        lt = dict(opt.get("low_thrust", {}) or {})
        fidelity = str(lt.get("fidelity", "shape_based"))
        if fidelity not in L.LT_FIDELITIES:
            raise ModelError("optimiser.low_thrust.fidelity", f"must be one of {sorted(L.LT_FIDELITIES)}")
        n_nodes = int(lt.get("n_nodes", 50))
        if n_nodes < 8:
            raise ModelError("optimiser.low_thrust.n_nodes", "need at least 8 nodes per revolution")
        gl = lt.get("gravity_loss_pct")
        if gl is not None and not (math.isfinite(float(gl)) and float(gl) >= 0.0):
            raise ModelError("optimiser.low_thrust.gravity_loss_pct", "need a finite value >= 0")
        extra = {}
        if "workers" in opt:
            w = int(opt["workers"])
            if w < 1:
                raise ModelError("optimiser.workers", "need at least 1")
            extra["workers"] = w
        n_release = opt.get("n_release")
        if n_release is not None:
            n_release = int(n_release)
            if n_release < 1:
                raise ModelError("optimiser.n_release", "need at least 1 satellite")
        vinf = float(opt.get("launch_vinf_kms", 0.0))
        if not (math.isfinite(vinf) and vinf >= 0.0):
            raise ModelError("optimiser.launch_vinf_kms", "need a finite value >= 0 [km/s]")
        extra["launch_vinf_kms"] = vinf
        objective = str(opt.get("objective", "propellant_duration"))
        if objective not in OBJECTIVES:
            raise ModelError("optimiser.objective", f"must be one of {list(OBJECTIVES)}")
        if objective == "delta_v" and opt.get("algorithm") == "paco":
            raise ModelError("optimiser.objective", "'delta_v' is not available with P-ACO")
        extra["objective"] = objective
        max_revs = int(opt.get("lambert_max_revs", 0))
        if max_revs < 0:
            raise ModelError("optimiser.lambert_max_revs", "need an integer >= 0")
        extra["lambert_max_revs"] = max_revs
        if opt.get("allow_hyperbolic") is not None:
            extra["allow_hyperbolic"] = bool(opt["allow_hyperbolic"])
        return cls(leg_bounds=bounds, tof_unit=tof_unit, exploit_j2=bool(opt.get("exploit_j2", True)),
                   raan_tol_deg=float(opt.get("raan_tol_deg", 0.1)),
                   phasing_f_bound=None if ph.get("f_bound") is None else float(ph["f_bound"]),
                   phasing_model=model,
                   r_min_km=None if opt.get("r_min_km") is None else float(opt["r_min_km"]),
                   same_orbit_tol=float(opt.get("same_orbit_tol", 1e-6)),
                   start_on_first_orbit=bool(opt.get("start_on_first_orbit", False)),
                   lt_fidelity=fidelity, lt_n_nodes=n_nodes,
                   lt_gravity_loss_pct=None if gl is None else float(gl), n_release=n_release,
                   **extra)


class StateLayout:
    """Column indices of a state row for G orbit groups and N satellites."""

    T, MASS, PROP, DV = 0, 1, 2, 3
    KEP = slice(4, 10)
    GROUP, NREL, STATUS = 10, 11, 12
    #: leg the route stopped at for lack of propellant (1-based; 0: none), the propellant
    #: that leg needed [kg] and the propellant needed by it and every later leg [kg]
    STOP, NEED_STOP, NEED = 13, 14, 15
    BASE = 16

    def __init__(self, n_groups: int, n_sats: int):
        self.G = n_groups
        self.N = n_sats
        self.REF_LAT = slice(self.BASE, self.BASE + n_groups)
        self.REF_T = slice(self.BASE + n_groups, self.BASE + 2 * n_groups)
        self.REL_T = slice(self.BASE + 2 * n_groups, self.BASE + 2 * n_groups + n_sats)
        self.size = self.BASE + 2 * n_groups + n_sats


def _wrap_pi(x):
    return (np.asarray(x) + np.pi) % (2 * np.pi) - np.pi


class RouteModel:
    """Deployment route of one manifest under its constraints (module docstring)."""

    def __init__(self, manifest: Manifest, constraints: Optional[Constraints] = None):
        constraints = constraints or Constraints()
        self.manifest = manifest
        self.constraints = constraints
        self.settings = RouteSettings.from_optimiser(constraints.optimiser)
        body = manifest.central_body
        self.body = body
        self.mu, self.radius, self.j2 = body.mu, body.radius, body.j2
        self.jd0 = manifest.start_jd
        v = manifest.vehicle
        self.low_thrust = v.propulsion == "low_thrust"
        self.isp = v.isp
        self.thrust = v.total_thrust
        self.dry_mass = v.dry_mass
        self.loaded_propellant = v.propellant
        self.m0 = manifest.initial_mass
        s0 = self.settings
        self.lt_fidelity = L.LT_FIDELITIES[s0.lt_fidelity]
        if s0.lt_gravity_loss_pct is not None:
            self.lt_gl = s0.lt_gravity_loss_pct
        else:
            self.lt_gl = math.nan if self.lt_fidelity == L.LT_SHAPE_BASED else 0.0
        self.workers = s0.workers
        #: cumulative leg-model calls (rows) of this model: Lambert solves (seed 000 Table 3.8's
        #: measure), impulsive J2-drift legs (2 Lambert solves each, included in "lambert"),
        #: low-thrust legs by kind
        self.counters = {"lambert": 0, "low_thrust_j2_drift": 0, "low_thrust_direct": 0, "phasing": 0}
        self.rendezvous = manifest.strategy == "rendezvous"
        if self.low_thrust and self.settings.launch_vinf_kms > 0.0:
            raise ModelError("optimiser.launch_vinf_kms", "applies to impulsive routes only")
        ah = self.settings.allow_hyperbolic
        self.allow_hyperbolic = self.rendezvous if ah is None else bool(ah)
        if manifest.strategy not in ("auto", "rendezvous"):
            raise ModelError("strategy", "must be 'auto' or 'rendezvous'")
        s = self.settings
        self.r_min = body.radius if s.r_min_km is None else s.r_min_km
        self.f_bound = s.phasing_f_bound if s.phasing_f_bound is not None else 0.97
        default_model = "circular_hohmann" if self.low_thrust else "tangent_ellipse"
        self.phasing_model = PHASING_MODELS[s.phasing_model or default_model]

        sats = manifest.satellites
        self.N = len(sats)
        self.ids = [x.id for x in sats]
        orbits = [x.orbit for x in sats]
        self.has_disposal = manifest.disposal_orbit is not None
        if self.has_disposal:
            orbits = orbits + [manifest.disposal_orbit]
        # targets at the start epoch (LTAN -> RAAN at the start epoch, then J2 drift)
        self.K = np.array([o.to_kep(body, self.jd0) for o in orbits], dtype=float).reshape(-1, 6)
        self.sat_mass = np.array([x.mass for x in sats] + ([0.0] if self.has_disposal else []))
        self.n_release = self.N if s.n_release is None else s.n_release
        if self.n_release > self.N:
            raise ModelError("optimiser.n_release", f"more than the {self.N} satellites of the manifest")
        if self.n_release < self.N:
            masses = self.sat_mass[:self.N]
            if np.ptp(masses) > 1e-9 * max(1.0, masses.max()):
                raise ModelError("optimiser.n_release", "n of N needs equal satellite masses (the start "
                                 "mass would depend on the subset chosen)")
            # only the n satellites released are carried (seed 000 §5.3.2: M_v for n satellites)
            self.m0 = manifest.initial_mass - (self.N - self.n_release) * float(masses[0])
        self.slot = np.array([np.nan if x.slot is None else x.slot * DEG for x in sats]
                             + ([np.nan] if self.has_disposal else []))
        self.group, self.group_kep = self._groups(self.K)
        self.G = self.group_kep.shape[0]
        self.start_kep = manifest.start_orbit.to_kep(body, self.jd0)
        self.start_group = self._match_group(self.start_kep)
        self.layout = StateLayout(self.G, self.N)
        self._legvar_spec()
        self._constraint_limits()

    # -- set-up ------------------------------------------------------------------------
    def _same(self, k1, k2) -> bool:
        tol = self.settings.same_orbit_tol
        return (abs(k1[0] - k2[0]) <= tol * k2[0] and abs(k1[1] - k2[1]) <= tol
                and abs(k1[2] - k2[2]) <= 1e-6 * DEG + tol * DEG
                and abs(float(_wrap_pi(k1[3] - k2[3]))) <= 1e-6 * DEG + tol * DEG)

    def _groups(self, K):
        reps: list = []
        group = np.empty(K.shape[0], dtype=np.int64)
        for j, k in enumerate(K):
            for g, rep in enumerate(reps):
                if self._same(k, rep):
                    group[j] = g
                    break
            else:
                group[j] = len(reps)
                reps.append(k)
        return group, np.array(reps, dtype=float).reshape(-1, 6)

    def _match_group(self, kep) -> int:
        for g in range(self.group_kep.shape[0]):
            if self._same(kep, self.group_kep[g]):
                return g
        return -1

    def _legvar_spec(self):
        du = self.body.du
        a_all = np.concatenate([self.K[:, 0], [self.start_kep[0]]]) / du
        i_all = np.degrees(np.concatenate([self.K[:, 2], [self.start_kep[2]]]))
        tof_default = (0.5, 0.5) if self.settings.tof_unit == "period" else (1.0, 1.0)
        defaults = {"a_d": (float(a_all.min()), float(a_all.max())),
                    "i_d": (float(i_all.min()), float(i_all.max())),
                    "tof1": tof_default, "tof2": tof_default, "sweep": (180.0, 180.0), "coast": (0.0, 0.0),
                    "launch": (0.0, 0.0)}
        bounds = {**defaults, **self.settings.leg_bounds}
        if self.low_thrust:  # times of flight are outputs of the low-thrust legs
            bounds["tof1"] = bounds["tof2"] = bounds["sweep"] = (0.0, 0.0)
        if self.rendezvous:  # every transfer is a Lambert rendezvous: no J2-drift orbit to choose
            bounds["a_d"] = (bounds["a_d"][0],) * 2
            bounds["i_d"] = (bounds["i_d"][0],) * 2
        self.bounds = bounds
        self.free = [n for n in LEG_VARIABLES if bounds[n][1] > bounds[n][0]]
        self.fixed = {n: 0.5 * (bounds[n][0] + bounds[n][1]) for n in LEG_VARIABLES}
        self.k = len(self.free)
        self.leg_lower = np.array([bounds[n][0] for n in self.free], dtype=float)
        self.leg_upper = np.array([bounds[n][1] for n in self.free], dtype=float)
        self.leg_integer = np.zeros(self.k, dtype=bool)

    def _constraint_limits(self):
        c = self.constraints
        self.max_days = np.inf if c.max_mission_days is None else c.max_mission_days
        budget = np.inf if c.propellant_budget is None else c.propellant_budget
        self.prop_limit = min(budget, self.loaded_propellant)
        self.release_limit = np.full(self.N, np.inf)
        for sid, d in c.max_release_days.items():
            if sid not in self.ids:
                raise ModelError(f"max_release_days.{sid}", "no satellite with this id")
            self.release_limit[self.ids.index(sid)] = d
        self.constrained = np.flatnonzero(np.isfinite(self.release_limit))
        self.penalty_factor = c.penalty_factor

    # -- state -------------------------------------------------------------------------
    def initial_state(self) -> np.ndarray:
        ly = self.layout
        s = np.zeros(ly.size)
        s[ly.MASS] = self.m0
        s[ly.KEP] = self.start_kep
        s[ly.GROUP] = self.start_group
        s[ly.REF_LAT] = np.nan
        s[ly.REF_T] = np.nan
        s[ly.REL_T] = np.nan
        return s

    def _var(self, leg_vars: np.ndarray, i: int, name: str) -> np.ndarray:
        n = leg_vars.shape[0]
        if name in self.free:
            return leg_vars[:, i * self.k + self.free.index(name)]
        return np.full(n, self.fixed[name])

    def disposal_grid(self) -> np.ndarray:
        """Candidate leg variables of the disposal leg (g, k).

        The disposal leg has no decision variables of its own (a RouteProblem leg
        belongs to a satellite); the route takes the least-propellant candidate of
        this grid: 5 values of each free time of flight and 7 of the arrival sweep
        across their bounds (the sweep avoiding 180 deg, where a Lambert arc between
        non-coplanar orbits is singular), the other variables at mid-bounds.
        """
        axes = []
        for n in self.free:
            lo, hi = self.bounds[n]
            if n in ("tof1", "tof2"):
                axes.append(np.linspace(lo, hi, 5))
            elif n == "sweep":
                g = np.linspace(lo, hi, 7)
                axes.append(np.where(np.abs(g - 180.0) < 1.0, g - 10.0, g))
            else:
                axes.append(np.array([0.5 * (lo + hi)]))
        if not axes:
            return np.zeros((1, 0))
        mesh = np.meshgrid(*axes, indexing="ij")
        return np.column_stack([m.reshape(-1) for m in mesh])

    # -- evaluation --------------------------------------------------------------------
    def advance(self, states: np.ndarray, order_block: np.ndarray, leg_vars: np.ndarray,
                record: bool = False):
        """Extend each row's partial route by its block of releases.

        states (n, S) or (S,); order_block (n, r) satellite indices; leg_vars
        (n, r*k). When the block completes the route the disposal leg (if any)
        is added. Returns (new states (n, S), records (n, legs, len(REC_FIELDS))
        or None).
        """
        order_block = np.atleast_2d(np.asarray(order_block, dtype=np.int64))
        n, r = order_block.shape
        leg_vars = np.asarray(leg_vars, dtype=float).reshape(n, r * self.k)
        S = np.array(np.broadcast_to(states, (n, self.layout.size)), dtype=float)
        n_before = S[:, self.layout.NREL].copy()
        recs = []
        for i in range(r):
            rec = self._leg(S, order_block[:, i], leg_vars, i, release=True)
            if record:
                recs.append(rec)
        if self.has_disposal:
            # the disposal leg follows the block that completes the route (n_release releases)
            done = (S[:, self.layout.NREL] >= self.n_release) & (n_before < self.n_release)
            if done.any():
                idx = np.flatnonzero(done)
                grid = self.disposal_grid()
                g = grid.shape[0]
                sub = np.repeat(S[idx], g, axis=0)
                rec = self._leg(sub, np.full(sub.shape[0], self.N), np.tile(grid, (idx.size, 1)), 0,
                                release=False)
                # a candidate not flown for lack of propellant costs its need (> any flown one)
                cost = np.where(sub[:, self.layout.STATUS] == 0, rec[:, REC["prop_1"]]
                                + rec[:, REC["prop_2"]] + rec[:, REC["prop_phasing"]]
                                + rec[:, REC["prop_needed"]], np.inf)
                best = np.arange(idx.size) * g + np.argmin(cost.reshape(idx.size, g), axis=1)
                S[idx] = sub[best]
                rec = rec[best]
                if record:
                    full = np.full((n, len(REC_FIELDS)), np.nan)
                    full[idx] = rec
                    recs.append(full)
        out = np.stack(recs, axis=1) if record else None
        return S, out

    def _leg(self, S, j, leg_vars, i, release: bool):
        """One leg (to target j (n,)) for every row of S, in place; returns the records."""
        ly = self.layout
        mu, R, J2 = self.mu, self.radius, self.j2
        n = S.shape[0]
        rec = np.zeros((n, len(REC_FIELDS)))
        rows = np.arange(n)
        skip = S[:, ly.NREL] >= self.n_release if release else np.zeros(n, dtype=bool)
        kept = S[skip].copy() if skip.any() else None
        halted = (S[:, ly.STOP] > 0) & ~skip  # stopped at an earlier leg: not flown
        S_in = S.copy()
        first = S[:, ly.NREL] == 0
        coast = np.where(first, self._var(leg_vars, i, "launch"), self._var(leg_vars, i, "coast")) * DAY
        coast = np.maximum(coast, 0.0)
        t0 = S[:, ly.T]
        kv = L.drift_rows(mu, R, J2, np.ascontiguousarray(S[:, ly.KEP]), coast)
        t_dep = t0 + coast
        m = S[:, ly.MASS].copy()
        gv = S[:, ly.GROUP].astype(np.int64)
        gt = self.group[j]
        Kj = np.ascontiguousarray(self.K[j])
        kt_dep = L.drift_rows(mu, R, J2, Kj, t_dep)
        if self.settings.start_on_first_orbit and first.any():
            # seed 001 §2.1: the route starts on the first released satellite's orbit, at no cost
            f = np.flatnonzero(first)
            kv[f] = kt_dep[f]
            gv[f] = gt[f]
        ref_lat = S[:, ly.REF_LAT][rows, gt]
        ref_t = S[:, ly.REF_T][rows, gt]
        need_slot = ~np.isnan(self.slot[j]) & ~np.isnan(ref_lat) & ~skip
        same = gv == gt
        kind = np.where(same, np.where(need_slot, L.PHASING, L.NONE), L.DIRECT)
        if self.rendezvous:
            kind[~same] = L.RENDEZVOUS
        elif self.settings.exploit_j2 and J2 > 0.0:
            dr = np.abs(_wrap_pi(kv[:, 3] - kt_dep[:, 3]))
            kind[(~same) & (dr > self.settings.raan_tol_deg * DEG)] = L.J2_DRIFT
        kind[skip] = L.NONE  # n of N: satellites after the n-th are not carried, no leg
        status = np.zeros(n, dtype=np.int64)
        arrival = kt_dep.copy()
        t_arr = t_dep.copy()
        prop1 = np.zeros(n)
        prop2 = np.zeros(n)
        dv1 = np.zeros(n)
        dv2 = np.zeros(n)
        durs = np.zeros((n, 3))
        a_d = self._var(leg_vars, i, "a_d") * self.body.du
        i_d = self._var(leg_vars, i, "i_d") * DEG
        u1 = self._var(leg_vars, i, "tof1")
        u2 = self._var(leg_vars, i, "tof2")
        sweep = self._var(leg_vars, i, "sweep") * DEG
        in_days = self.settings.tof_unit == "day"
        # same orbit, no slot: the vehicle is there already
        idx = np.flatnonzero(kind == L.NONE)
        arrival[idx] = kv[idx]
        # transfers
        idx = np.flatnonzero(kind == L.J2_DRIFT)
        if idx.size:
            self.counters["low_thrust_j2_drift" if self.low_thrust else "lambert"] += \
                idx.size * (1 if self.low_thrust else 2)
            if self.low_thrust:
                d, p, du, arr, st, nr = L.run_rows(
                    L.lt_j2_drift_rows, ((mu, R, J2), (kv[idx], Kj[idx], t_dep[idx], a_d[idx], i_d[idx],
                                                      m[idx])),
                    (self.isp, self.thrust, self.jd0, self.r_min, self.lt_fidelity, self.settings.lt_n_nodes,
                     LT_MAX_ARCS, LT_ETA_RTOL), self.workers)
                dv1[idx], dv2[idx] = d[:, 0], d[:, 1]
                rec[idx, REC["n_rev_1"]] = nr[:, 0]
                rec[idx, REC["n_rev_2"]] = nr[:, 1]
            else:
                d, p, du, arr, st = L.j2_drift_rows(mu, R, J2, kv[idx], Kj[idx], t_dep[idx], a_d[idx],
                                                    i_d[idx], u1[idx], u2[idx], in_days, m[idx],
                                                    self.isp, self.r_min)
                dv1[idx], dv2[idx] = d[:, 0] + d[:, 1], d[:, 2] + d[:, 3]
            prop1[idx], prop2[idx] = p[:, 0], p[:, 1]
            durs[idx] = du
            arrival[idx] = arr
            status[idx] = st
            rec[idx, REC["a_d"]] = a_d[idx]
            rec[idx, REC["i_d"]] = i_d[idx]
        for kd in (L.DIRECT, L.RENDEZVOUS):
            idx = np.flatnonzero(kind == kd)
            if not idx.size:
                continue
            if self.low_thrust:
                self.counters["low_thrust_direct"] += idx.size
                d, p, tof, arr, st, nr = L.run_rows(
                    L.lt_direct_rows, ((mu, R, J2), (kv[idx], Kj[idx], t_dep[idx], m[idx])),
                    (self.isp, self.thrust, self.jd0, self.lt_fidelity, self.settings.lt_n_nodes,
                     LT_MAX_ARCS, LT_ETA_RTOL), self.workers)
                dv1[idx] = d
                rec[idx, REC["n_rev_1"]] = nr
            else:
                free_dv1 = np.where(first[idx], self.settings.launch_vinf_kms, 0.0)
                d, p, tof, arr, st, nrev, solves = L.lambert_rows(
                    mu, R, J2, kv[idx], Kj[idx], t_dep[idx], u1[idx], sweep[idx], in_days, m[idx],
                    self.isp, self.r_min, kd == L.RENDEZVOUS, free_dv1, self.allow_hyperbolic,
                    self.settings.lambert_max_revs)
                self.counters["lambert"] += idx.size + int(np.maximum(solves - 1, 0).sum())
                dv1[idx] = d[:, 0] + d[:, 1]
                rec[idx, REC["n_rev_1"]] = nrev
            prop1[idx] = p
            durs[idx, 0] = tof
            arrival[idx] = arr
            status[idx] = st
        t_arr = t_dep + durs.sum(axis=1)
        m_arr = m - prop1 - prop2
        # phasing to the slot (same-orbit legs, and after a transfer onto an orbit with a slot reference)
        ph = np.flatnonzero(need_slot & (kind != L.NONE))
        ph_prop = np.zeros(n)
        ph_dur = np.zeros(n)
        ph_dv = np.zeros(n)
        if ph.size:
            self.counters["phasing"] += ph.size
            kph = np.where((kind[ph] == L.PHASING)[:, None], kv[ph], arrival[ph])
            kph = np.ascontiguousarray(kph)
            slot_lat = ref_lat[ph] + self.slot[j[ph]]  # the slot's mean argument of latitude at ref_t
            nu_slot = L.slot_true_anomaly_rows(mu, R, J2, kph, slot_lat, t_arr[ph] - ref_t[ph])
            if self.low_thrust:  # seed 000 §4.3: impulsive phasing with the gravity loss of eq. 4.2
                d, p, du, nrev, st = L.lt_phasing_rows(mu, kph[:, 0].copy(), kph[:, 1].copy(),
                                                       kph[:, 5].copy(), nu_slot, m_arr[ph], self.isp,
                                                       self.f_bound, self.r_min, self.phasing_model,
                                                       self.lt_gl)
            else:
                d, p, du, nrev, st = L.phasing_rows(mu, kph[:, 0], kph[:, 1], kph[:, 5].copy(), nu_slot,
                                                    m_arr[ph], self.isp, self.f_bound, self.r_min,
                                                    self.phasing_model)
            ph_prop[ph], ph_dur[ph], ph_dv[ph] = p, du, d[:, 0] + d[:, 1]
            rec[ph, REC["n_rev"]] = nrev
            status[ph] = np.where(status[ph] != _leg.OK, status[ph], st)
            t_end = t_arr[ph] + du
            fin = L.drift_rows(mu, R, J2, np.ascontiguousarray(self.K[j[ph]]), t_end)
            fin[:, 5] = L.slot_true_anomaly_rows(mu, R, J2, fin, slot_lat, t_end - ref_t[ph])
            arrival[ph] = fin
            t_arr[ph] = t_end
            m_arr[ph] -= p
        prop = prop1 + prop2 + ph_prop
        # release
        m_before = m_arr
        released = self.sat_mass[j] if release else np.zeros(n)
        m_after = m_before - released
        S[:, ly.T] = t_arr
        S[:, ly.MASS] = m_after
        S[:, ly.PROP] += prop
        S[:, ly.DV] += dv1 + dv2 + ph_dv
        S[:, ly.KEP] = arrival
        S[:, ly.GROUP] = gt
        st_old = S[:, ly.STATUS]
        S[:, ly.STATUS] = np.where(st_old != 0, st_old, status)
        if release:
            S[rows, ly.REL_T.start + j] = t_arr
            S[:, ly.NREL] += 1
            unset = np.isnan(ref_lat)
            if unset.any():
                u = np.flatnonzero(unset)
                lat = L.mean_latitude_rows(np.ascontiguousarray(arrival[u]))
                off = np.nan_to_num(self.slot[j[u]], nan=0.0)
                S[u, ly.REF_LAT.start + gt[u]] = np.mod(lat - off, 2 * np.pi)
                S[u, ly.REF_T.start + gt[u]] = t_arr[u]
        for name, val in (("kind", kind), ("status", status), ("sat", j), ("t_start", t0),
                          ("coast", coast), ("transfer_1", durs[:, 0]), ("drift_wait", durs[:, 1]),
                          ("transfer_2", durs[:, 2]), ("phasing", ph_dur), ("prop_1", prop1),
                          ("prop_2", prop2), ("prop_phasing", ph_prop), ("dv_1", dv1), ("dv_2", dv2),
                          ("dv_phasing", ph_dv), ("mass_before_release", m_before),
                          ("mass_after_release", m_after), ("released_mass", released),
                          ("t_release", t_arr)):
            rec[:, REC[name]] = val
        rec[:, REC["a"]:REC["nu"] + 1] = arrival
        # a leg needing more propellant than is aboard is not flown; the route stops (module docstring)
        short = ~skip & ~halted & (prop > self.loaded_propellant - S_in[:, ly.PROP])
        stop = short | halted
        if stop.any():
            self._not_flown(S, S_in, rec, stop, short, prop)
        if kept is not None:  # rows past n_release: state untouched, record marked SKIPPED
            S[skip] = kept
            rec[skip] = np.nan
            rec[skip, REC["kind"]] = L.SKIPPED
            rec[skip, REC["sat"]] = j[skip]
        return rec

    def _not_flown(self, S, S_in, rec, stop, short, prop):
        """Rows ``stop`` do not fly this leg (module docstring): it keeps its times and
        orbits, but the mass and the burnt propellant stay those of ``S_in`` (the state
        before the leg), its propellant ``prop`` [kg] is added to the need, and its record
        burns and releases nothing (fields not_flown = 1, prop_needed; its delta-v is the
        planned one). Rows ``short`` stop at this leg: the state keeps its number (1-based)
        and need."""
        ly = self.layout
        idx = np.flatnonzero(stop)
        S[idx, ly.MASS] = S_in[idx, ly.MASS]
        S[idx, ly.PROP] = S_in[idx, ly.PROP]
        S[idx, ly.NEED] = S_in[idx, ly.NEED] + prop[idx]
        new = np.flatnonzero(short)
        S[new, ly.STOP] = S_in[new, ly.NREL] + 1.0
        S[new, ly.NEED_STOP] = prop[new]
        for name in ("prop_1", "prop_2", "prop_phasing", "released_mass"):
            rec[idx, REC[name]] = 0.0
        rec[idx, REC["mass_before_release"]] = S_in[idx, ly.MASS]
        rec[idx, REC["mass_after_release"]] = S_in[idx, ly.MASS]
        rec[idx, REC["prop_needed"]] = prop[idx]
        rec[idx, REC["not_flown"]] = 1.0

    # -- objectives --------------------------------------------------------------------
    def totals(self, S: np.ndarray) -> np.ndarray:
        """Raw objectives (n, 2): propellant [kg], duration [d] (to the last event).

        The propellant of a route that stopped for lack of propellant is the burnt
        propellant plus that needed by the legs not flown (more than was loaded), so that
        the penalty measures the shortfall; the duration is the whole route's."""
        S = np.atleast_2d(S)
        return np.column_stack([S[:, self.layout.PROP] + S[:, self.layout.NEED], S[:, self.layout.T] / DAY])

    def shortfall(self, S: np.ndarray) -> np.ndarray:
        """Propellant [kg] the stop leg needed beyond what was aboard (0: the route did not stop);
        the later legs need ``S[:, NEED] - S[:, NEED_STOP]`` more."""
        S = np.atleast_2d(S)
        ly = self.layout
        aboard = self.loaded_propellant - S[:, ly.PROP]
        return np.where(S[:, ly.STOP] > 0, S[:, ly.NEED_STOP] - aboard, 0.0)

    def violations(self, S: np.ndarray) -> Tuple[np.ndarray, list]:
        """Constraint excesses (n, c) and their names: mission days, propellant kg,
        then one column per satellite with a latest release time (days)."""
        S = np.atleast_2d(S)
        T = self.totals(S)
        cols = [violation(T[:, 1], self.max_days), violation(T[:, 0], self.prop_limit)]
        names = ["max_mission_days", "propellant"]
        rel = S[:, self.layout.REL_T] / DAY
        for s in self.constrained:
            v = violation(np.nan_to_num(rel[:, s], nan=-np.inf), self.release_limit[s])
            cols.append(np.where(np.isnan(v), 0.0, v))
            names.append(f"max_release_days.{self.ids[s]}")
        return np.column_stack(cols), names

    def objectives(self, S: np.ndarray) -> np.ndarray:
        """Penalised objectives (n, 2): every violation's quadratic loss times the penalty
        factor is added to both columns (docs/optimisers.md, Penalties); failed rows inf.
        The columns are propellant [kg] and duration [d], or with ``objective: delta_v``
        the total delta-v [km/s] twice (RouteSettings)."""
        S = np.atleast_2d(S)
        F = self.totals(S)
        if self.settings.objective == "delta_v":
            F = np.repeat(S[:, self.layout.DV][:, None], 2, axis=1)
        V, _ = self.violations(S)
        lam = self.penalty_factor * (V ** 2).sum(axis=1)
        F = F + lam[:, None]
        bad = (S[:, self.layout.STATUS] != 0) | ~np.isfinite(F).all(axis=1)
        F[bad] = np.inf
        return F


def complete_orders(model: RouteModel, orders: np.ndarray, leg_vars: np.ndarray, record=False):
    """Evaluate complete routes from the initial state: (states, records)."""
    return model.advance(model.initial_state(), orders, leg_vars, record=record)


__all__ = ["RouteModel", "RouteSettings", "StateLayout", "LEG_VARIABLES", "REC_FIELDS", "REC",
           "complete_orders"]
