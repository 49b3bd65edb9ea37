"""Analytical low-thrust laws: the lowest-fidelity transfer model (seed 003 chapters 2-3).

Kernels are numba ``njit(cache=True, nogil=True)`` functions on plain floats (km, s, rad,
km/s^2 for the thrust acceleration ``eps``); gravitational constants are explicit arguments.
Every law gives delta-v (= eps * ToF, the propellant-relevant figure), the time of flight and,
where the seed derives it, the elements' time history. Formulas, corrections to the seed and
the checks behind them: docs/analytical_laws.md.

Public surface
--------------
``LAWS``      name -> :class:`Law` (what a law changes, what it holds, its kernels);
``law(name)`` lookup with a helpful error;
``FIDELITY``  the name under which a higher-level fidelity switch selects this model.
Modules: :mod:`.edelbaum`, :mod:`.semimajor`, :mod:`.eccentricity`, :mod:`.plane`,
:mod:`.periapsis`, :mod:`.j2_strategies`, :mod:`.estimate`.

Fidelity switch design
----------------------
A leg model is chosen by a fidelity name: ``"analytical"`` (this package: closed forms,
~0.3 us per estimate_dv pair, a few ms per J2-strategy solve; for routing heuristics and first
optimiser generations), then the shape-based models of ``transfers/`` for refinement. The
switch itself lives in ``transfers/low_thrust.py`` and selects once per batch, in Python,
never inside kernels: callers look a law up here and call its kernels on arrays.
``estimate.estimate_dv`` is the entry point routing uses for many pairs.
"""
from dataclasses import dataclass
from typing import Callable, Dict, Optional, Tuple

from . import eccentricity, edelbaum, estimate, j2_strategies, periapsis, plane, semimajor

FIDELITY = "analytical"


@dataclass(frozen=True)
class Law:
    """One analytical law: its seed reference and kernels (see each kernel's docstring for args)."""

    name: str
    seed_section: str
    changes: Tuple[str, ...]
    holds: Tuple[str, ...]
    orbit: str  # "circular" or "elliptic"
    transfer: Callable  # -> (delta-v [km/s], ToF [s], ...)
    history: Optional[Callable] = None  # element(s) at time t
    direction: Optional[Callable] = None  # thrust angles or unit direction


LAWS: Dict[str, Law] = {
    law.name: law
    for law in (
        Law("edelbaum_a_i", "2.2.2", ("a", "i"), ("e", "raan"), "circular",
            edelbaum.edelbaum_ai_transfer, edelbaum.edelbaum_ai_state, edelbaum.edelbaum_ai_yaw),
        Law("edelbaum_a_i_alim", "2.2.2", ("a", "i"), ("e", "raan"), "circular, a <= a_lim",
            edelbaum.edelbaum_ai_lim_transfer, edelbaum.edelbaum_ai_lim_state, edelbaum.edelbaum_ai_yaw),
        Law("edelbaum_a_raan", "2.2.3", ("a", "raan"), ("e", "i"), "circular",
            edelbaum.edelbaum_araan_transfer, edelbaum.edelbaum_araan_state, edelbaum.edelbaum_araan_yaw),
        Law("max_rate_a", "2.2.1", ("a",), ("i", "raan"), "elliptic (e drifts, see docs)",
            semimajor.max_a_transfer, semimajor.max_a_sma, semimajor.max_a_angles),
        Law("burt_a_const_e", "2.2.4", ("a",), ("e", "i", "raan", "argp"), "elliptic",
            semimajor.burt_a_transfer, semimajor.burt_a_sma, semimajor.burt_a_angles),
        Law("pollard_e", "2.3.2", ("e",), ("a", "i", "raan", "argp"), "elliptic",
            eccentricity.ecc_transfer, eccentricity.ecc_at, eccentricity.pollard_e_angles),
        Law("burt_e", "2.3.2", ("e",), ("a", "i", "raan", "argp"), "elliptic",
            eccentricity.ecc_transfer, eccentricity.ecc_at, eccentricity.burt_e_angles),
        Law("pollard_e_i", "2.3.3", ("e", "i"), ("a", "raan", "argp (for argp = 0, pi)"), "elliptic",
            eccentricity.pollard_ei_transfer, eccentricity.pollard_ei_state, eccentricity.pollard_ei_angles),
        Law("inclination", "2.4", ("i",), ("a", "e", "raan"), "circular",
            plane.inc_transfer, plane.inc_at, plane.inc_yaw),
        Law("raan", "2.5", ("raan",), ("a", "e", "i"), "circular",
            plane.raan_transfer, plane.raan_at, plane.raan_yaw),
        Law("argp_transverse", "2.6.2", ("argp",), ("a", "e", "i", "raan"), "elliptic",
            periapsis.argp_transfer, periapsis.argp_at, periapsis.argp_direction),
        Law("argp_radial", "2.6.2", ("argp",), ("a", "e", "i", "raan"), "elliptic",
            periapsis.argp_transfer, periapsis.argp_at, periapsis.argp_direction),
        Law("argp_parallel", "2.6.2", ("argp",), ("a", "e", "i", "raan"), "elliptic",
            periapsis.argp_transfer, periapsis.argp_at, periapsis.argp_direction),
        Law("j2_strategy1", "3.2", ("a", "i", "raan"), ("e",), "circular", j2_strategies.strategy1),
        Law("j2_strategy2", "3.3", ("a", "i", "raan"), ("e",), "circular", j2_strategies.strategy2),
        Law("j2_strategy3", "3.4", ("a", "i", "raan"), ("e",), "circular", j2_strategies.strategy3),
    )
}

# law-selector argument of the shared kernels (eccentricity.ecc_*, periapsis.argp_*)
LAW_ID = {
    "pollard_e": eccentricity.POLLARD, "burt_e": eccentricity.BURT,
    "argp_transverse": periapsis.TRANSVERSE, "argp_radial": periapsis.RADIAL,
    "argp_parallel": periapsis.PARALLEL,
}


def law(name: str) -> Law:
    """The registered law ``name``; KeyError lists the known names."""
    try:
        return LAWS[name]
    except KeyError:
        raise KeyError(f"unknown analytical law {name!r}; known: {', '.join(sorted(LAWS))}") from None


__all__ = ["FIDELITY", "LAWS", "LAW_ID", "Law", "law", "eccentricity", "edelbaum", "estimate",
           "j2_strategies", "periapsis", "plane", "semimajor"]
