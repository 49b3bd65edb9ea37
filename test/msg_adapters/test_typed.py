"""msg_adapters.typed: every document <-> its deploy_planner_msgs message, epochs, settings as
parameters, paths in the messages' field names, and the text of a message no document holds."""
import json
import math

import pytest
from rcl_interfaces.msg import Parameter, ParameterValue
from rclpy.serialization import serialize_message

import msg_adapters
from msg_adapters import typed
from msg_adapters.typed import _parameters
from msg_adapters.typed.documents import message_path
from msg_adapters.typed.epoch import iso_to_sec_nsec, sec_nsec_to_iso

from .samples import NAMES, sample
from .typed_mutants import copy, valid_message


def _tree(obj):
    """The document of ``obj``, its epochs as the typed messages write them (UTC, milliseconds)."""
    from msg_adapters._common import EPOCH_FORMAT

    def normal(x):
        if isinstance(x, dict):
            return {k: normal(v) for k, v in x.items()}
        if isinstance(x, list):
            return [normal(v) for v in x]
        if isinstance(x, str) and EPOCH_FORMAT.fullmatch(x):
            return sec_nsec_to_iso(*iso_to_sec_nsec(x))
        return x
    return normal(json.loads(msg_adapters.encode(obj)))


@pytest.mark.parametrize("name", [n for n in NAMES if n != "eval_problem"])
def test_every_sample_round_trips(name):
    obj = msg_adapters.decode_tree(sample(name))
    msg = typed.to_msg(obj)
    back = typed.from_msg(copy(msg))  # through CDR
    assert _tree(back) == _tree(obj)  # (json: 27 == 27.0 for a leg's integer variables)
    assert typed.to_tree(msg)["schema"] == msg_adapters.DOCUMENTS[name.split("@")[0]].schema


def test_eval_problem_carries_the_documents_as_the_planner_received_them():
    msg = valid_message("eval_problem")
    back = typed.from_msg(copy(msg))
    assert back.manifest == typed.document_text(msg.manifest) and back.constraints == typed.document_text(msg.constraints[0])
    with pytest.raises(ValueError, match="not a valid manifest"):
        typed.to_msg(msg_adapters.EvalProblem("r", '{"schema":"manifest@1"}', ""))


@pytest.mark.parametrize("text,sec,nsec,back", [
    ("2025-01-01T00:00:00Z", 1735689600, 0, "2025-01-01T00:00:00.000Z"),
    ("2025-01-01T02:07:11.167Z", 1735697231, 167_000_000, "2025-01-01T02:07:11.167Z"),
    ("2026-01-01T02:00:00+02:00", 1767225600, 0, "2026-01-01T00:00:00.000Z"),
    ("1900-01-01T00:00:00Z", -2208988800, 0, "1900-01-01T00:00:00.000Z"),
    ("2199-12-31T23:59:59.999999999Z", 7258118399, 999_999_999, "2199-12-31T23:59:59.999999999Z"),
    ("2040-06-01T12:00:00.5-03:30", 2222177400, 500_000_000, "2040-06-01T15:30:00.500Z"),
    ("2030-01-01T00:00:00.000001Z", 1893456000, 1000, "2030-01-01T00:00:00.000001Z"),
])
def test_epochs(text, sec, nsec, back):
    assert iso_to_sec_nsec(text) == (sec, nsec)
    assert sec_nsec_to_iso(sec, nsec) == back
    assert iso_to_sec_nsec(back) == (sec, nsec)


def test_bad_epochs():
    for text in ("2025-01-01", "2025-01-01T24:00:00Z", "2025-02-30T00:00:00Z", "2025-01-01T00:00:00+24:00"):
        with pytest.raises(ValueError):
            iso_to_sec_nsec(text)
    for sec, nsec in ((0, 10 ** 9), (0, -1), (2 ** 62, 0), (-(2 ** 62), 0)):
        with pytest.raises(ValueError):
            sec_nsec_to_iso(sec, nsec)
    msg = valid_message("manifest")
    msg.start_epoch.sec = -(2 ** 63)
    with pytest.raises(msg_adapters.DecodeError) as exc:
        typed.from_msg(msg)
    assert exc.value.path == "$.start_epoch"


def test_settings_as_parameters():
    tree = {"algorithm": "mopso", "seed": 7, "budget": {"wall_s": 2.5, "evaluations": None},
            "mopso": {"n_particles": 40}, "hybrid": {"n_particles": [10, 20]}, "paco": {"limits": [None, 500.0]},
            "auto": {"optimisers": []}, "exploit_j2": True, "phasing": {}}
    params = _parameters.to_parameters(tree)
    assert [p.name for p in params] == ["algorithm", "seed", "budget.wall_s", "budget.evaluations",
                                        "mopso.n_particles", "hybrid.n_particles", "paco.limits",
                                        "auto.optimisers", "exploit_j2"]
    back = _parameters.from_parameters("$.optimiser", params)
    assert back == {k: v for k, v in tree.items() if v != {}}
    assert math.isnan(params[6].value.double_array_value[0])


@pytest.mark.parametrize("names,path,words", [
    (["a", "a"], "$.optimiser[1].name", "given twice"),
    (["a", "a.b"], "$.optimiser[1].name", "set as a value and used as a level"),
    (["a.b", "a"], "$.optimiser[1].name", "is a level"),
    (["a..b"], "$.optimiser[0].name", "not a dotted setting name"),
    (["a." * 40 + "b"], "$.optimiser[0].name", "more than 30 levels"),
])
def test_bad_setting_names(names, path, words):
    params = [Parameter(name=n, value=ParameterValue(type=2, integer_value=1)) for n in names]
    with pytest.raises(msg_adapters.DecodeError) as exc:
        _parameters.from_parameters("$.optimiser", params)
    assert exc.value.path == path and words in exc.value.reason


def test_an_unused_parameter_type_is_named():
    params = [Parameter(name="seed", value=ParameterValue(type=5))]
    with pytest.raises(msg_adapters.DecodeError) as exc:
        _parameters.from_parameters("$.optimiser", params)
    assert exc.value.path == "$.optimiser[0].value.type"


@pytest.mark.parametrize("edit,path", [
    (lambda m: setattr(m.vehicle, "isp_s", -1.0), "$.vehicle.isp_s"),
    (lambda m: setattr(m.satellites[0].orbit, "a_du", 0.5), "$.satellites[0].orbit.a_du"),
    (lambda m: setattr(m.satellites[1], "mass_kg", math.inf), "$.satellites[1].mass_kg"),
    (lambda m: setattr(m.disposal_orbit[0], "e", 1.5), "$.disposal_orbit[0].e"),
    (lambda m: setattr(m.vehicle, "payload_capacity_kg", [-3.0]), "$.vehicle.payload_capacity_kg"),
    (lambda m: setattr(m, "body", "moon"), "$.body"),
])
def test_manifest_errors_name_the_message_field(edit, path):
    msg = valid_message("manifest")
    edit(msg)
    with pytest.raises(msg_adapters.DecodeError) as exc:
        typed.from_msg(msg, "manifest")
    assert exc.value.path == path and exc.value.schema == "deploy_planner_msgs/msg/Manifest"


def test_constraint_and_plan_errors_name_the_message_field():
    c = valid_message("constraints")
    c.max_release_days[0].days = -1.0
    with pytest.raises(msg_adapters.DecodeError) as exc:
        typed.from_msg(c)
    assert exc.value.path == "$.max_release_days[0].days"
    p = valid_message("plan")
    p.plans[0].releases[0].leg.durations[1].duration_d = -2.0
    with pytest.raises(msg_adapters.DecodeError) as exc:
        typed.from_msg(p)
    assert exc.value.path == "$.plans[0].releases[0].leg.durations[1].duration_d"
    r = valid_message("eval_request")
    r.width = r.width + 1
    with pytest.raises(msg_adapters.DecodeError) as exc:
        typed.from_msg(r)
    assert exc.value.path == "$.candidates"


def test_message_path_of_tree_paths():
    assert message_path("$.satellites[2].orbit.a") == "$.satellites[2].orbit.a_du"
    assert message_path("$.optimiser.mopso.n_particles") == "$.optimiser.mopso.n_particles"
    assert message_path("$.events[3].details.propellant") == "$.events[3].propellant_kg"
    assert message_path("$.plans[0].disposal.propellant") == "$.plans[0].disposal[0].propellant_kg"
    assert message_path("$") == "$" and message_path("not a path") == "not a path"


def test_text_of_a_message_no_document_holds_is_the_same_decoded_from_a_bag():
    from mcap.records import Schema
    from mcap_ros2.decoder import DecoderFactory

    from deploy_planner.recording.definitions import definition

    m = valid_message("constraints")
    m.optimiser = [Parameter(name="a." * 50 + "b")]
    m.penalty_factor = math.nan
    d = definition("deploy_planner_msgs/msg/Constraints")
    decoded = DecoderFactory().decoder_for("cdr", Schema(id=1, name=d.name, encoding="ros2msg",
                                                         data=d.text.encode()))(serialize_message(m))
    text = typed.document_text(m)
    assert text.startswith('{"Constraints":') and "NaN" in text
    assert typed.document_text(decoded, "constraints") == text


def test_definitions_hold_every_dependency_once():
    from deploy_planner.recording.definitions import definition

    d = definition("deploy_planner_msgs/msg/EvalProblem")
    deps = [line for line in d.text.splitlines() if line.startswith("MSG: ")]
    assert len(deps) == len(set(deps)) and "MSG: rcl_interfaces/ParameterValue" in deps
    assert d.type_hash.startswith("RIHS01_")


def test_paths_of_keys_legs_of_results_and_timeline_details():
    c = valid_message("constraints")
    c.max_release_days[1].satellite_id = ""
    with pytest.raises(msg_adapters.DecodeError) as exc:
        typed.from_msg(c)
    assert exc.value.path == "$.max_release_days[1].satellite_id"
    r = typed.to_msg(msg_adapters.decode_tree(sample("eval_result")))
    assert len(r.legs), "the sample has legs"
    r.legs[0].legs[0].propellant_kg = -1.0
    with pytest.raises(msg_adapters.DecodeError) as exc:
        typed.from_msg(r)
    assert exc.value.path == "$.legs[0].legs[0].propellant_kg"
    tl = valid_message("timeline")
    tl.events[0].dv_km_s = [math.nan]
    with pytest.raises(msg_adapters.DecodeError) as exc:
        typed.from_msg(tl)
    assert exc.value.path == "$.events[0].dv_km_s"
    assert message_path("$.events[2].details.elements.a", tl) == "$.events[2].elements[0].a_du"


def test_a_bag_whose_definition_lacks_the_fields_reads_as_text(tmp_path):
    from deploy_planner.recording import BagReader, BagWriter
    from deploy_planner.recording.definitions import Definition

    path = tmp_path / "old.mcap"
    with BagWriter(path) as w:
        w.add_topic("/deploy/cancel", None, msg_type="deploy_planner_msgs/msg/Cancel",
                    type_definition=Definition("deploy_planner_msgs/msg/Cancel", "string other\n", ""))
        w.write_serialized("/deploy/cancel", serialize_message(valid_message("cancel")), 1)
    with BagReader(path) as reader:
        (m,) = list(reader)
    with pytest.raises(msg_adapters.DecodeError):
        msg_adapters.decode(m.text)
