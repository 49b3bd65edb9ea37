"""Hypothesis strategies of valid domain and wire objects, one per schema."""
from datetime import datetime, timedelta, timezone

from hypothesis import strategies as st

from deploy_planner.astro.bodies import BODIES
from deploy_planner.model import (Constraints, Leg, Manifest, Orbit, Plan, Release, Satellite,
                                  Timeline, TimelineEvent, Vehicle)
from msg_adapters.messages import (Cancel, ErrorReport, EvalProblem, EvalRequest, EvalResult, PlanSet, ProblemRef,
                                   Selection, Status, TimelineMessage)
from msg_adapters.schemas import EVENT_KINDS, RUN_STATES, SELECTION_POLICIES

finite = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e12, max_value=1e12)
positive = st.floats(min_value=1e-6, max_value=1e9)
non_negative = st.floats(min_value=0.0, max_value=1e9)
ids = st.text(st.characters(blacklist_categories=("Cc", "Cs")), min_size=1, max_size=12)
names = st.from_regex(r"[a-z][a-z0-9_]{0,10}", fullmatch=True)
angles = st.floats(min_value=0.0, max_value=360.0, exclude_max=True)

_T0 = datetime(1990, 1, 1, tzinfo=timezone.utc)


def iso(t: datetime) -> str:
    return t.strftime("%Y-%m-%dT%H:%M:%S.") + f"{t.microsecond // 1000:03d}Z"


epochs_dt = st.integers(0, 100 * 365 * 86400 * 1000).map(lambda ms: _T0 + timedelta(milliseconds=ms))
epochs = epochs_dt.map(iso)


@st.composite
def orbits(draw, body="earth"):
    b = BODIES[body]
    rp_min = b.radius / b.du * 1.001
    a = draw(st.floats(min_value=rp_min * 1.01, max_value=rp_min * 50))
    e = draw(st.floats(min_value=0.0, max_value=min(0.95, 1.0 - rp_min / a)))
    return Orbit(a=a, e=e, i=draw(st.floats(0.0, 180.0)), raan=draw(angles), argp=draw(angles),
                 nu=draw(angles), ltan_h=draw(st.none() | st.floats(0.0, 24.0, exclude_max=True)))


@st.composite
def vehicles(draw):
    propulsion = draw(st.sampled_from(["impulsive", "low_thrust"]))
    thrust = draw(positive) if propulsion == "low_thrust" else draw(non_negative)
    return Vehicle(dry_mass=draw(positive), propellant=draw(non_negative), isp=draw(positive),
                   thrust=thrust, n_thrusters=draw(st.integers(1, 8)), propulsion=propulsion)


@st.composite
def manifests(draw):
    body = draw(st.sampled_from(sorted(BODIES)))
    sat_ids = draw(st.lists(ids, min_size=1, max_size=6, unique=True))
    sats = tuple(Satellite(id=s, mass=draw(positive), orbit=draw(orbits(body)),
                           slot=draw(st.none() | angles)) for s in sat_ids)
    return Manifest(id=draw(ids), vehicle=draw(vehicles()), start_orbit=draw(orbits(body)),
                    start_epoch=draw(epochs), satellites=sats,
                    disposal_orbit=draw(st.none() | orbits(body)), body=body,
                    strategy=draw(names))


json_scalars = (st.none() | st.booleans() | st.integers(-2 ** 53, 2 ** 53) | finite
                | st.text(max_size=8))
json_values = st.recursive(json_scalars, lambda kids: st.lists(kids, max_size=4)
                           | st.dictionaries(st.text(max_size=6), kids, max_size=4), max_leaves=12)
json_objects = st.dictionaries(st.text(max_size=6), json_values, max_size=4)


_swarms = st.fixed_dictionaries({}, optional={
    "n_particles": st.integers(1, 50), "n_generations": st.integers(0, 50),
    "repository_size": st.integers(1, 10000), "n_div": st.integers(1, 1000),
    "inertia": st.floats(0.0, 10.0), "mutation_rate": st.floats(0.0, 1.0),
    "max_velocity": st.none() | st.floats(1e-6, 10.0)})
_bounds = st.floats(1.05, 5.0) | st.tuples(st.floats(1.05, 2.0), st.floats(2.0, 5.0)).map(list)
#: valid optimiser settings (planning.OPTIMISER_RULES), budgets within planning.MAX_EVALUATIONS
optimisers = st.fixed_dictionaries({}, optional={
    "algorithm": st.sampled_from(["mopso", "hybrid", "paco"]), "seed": st.integers(0, 2 ** 53),
    "mopso": _swarms,
    "hybrid": st.fixed_dictionaries({}, optional={
        "r": st.integers(1, 6), "n_particles": st.lists(st.integers(1, 20), min_size=1, max_size=3),
        "n_generations": st.lists(st.integers(0, 20), min_size=1, max_size=3),
        "r_perc": st.floats(0.0, 1.0), "max_branches": st.none() | st.integers(1, 64)}),
    "paco": st.fixed_dictionaries({}, optional={
        "n_ants": st.integers(1, 10), "n_generations": st.integers(1, 10), "k": st.integers(1, 10),
        "inner": st.fixed_dictionaries({"n_particles": st.integers(1, 10),
                                        "n_generations": st.integers(0, 10)}),
        "limits": st.lists(st.none() | positive, min_size=2, max_size=2), "warm_start": st.booleans()}),
    "leg_variables": st.fixed_dictionaries({}, optional={"a_d": _bounds, "i_d": st.floats(0.0, 180.0)}),
    "tof_unit": st.sampled_from(["period", "day"]), "exploit_j2": st.booleans(),
    "low_thrust": st.fixed_dictionaries({}, optional={
        "fidelity": st.sampled_from(["shape_based", "analytical"]), "n_nodes": st.integers(8, 200)}),
    "workers": st.integers(1, 8), "n_release": st.none() | st.integers(1, 6)})


@st.composite
def constraints(draw):
    return Constraints(max_mission_days=draw(st.none() | positive),
                       max_release_days=draw(st.dictionaries(ids, positive, max_size=4)),
                       propellant_budget=draw(st.none() | positive),
                       penalty_factor=draw(positive), optimiser=draw(optimisers))


@st.composite
def legs(draw):
    return Leg(kind=draw(names), propellant=draw(non_negative),
               durations=draw(st.dictionaries(names, non_negative, max_size=3)),
               dv=draw(st.lists(finite, max_size=4)),
               variables=draw(st.dictionaries(names, finite | st.integers(-1000, 1000), max_size=3)))


problems = st.builds(ProblemRef, run_id=ids, manifest_id=ids)


@st.composite
def eval_requests(draw):
    n, k = draw(st.integers(1, 5)), draw(st.integers(1, 6))
    cands = tuple(tuple(draw(finite) for _ in range(k)) for _ in range(n))
    return EvalRequest(request_id=draw(ids), problem=draw(problems), candidates=cands,
                       want_legs=draw(st.booleans()))


@st.composite
def eval_results(draw):
    n = draw(st.integers(1, 5))
    costs = tuple((draw(finite), draw(finite)) for _ in range(n))
    with_legs = draw(st.booleans())
    leg_lists = tuple(tuple(draw(st.lists(legs(), max_size=3))) for _ in range(n)) if with_legs else None
    return EvalResult(request_id=draw(ids), problem=draw(problems), costs=costs, legs=leg_lists,
                      evaluator=draw(st.just("") | ids))


@st.composite
def plans(draw, body="earth"):
    order = draw(st.lists(ids, min_size=1, max_size=5, unique=True))
    times = sorted(draw(st.lists(epochs_dt, min_size=len(order), max_size=len(order))))
    masses = sorted(draw(st.lists(positive, min_size=len(order), max_size=len(order))), reverse=True)
    releases = [Release(satellite_id=s, leg=draw(legs()), epoch=iso(t), arrival=draw(orbits(body)),
                        mass_after=m) for s, t, m in zip(order, times, masses)]
    feasible = draw(st.booleans())
    violations = [] if feasible else draw(st.lists(st.text(max_size=20), max_size=3))
    return Plan(order=order, releases=releases, propellant=draw(non_negative),
                duration=draw(non_negative), feasible=feasible, violations=violations,
                disposal=draw(st.none() | legs()))


@st.composite
def plan_sets(draw):
    body = draw(st.sampled_from(sorted(BODIES)))
    return PlanSet(run_id=draw(ids), manifest_id=draw(ids), body=body,
                   plans=draw(st.lists(plans(body), max_size=3)))


@st.composite
def selections(draw):
    rid = draw(st.none() | ids)
    if draw(st.booleans()):
        return Selection(run_id=draw(ids), plan_index=draw(st.integers(0, 10 ** 6)), request_id=rid)
    return Selection(run_id=draw(ids), policy=draw(st.sampled_from(SELECTION_POLICIES)), request_id=rid)


cancels = st.builds(Cancel, run_id=st.just("*") | ids, request_id=ids)
eval_problems = st.builds(EvalProblem, run_id=ids, manifest=st.text(min_size=1, max_size=200),
                          constraints=st.text(max_size=200))


@st.composite
def timelines(draw):
    n = draw(st.integers(0, 6))
    starts = sorted(draw(st.lists(epochs_dt, min_size=n, max_size=n)))
    events = []
    for t in starts:
        kind = draw(st.sampled_from(EVENT_KINDS))
        sid = draw(ids) if kind == "release" else draw(st.none() | ids)
        end = t + timedelta(milliseconds=draw(st.integers(0, 10 ** 9)))
        events.append(TimelineEvent(kind=kind, start=iso(t), end=iso(end), satellite_id=sid,
                                    details=draw(json_objects)))
    return TimelineMessage(run_id=draw(ids), manifest_id=draw(ids),
                           timeline=Timeline(plan_index=draw(st.integers(0, 1000)), events=events),
                           request_id=draw(st.none() | ids))


statuses = st.builds(Status, run_id=ids, state=st.sampled_from(RUN_STATES),
                     generation=st.integers(0, 10 ** 6), evaluations=st.integers(0, 10 ** 12),
                     front_size=st.integers(0, 10 ** 4), hypervolume=st.none() | non_negative,
                     eta_s=st.none() | non_negative, node=st.just("") | ids,
                     request_id=st.none() | ids)

error_reports = st.builds(ErrorReport, topic=st.text(max_size=30), path=st.text(max_size=30),
                          reason=st.text(max_size=60), raw=st.text(max_size=200),
                          source_schema=st.none() | st.text(max_size=20),
                          raw_truncated=st.booleans(), node=st.just("") | ids,
                          request_id=st.none() | ids)

#: schema name -> strategy of valid objects of that document.
BY_SCHEMA = {
    "manifest": manifests(), "constraints": constraints(), "eval_request": eval_requests(),
    "eval_result": eval_results(), "plan": plan_sets(), "select": selections(),
    "timeline": timelines(), "status": statuses, "error": error_reports, "cancel": cancels,
    "eval_problem": eval_problems,
}
