"""The leg-result record every transfer model returns, for a whole population at once."""
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

# Feasibility codes (``LegBatch.status``); 0 means feasible.
OK = 0
HYPERBOLIC_TRANSFER = 1  # transfer conic is not an ellipse
PERIGEE_TOO_LOW = 2  # transfer conic dips below the minimum safe radius
LAMBERT_FAILED = 3  # no Lambert solution (reported, never silent)
THRUST_LIMIT = 4  # low-thrust shape needs more thrust than available
PROPELLANT_EXHAUSTED = 5  # vehicle would drop below its dry mass
NOT_CONVERGED = 6  # an inner iteration did not converge
BAD_INPUT = 7  # candidate variable outside its domain
NO_RAAN_DRIFT = 8  # relative J2 drift is zero: the RAAN gap can never close

STATUS_NAMES = {
    OK: "ok",
    HYPERBOLIC_TRANSFER: "hyperbolic transfer",
    PERIGEE_TOO_LOW: "perigee below minimum radius",
    LAMBERT_FAILED: "lambert failed",
    THRUST_LIMIT: "thrust limit exceeded",
    PROPELLANT_EXHAUSTED: "propellant exhausted",
    NOT_CONVERGED: "not converged",
    BAD_INPUT: "bad input",
    NO_RAAN_DRIFT: "no relative RAAN drift",
}


@dataclass
class LegBatch:
    """Results of one leg model for n candidates.

    propellant: propellant burnt on the leg [kg], (n,)
    dv: delta-v of each impulse [km/s], (n, n_impulses); low-thrust legs give the
        integrated delta-v of each thrust arc/leg part instead
    durations: duration of each part of the leg [s], (n, n_parts), parts named by
        ``part_names`` (e.g. ("transfer_1", "drift_wait", "transfer_2"))
    arrival_kep: Keplerian elements on arrival [km, -, rad x4], (n, 6)
    arrival_jd: arrival epoch [Julian date], (n,)
    mass_after: vehicle mass after the leg, before any release [kg], (n,)
    status: feasibility code per candidate (0 = feasible, see module constants), (n,)
    extras: model-specific per-candidate arrays (e.g. "n_rev", "a_phasing"), each (n,) or (n, k)
    profile: optional time history for plots and verification (single candidate)
    """

    propellant: np.ndarray
    dv: np.ndarray
    durations: np.ndarray
    part_names: tuple
    arrival_kep: np.ndarray
    arrival_jd: np.ndarray
    mass_after: np.ndarray
    status: np.ndarray
    extras: dict = field(default_factory=dict)
    profile: Optional[dict] = None

    @property
    def n(self) -> int:
        return self.propellant.shape[0]

    @property
    def duration(self) -> np.ndarray:
        """Total duration of the leg [s], (n,)."""
        return self.durations.sum(axis=1)

    @property
    def feasible(self) -> np.ndarray:
        return self.status == OK

    def status_names(self) -> list:
        return [STATUS_NAMES.get(int(s), f"code {int(s)}") for s in self.status]
