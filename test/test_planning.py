"""planning.plan: each optimiser on a tiny impulsive scenario against brute force; progress,
cancellation, determinism; every plan physically consistent; scenario files load."""
import dataclasses
import itertools
from pathlib import Path

import numpy as np
import pytest

from deploy_planner.model import Constraints
from deploy_planner.planning import load_scenario, optimiser_settings, plan
from deploy_planner.routing.consistency import assert_consistent
from deploy_planner.routing.pareto import non_dominated
from deploy_planner.routing.route import RouteModel
from test.routing.test_route import FIXED, leo_manifest

SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"


def brute_front(man, cons):
    model = RouteModel(man, cons)
    orders = np.array(list(itertools.permutations(range(model.N))))
    F = model.objectives(model.advance(model.initial_state(), orders, np.zeros((len(orders), 0)))[0])
    keep = non_dominated(F)
    return {tuple(model.ids[j] for j in orders[q]) for q in keep}, F[keep]


@pytest.mark.parametrize("algo,opt", [
    ("mopso", {"mopso": {"n_particles": 12, "n_generations": 15}}),
    ("hybrid", {"hybrid": {"r": 2, "n_particles": [8, 4], "n_generations": [8, 4], "r_perc": 0.5,
                           "max_branches": None}}),
])
def test_optimiser_finds_brute_force_front(algo, opt):
    man = leo_manifest(4)
    cons = Constraints(optimiser={"algorithm": algo, "leg_variables": FIXED, **opt})
    best_orders, best_F = brute_front(man, cons)
    plans, info = plan(man, cons, seed=1)
    assert info.algorithm == algo and info.n_evaluations > 0
    assert {tuple(p.order) for p in plans} == best_orders
    got = np.array(sorted((p.propellant, p.duration) for p in plans))
    np.testing.assert_allclose(got, best_F[np.argsort(best_F[:, 0])], rtol=1e-9)
    assert_consistent(plans, man)


def test_paco_with_leg_variables_consistent_and_deterministic():
    man = leo_manifest(4)
    legs = {"a_d": [1.1, 1.3], "i_d": [66.0, 66.0], "tof1": [0.45, 0.6], "tof2": [0.45, 0.6]}
    cons = Constraints(optimiser={"algorithm": "paco", "leg_variables": legs,
                                  "paco": {"n_ants": 4, "n_generations": 3, "inner": {"n_particles": 6,
                                                                                      "n_generations": 4}}})
    seen = []
    plans, info = plan(man, cons, seed=2, progress=lambda p: seen.append(p.stage))
    assert plans and "paco" in seen
    assert_consistent(plans, man)
    plans2, _ = plan(man, cons, seed=2)
    assert [(p.order, p.propellant) for p in plans] == [(p.order, p.propellant) for p in plans2]
    assert all(r.leg.kind == "j2_drift" for p in plans for r in p.releases)


def test_progress_callback_cancels():
    man = leo_manifest(4)
    cons = Constraints(optimiser={"algorithm": "mopso", "leg_variables": FIXED,
                                  "mopso": {"n_particles": 8, "n_generations": 50}})
    calls = []
    plans, info = plan(man, cons, seed=0, progress=lambda p: calls.append(p) or len(calls) < 3)
    assert info.cancelled and len(calls) == 3
    assert_consistent(plans, man)


def test_unknown_algorithm_rejected():
    with pytest.raises(ValueError):
        optimiser_settings({"algorithm": "annealing"})


@pytest.mark.parametrize("path", sorted(SCENARIOS.glob("*.yaml")), ids=lambda p: p.stem)
def test_scenarios_load_and_evaluate_consistently(path):
    man, cons = load_scenario(path)
    opt = dict(cons.optimiser)
    opt.update(mopso={"n_particles": 6, "n_generations": 2},
               hybrid={"r": 2, "n_particles": [4], "n_generations": [1], "max_branches": 3},
               paco={"n_ants": 2, "n_generations": 1, "inner": {"n_particles": 4, "n_generations": 1}})
    plans, _ = plan(man, dataclasses.replace(cons, optimiser=opt), seed=0)
    assert plans
    assert_consistent([p for p in plans if not any("failed" in v for v in p.violations)], man)


def test_lambert_calls_counted_per_leg():
    """RunInfo.counters['lambert']: two Lambert solves per impulsive J2-drift leg, one per
    direct leg (seed 000 Table 3.8 measures cost in Lambert calls)."""
    man = leo_manifest(4)  # every RAAN differs: 4 J2-drift legs of 2 Lambert arcs per route
    cons = Constraints(optimiser={"algorithm": "mopso", "leg_variables": FIXED,
                                  "mopso": {"n_particles": 6, "n_generations": 2}})
    _, info = plan(man, cons, seed=0)
    assert info.counters["lambert"] == info.n_evaluations * 4 * 2
    assert info.counters["low_thrust_j2_drift"] == 0


def test_total_dv_is_that_of_each_plan_route(monkeypatch):
    """RunInfo.total_dv comes from the evaluation that built the plans; it must equal the
    end-state delta-v of each plan's route evaluated on its own (one row per call)."""
    import deploy_planner.planning as planning

    seen = {}
    build = planning.build_plans_and_states

    def spy(model, orders, legs):  # reversed: plan() must reorder the states with the plans
        seen["routes"] = (np.array(orders)[::-1], np.array(legs)[::-1])
        return build(model, *seen["routes"])

    monkeypatch.setattr(planning, "build_plans_and_states", spy)
    man = leo_manifest(4)
    legs = {"a_d": [1.1, 1.3], "i_d": [66.0, 66.0], "tof1": [0.45, 0.6], "tof2": [0.45, 0.6]}
    cons = Constraints(optimiser={"algorithm": "mopso", "leg_variables": legs,
                                  "mopso": {"n_particles": 8, "n_generations": 4}})
    plans, info = plan(man, cons, seed=3)
    assert len(plans) >= 2 and len(info.total_dv) == len(plans)
    model = RouteModel(man, cons)
    orders, leg_vars = seen["routes"]
    each = []
    for q in range(orders.shape[0]):
        S, _ = model.advance(model.initial_state(), orders[q:q + 1], leg_vars[q:q + 1])
        T = model.totals(S)[0]
        each.append((float(T[0]), float(T[1]), float(S[0, model.layout.DV])))
    each.sort(key=lambda e: (e[0], e[1]))
    assert [(p.propellant, p.duration, dv) for p, dv in zip(plans, info.total_dv)] == each


# -- checks of the inputs (planning.check_optimiser / check_inputs) ----------------------------

from deploy_planner import planning  # noqa: E402
from deploy_planner.model import ModelError  # noqa: E402


def _mopso(**opt):
    return Constraints(optimiser={"algorithm": "mopso", "leg_variables": FIXED,
                                  "mopso": {"n_particles": 4, "n_generations": 1}, **opt})


def _model_error(man, cons):
    with pytest.raises(ModelError) as err:
        plan(man, cons, seed=0)
    return err.value


@pytest.mark.parametrize("body, a_d", [("earth", [0.5, 0.9]), ("earth", [1.0, 1.3]), ("sun", 0.004)])
def test_a_d_below_the_surface_names_the_constraint(body, a_d):
    """Wrong only with this manifest's body: a ModelError of the constraints document, in words
    (it was numpy's 'cannot reshape array of size 0' from an empty front)."""
    man = dataclasses.replace(leo_manifest(3), body=body)
    if body == "sun":  # 1 DU = 1 AU: orbits of about 1 AU, the Sun's radius is 0.00465 AU
        sats = tuple(dataclasses.replace(s, orbit=dataclasses.replace(s.orbit, a=1.0 + 0.1 * k))
                     for k, s in enumerate(man.satellites))
        man = dataclasses.replace(man, satellites=sats, start_orbit=dataclasses.replace(man.start_orbit, a=0.9))
    err = _model_error(man, _mopso(leg_variables={**FIXED, "a_d": a_d}))
    assert (err.field, err.document) == ("optimiser.leg_variables.a_d", "constraints")
    assert f"not above the {body}'s surface" in err.reason


def test_a_d_just_above_the_surface_plans():
    plans, _ = plan(leo_manifest(3), _mopso(leg_variables={**FIXED, "a_d": [1.001, 1.2]}), seed=0)
    assert plans


@pytest.mark.parametrize("opt, field, words", [
    ({"n_release": 4}, "optimiser.n_release", "at most the manifest's 3 satellites"),
    ({"algorithm": "paco", "paco": {"start_node": 3}}, "optimiser.paco.start_node",
     "from 0 to 2 (the manifest has 3 satellites), got 3"),
    ({"algorithm": "hybrid", "hybrid": {"r": 1, "n_particles": [100, 100], "n_generations": [99, 99],
                                        "max_branches": None}},
     "optimiser.hybrid", "for 3 satellites"),
])
def test_constraints_wrong_for_this_manifest(opt, field, words):
    err = _model_error(leo_manifest(3), _mopso(**opt))
    assert (err.field, err.document) == (field, "constraints") and words in err.reason, err.reason


def test_release_limit_of_an_unknown_satellite_is_quoted():
    cons = dataclasses.replace(_mopso(), max_release_days={"no such": 10.0})
    err = _model_error(leo_manifest(3), cons)
    assert (err.field, err.document) == ('max_release_days["no such"]', "constraints")


def test_route_model_errors_say_which_document():
    err = _model_error(leo_manifest(3, propulsion="low_thrust"), _mopso(launch_vinf_kms=1.0))
    assert (err.field, err.document) == ("optimiser.launch_vinf_kms", "constraints")
    err = _model_error(dataclasses.replace(leo_manifest(3), strategy="zzz"), _mopso())
    assert (err.field, err.document) == ("strategy", "manifest")


@pytest.mark.parametrize("epoch", ["1899-12-31T23:59:59Z", "2200-01-01T00:00:00Z", "9999-12-31T00:00:00Z"])
def test_start_epoch_out_of_range_in_the_domain(epoch):
    err = _model_error(dataclasses.replace(leo_manifest(3), start_epoch=epoch), _mopso())
    assert (err.field, err.document) == ("start_epoch", "manifest")


def test_settings_built_in_python_are_checked_too():
    with pytest.raises(ModelError) as err:
        optimiser_settings({"algorithm": "mopso", "mopso": {"n_particles": 2.5}})
    assert (err.value.field, err.value.document) == ("optimiser.mopso.n_particles", "constraints")
    assert err.value.reason == "must be an integer from 1 to 10000, got 2.5"


def test_evaluation_budget_formulas():
    algo, s = optimiser_settings({"algorithm": "mopso", "mopso": {"n_particles": 7, "n_generations": 4}})
    assert planning.evaluation_budget(algo, s, None) == 35
    algo, s = optimiser_settings({"algorithm": "paco", "paco": {
        "n_ants": 3, "n_generations": 2, "inner": {"n_particles": 4, "n_generations": 1}}})
    assert planning.evaluation_budget(algo, s, 5) == 2 * 3 * 4 * 2
    algo, s = optimiser_settings({"algorithm": "hybrid", "hybrid": {
        "r": 2, "n_particles": [3, 2], "n_generations": [1, 0], "max_branches": 4}})
    # levels: 1 x 3 x 2 = 6; then min(4, 6) = 4 branches x 2 x 1 = 8, twice (last entry reused)
    assert planning.evaluation_budget(algo, s, 6) == 6 + 8 + 8
    assert planning.evaluation_budget(algo, s, None) == 6


def test_an_empty_front_is_an_empty_result():
    """Every candidate fails (transfer arcs must stay above 10^9 km): no plans, no exception
    (was numpy's 'cannot reshape array of size 0')."""
    plans, info = plan(leo_manifest(3), _mopso(r_min_km=1e9), seed=0)
    assert plans == [] and info.n_evaluations == 8


def test_routes_that_cannot_be_dated_are_dropped():
    """A low-thrust vehicle of 1 nN: its routes would end after year 9999 (was 'date value out
    of range' from the epoch formatting); they are dropped and counted."""
    man = leo_manifest(3, propulsion="low_thrust")
    man = dataclasses.replace(man, vehicle=dataclasses.replace(man.vehicle, thrust=1e-9))
    cons = Constraints(optimiser={"algorithm": "mopso", "leg_variables": {"a_d": [1.1, 1.2]},
                                  "low_thrust": {"fidelity": "analytical"},
                                  "mopso": {"n_particles": 4, "n_generations": 1}})
    plans, info = plan(man, cons, seed=0)
    assert info.n_undatable > 0
    assert all(p.releases[-1].epoch < "9999" for p in plans)


def test_scenario_files_reject_unknown_top_level_keys(tmp_path):
    from msg_adapters import DecodeError

    text = (SCENARIOS / "seed000_4_4_1_leo6.yaml").read_text()
    path = tmp_path / "s.yaml"
    path.write_text(text + "\nconstraint:\n  schema: constraints@1\n")  # a typo: ignored before
    with pytest.raises(DecodeError) as err:
        load_scenario(path)
    assert (err.value.path, err.value.reason) == ("$.constraint", "unknown field of a scenario; "
                                                                  "known: constraints, manifest")


# -- budgets in wall time and evaluations (issue 14 item 1) ----------------------------------

def _long_mopso(budget):
    return Constraints(optimiser={"algorithm": "mopso", "leg_variables": FIXED, "budget": budget,
                                  "mopso": {"n_particles": 10, "n_generations": 100_000}})


def test_a_spent_evaluation_budget_ends_the_run_with_its_front():
    man = leo_manifest(4)
    plans, info = plan(man, _long_mopso({"evaluations": 45}), seed=0)
    # checked after every generation of 10: stops at the first boundary at or past 45
    assert info.n_evaluations == 50 and info.stopped_by == "evaluations" and not info.cancelled
    assert plans and info.budget == {"evaluations": 45}
    assert_consistent(plans, man)


def test_a_spent_wall_budget_ends_the_run_and_settings_beyond_the_limit_are_accepted():
    man = leo_manifest(4)
    # 10 x 100001 evaluations is over MAX_EVALUATIONS: accepted because the budget bounds the run
    plans, info = plan(man, _long_mopso({"wall_s": 0.5}), seed=0)
    assert info.stopped_by == "wall_s" and plans and 0.5 <= info.wall_time_s < 5.0
    with pytest.raises(ModelError) as err:  # without a budget, the settings' count is the limit
        plan(man, _long_mopso(None), seed=0)
    assert err.value.field == "optimiser.mopso"


def test_a_run_within_its_budget_is_not_marked_stopped():
    plans, info = plan(leo_manifest(4), Constraints(optimiser={
        "algorithm": "mopso", "leg_variables": FIXED, "budget": {"wall_s": 600},
        "mopso": {"n_particles": 4, "n_generations": 2}}), seed=0)
    assert info.stopped_by is None and info.n_evaluations == 12


@pytest.mark.parametrize("budget,field,words", [
    ({"wall_s": 0}, "optimiser.budget.wall_s", "must be a number > 0 and <= 86400, got 0"),
    ({"wall_s": "10"}, "optimiser.budget.wall_s", "must be a number > 0 and <= 86400, got '10'"),
    ({"evaluations": 2.5}, "optimiser.budget.evaluations", "must be an integer from 1 to 1000000, got 2.5"),
    ({"minutes": 1}, "optimiser.budget.minutes", "unknown field; known: evaluations, wall_s"),
])
def test_bad_budgets_name_their_field(budget, field, words):
    with pytest.raises(ModelError) as err:
        planning.check_optimiser({"budget": budget})
    assert (err.value.field, err.value.reason, err.value.document) == (field, words, "constraints")


# -- interim fronts (issue 14 item 2) ----------------------------------------------------------

def _weakly_dominated_by(point, front):
    return any(q[0] <= point[0] + 1e-12 and q[1] <= point[1] + 1e-12 for q in front)


@pytest.mark.parametrize("algo,opt", [
    ("mopso", {"mopso": {"n_particles": 8, "n_generations": 12, "repository_size": 3}}),
    ("hybrid", {"hybrid": {"r": 2, "n_particles": [6, 4], "n_generations": [3, 5]}}),
    ("paco", {"paco": {"n_ants": 3, "n_generations": 4, "inner": {"n_particles": 4, "n_generations": 2}}}),
])
def test_interim_fronts_are_never_better_than_the_final_one(algo, opt):
    """A small repository drops points by crowding: the final front is merged with every
    front handed out, so it weakly dominates each of them."""
    man = leo_manifest(4)
    legs = {"a_d": [1.1, 1.3], "i_d": [66.0, 66.0], "tof1": [0.45, 0.6], "tof2": [0.45, 0.6]}
    cons = Constraints(optimiser={"algorithm": algo, "leg_variables": legs, **opt})
    seen = []
    plans, info = plan(man, cons, seed=3, on_front=lambda ps, p: seen.append((ps, p.stage)),
                       front_period_s=0.0)
    assert seen and plans
    final = [(p.propellant, p.duration) for p in plans]
    for interim, _stage in seen:
        assert interim and all(_weakly_dominated_by((p.propellant, p.duration), final) for p in interim)
    if algo == "hybrid":  # partial routes are no front: only the last level hands any out
        assert {stage for _, stage in seen} == {"level 2/2"}
    assert_consistent(plans, man)
    assert sorted(final) == final and len(set(final)) == len(final)


def test_interim_fronts_are_rate_limited_and_do_not_count_as_leg_calls():
    man = leo_manifest(4)
    cons = Constraints(optimiser={"algorithm": "mopso", "leg_variables": FIXED,
                                  "mopso": {"n_particles": 6, "n_generations": 20}})
    _, quiet = plan(man, cons, seed=1)
    seen = []
    _, info = plan(man, cons, seed=1, on_front=lambda ps, p: seen.append(p.generation),
                   front_period_s=3600.0)
    assert seen == [0] and info.counters == quiet.counters


# -- beam search and the portfolio (issue 14 items 3-4) ----------------------------------------

BEAM_LEGS = {"a_d": [1.1, 1.3], "i_d": [66.0, 66.0], "tof1": [0.45, 0.6], "tof2": [0.45, 0.6]}


def test_beam_through_planning_names_its_finders():
    man = leo_manifest(4)
    cons = Constraints(optimiser={"algorithm": "beam", "leg_variables": BEAM_LEGS, "beam": {
        "width": 6, "leg_samples": 6, "refine_rounds": 1, "refine_samples": 4, "polish_orders": 2,
        "polish": {"n_particles": 6, "n_generations": 3}}})
    plans, info = plan(man, cons, seed=2)
    assert info.algorithm == "beam" and plans and info.stopped_by is None
    assert {p.found_by for p in plans} <= {"beam", "polish"} and all(p.found_by for p in plans)
    assert_consistent(plans, man)


def test_auto_is_the_default_and_spends_the_default_budget_unless_given_one():
    man = leo_manifest(4)
    assert planning.default_budget(4).wall_s == 10.0 and planning.default_budget(8).wall_s == 60.0
    assert planning.default_budget(96).wall_s == 110.0
    cons = Constraints(optimiser={"leg_variables": BEAM_LEGS, "budget": {"evaluations": 3000},
                                  "beam": {"width": 6, "leg_samples": 6, "polish_orders": 1}})
    plans, info = plan(man, cons, seed=0)
    assert info.algorithm == "auto" and info.stopped_by == "evaluations" and 3000 <= info.n_evaluations
    assert plans and all(p.found_by in ("beam", "polish", "mopso", "beam-wide", "beam-stochastic", "paco",
                                        "hybrid", "local", "probe") for p in plans)
    assert_consistent(plans, man)
    algo, settings = optimiser_settings({})
    assert algo == "auto" and settings.optimisers == ("mopso", "beam-stochastic", "paco", "hybrid")


def test_auto_with_one_objective_leaves_paco_out():
    man = leo_manifest(4)
    cons = Constraints(optimiser={"leg_variables": FIXED, "objective": "delta_v",
                                  "budget": {"evaluations": 400}})
    plans, info = plan(man, cons, seed=0)
    assert plans and "paco" not in {p.found_by for p in plans}


@pytest.mark.parametrize("opt,field,words", [
    ({"beam": {"width": 0}}, "optimiser.beam.width", "must be an integer from 1 to 10000, got 0"),
    ({"beam": {"refine_sigma": 0}}, "optimiser.beam.refine_sigma", "must be a number > 0 and <= 1, got 0"),
    ({"auto": {"optimisers": ["mopso", "sa"]}}, "optimiser.auto.optimisers[1]",
     "must be one of mopso, beam-stochastic, paco, hybrid; got 'sa'"),
    ({"algorithm": "beam", "beam": {"width": 10000, "leg_samples": 10000}}, "optimiser.beam", None),
    ({"auto": {"final_share": 0.95}}, "optimiser.auto.final_share", "must be a number >= 0 and <= 0.9, got 0.95"),
    ({"auto": {"first_share": 0.8, "final_share": 0.3}}, "optimiser.auto",
     "final_share must be in [0, 1) and first_share + final_share <= 1"),
])
def test_beam_and_auto_settings_are_checked(opt, field, words):
    with pytest.raises(ModelError) as err:
        planning.check_inputs(leo_manifest(4), Constraints(optimiser=opt))
    assert err.value.field == field and (words is None or err.value.reason == words)
