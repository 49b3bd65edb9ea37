"""Small valid documents of every schema, as JSON-ready dicts (fresh copies per call).

Keys are schema names; ``"name@version"`` keys are a second version of one schema (the
``eval_request`` sample is version 1, the one with text candidates, and ``"eval_request@2"``
the same request as the planner writes it now; ``"select"`` is select@1, ``"select@2"`` one
with a request id).
"""
import json

_ORBIT = {"a": 1.1, "e": 0.001, "i": 97.5, "raan": 10.0, "argp": 0.0, "nu": 0.0}
_LEG = {"kind": "j2_drift", "propellant": 12.5,
        "durations": {"transfer_1": 0.02, "drift_wait": 30.0, "transfer_2": 0.02},
        "dv": [0.05, 0.01], "variables": {"a_d": 1.15, "i_d": 97.0}}
_PROBLEM = {"run_id": "run-1", "manifest_id": "demo"}

_SAMPLES = {
    "manifest": {
        "schema": "manifest@1", "id": "demo", "body": "earth", "strategy": "auto",
        "start_epoch": "2026-01-01T00:00:00Z",
        "vehicle": {"dry_mass": 500.0, "propellant": 200.0, "isp": 320.0, "thrust": 0.0,
                    "n_thrusters": 1, "propulsion": "impulsive", "payload_capacity": 1000.0},
        "start_orbit": _ORBIT,
        "satellites": [
            {"id": "sat-1", "mass": 100.0, "orbit": {**_ORBIT, "a": 1.12}},
            {"id": "sat-2", "mass": 150.0, "orbit": {**_ORBIT, "a": 1.13, "raan": 40.0}, "slot": 90.0},
            {"id": "sat-3", "mass": 150.0, "orbit": {**_ORBIT, "a": 1.14, "ltan_h": 10.5}},
            {"id": "sat-4", "mass": 120.0, "orbit": {**_ORBIT, "a": 1.15, "e": 0.01}},
        ],
        "disposal_orbit": {**_ORBIT, "a": 1.09, "e": 0.02},
    },
    "constraints": {
        "schema": "constraints@1", "max_mission_days": 365.0,
        "max_release_days": {"sat-1": 100.0, "sat 2": 200.0}, "propellant_budget": 180.0,
        "penalty_factor": 1000.0, "optimiser": {
            "algorithm": "mopso", "seed": 7, "mopso": {"n_particles": 40, "n_generations": 200},
            "leg_variables": {"a_d": [1.1, 1.2], "i_d": 97.5}, "low_thrust": {"fidelity": "analytical"}},
    },
    "eval_request": {"schema": "eval_request@1", "request_id": "req-7", "problem": _PROBLEM,
                     "candidates": [[0.1, 0.2, 3.0], [0.5, 0.6, 1.0]], "want_legs": True},
    # the candidates above as little-endian float64, base64
    "eval_request@2": {"schema": "eval_request@2", "request_id": "req-7", "problem": _PROBLEM,
                       "candidates": {"shape": [2, 3], "float64_le": "mpmZmZmZuT+amZmZmZnJPwAAAAAAAAh"
                                                                     "AAAAAAAAA4D8zMzMzMzPjPwAAAAAAAPA/"},
                       "want_legs": True},
    "eval_result": {"schema": "eval_result@1", "request_id": "req-7", "problem": _PROBLEM,
                    "costs": [[120.0, 80.5], [99.0, 120.25]], "legs": [[_LEG], [_LEG, _LEG]],
                    "evaluator": "evaluator-1"},
    "plan": {"schema": "plan@2", "run_id": "run-1", "manifest_id": "demo", "body": "earth", "final": True,
             "plans": [{
                 "order": ["sat-2", "sat-1"],
                 "releases": [
                     {"satellite_id": "sat-2", "leg": _LEG, "epoch": "2026-01-31T00:00:00.000Z",
                      "arrival": {**_ORBIT, "a": 1.13}, "mass_after": 700.0},
                     {"satellite_id": "sat-1", "leg": _LEG, "epoch": "2026-03-02T00:00:00.000Z",
                      "arrival": {**_ORBIT, "a": 1.12}, "mass_after": 580.0}],
                 "propellant": 25.0, "duration": 60.04, "feasible": True, "violations": [],
                 "disposal": None}]},
    "select": {"schema": "select@1", "run_id": "run-1", "plan_index": 0},
    "select@2": {"schema": "select@2", "run_id": "run-1", "policy": "knee", "request_id": "sel-1"},
    "cancel": {"schema": "cancel@1", "run_id": "*", "request_id": "cancel-1"},
    "eval_problem": {"schema": "eval_problem@1", "run_id": "demo.0123456789abcdef.1-s0",
                     "manifest": "{\"schema\":\"manifest@1\"}", "constraints": ""},
    "timeline": {"schema": "timeline@1", "run_id": "run-1", "manifest_id": "demo", "plan_index": 0,
                 "events": [
                     {"kind": "burn", "start": "2026-01-01T00:00:00.000Z",
                      "end": "2026-01-01T00:10:00.000Z", "satellite_id": None,
                      "details": {"dv": 0.05, "part": "transfer_1"}},
                     {"kind": "drift_wait", "start": "2026-01-01T00:10:00.000Z",
                      "end": "2026-01-31T00:00:00.000Z", "satellite_id": None, "details": {}},
                     {"kind": "release", "start": "2026-01-31T00:00:00.000Z",
                      "end": "2026-01-31T00:00:00.000Z", "satellite_id": "sat-2", "details": {}}]},
    "status": {"schema": "status@1", "run_id": "run-1", "node": "planner", "state": "running",
               "generation": 12, "evaluations": 4800, "front_size": 17, "hypervolume": 0.82,
               "eta_s": 35.0},
    "error": {"schema": "error@1", "source_schema": "manifest@1", "topic": "/deploy/manifest",
              "path": "$.satellites[3].orbit.e", "reason": "must be < 1", "raw": "{...}",
              "raw_truncated": False, "node": "planner"},
}


def sample(name: str) -> dict:
    """A fresh valid document of schema ``name``."""
    return json.loads(json.dumps(_SAMPLES[name]))  # no shared sub-objects (deepcopy keeps them)


NAMES = sorted(_SAMPLES)
