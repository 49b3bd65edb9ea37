"""manifest@1: the epoch rule (date, time to the second, UTC offset; start epochs from 1900 to
before 2200), which also applies to the epochs of plans and timelines."""
import json

import pytest

import msg_adapters as ma
from deploy_planner.astro.epochs import iso_to_jd

from .samples import sample

FORMAT = "must be a date, a time and a UTC offset"


def _manifest(epoch):
    doc = sample("manifest")
    doc["start_epoch"] = epoch
    return json.dumps(doc)


@pytest.mark.parametrize("epoch, utc", [
    ("2026-01-01T00:00:00Z", "2026-01-01T00:00:00Z"),
    ("2026-01-01T02:00:00+02:00", "2026-01-01T00:00:00Z"),
    ("2025-12-31T19:00:00-05:00", "2026-01-01T00:00:00Z"),
    ("2026-01-01T00:00:00.5Z", "2026-01-01T00:00:00.5Z"),
    ("2026-01-01T00:00:00.123456789Z", "2026-01-01T00:00:00.123456Z"),
    ("1900-01-01T00:00:00Z", "1900-01-01T00:00:00Z"),
    ("2199-12-31T23:59:59.999Z", "2199-12-31T23:59:59.999Z"),
])
def test_accepted_epochs(epoch, utc):
    m = ma.decode_manifest(_manifest(epoch))
    assert m.start_epoch == epoch  # kept as written; the offset counts when it is read
    assert m.start_jd == pytest.approx(iso_to_jd(utc), abs=1e-9)


@pytest.mark.parametrize("epoch", [
    "2026-01-01",                # a date alone
    "2026-01-01T00:00:00",       # no UTC offset: the reader would have to guess the zone
    "2026-01-01T00:00Z",         # no seconds
    "2026-01-01 00:00:00Z",      # a space for T
    "2026-01-01t00:00:00z",      # lower case
    "2026-01-01T00:00:00+0200",  # offset without the colon
    "2026-01-01T00:00:00+02",    # offset without minutes
    "2026-W01-1T00:00:00Z",      # week date
    "2026-001T00:00:00Z",        # ordinal date
    " 2026-01-01T00:00:00Z",     # blanks
    "2026-01-01T00:00:00Z ",
    "20260101T000000Z",          # basic format
    "2026-01-01T00:00:00.1234567890Z",  # 10 digits of fraction
    "next tuesday",
])
def test_rejected_epoch_forms(epoch):
    with pytest.raises(ma.DecodeError) as err:
        ma.decode_manifest(_manifest(epoch))
    assert err.value.path == "$.start_epoch" and err.value.reason.startswith(FORMAT), err.value.reason


@pytest.mark.parametrize("epoch", ["2026-13-01T00:00:00Z", "2026-02-30T00:00:00Z", "2026-01-01T24:00:00Z",
                                   "2026-01-01T23:59:60Z", "2026-01-01T00:00:00+24:00"])
def test_rejected_epoch_values(epoch):
    with pytest.raises(ma.DecodeError) as err:
        ma.decode_manifest(_manifest(epoch))
    assert err.value.path == "$.start_epoch" and "is not a valid date and time" in err.value.reason


@pytest.mark.parametrize("epoch", ["9999-12-31T00:00:00Z", "2200-01-01T00:00:00Z", "1899-12-31T23:59:59Z",
                                   "0001-01-01T00:00:00Z", "2200-01-01T03:00:00+02:00"])
def test_start_epoch_range(epoch):
    """Issue 13: 9999-12-31 came back as '$: planning failed: date value out of range'."""
    with pytest.raises(ma.DecodeError) as err:
        ma.decode_manifest(_manifest(epoch))
    assert err.value.path == "$.start_epoch"
    assert err.value.reason == (f"must be from 1900-01-01T00:00:00Z to before 2200-01-01T00:00:00Z, "
                                f"got {epoch!r}")


def test_the_offset_counts_for_the_range():
    ma.decode_manifest(_manifest("2199-12-31T23:00:00-00:30"))  # 23:30 UTC: inside
    with pytest.raises(ma.DecodeError):
        ma.decode_manifest(_manifest("2199-12-31T23:40:00-00:30"))  # 00:10 UTC of 2200


def test_plan_and_timeline_epochs_follow_the_rule():
    doc = sample("plan")
    doc["plans"][0]["releases"][0]["epoch"] = "2026-01-31T00:00:00"
    with pytest.raises(ma.DecodeError) as err:
        ma.decode(json.dumps(doc))
    assert err.value.path == "$.plans[0].releases[0].epoch" and err.value.reason.startswith(FORMAT)
    doc = sample("timeline")
    doc["events"][0]["start"] = "2026-01-01"
    with pytest.raises(ma.DecodeError) as err:
        ma.decode(json.dumps(doc))
    assert err.value.path == "$.events[0].start" and err.value.reason.startswith(FORMAT)


def test_yaml_epochs(tmp_path):
    path = tmp_path / "m.yaml"
    text = ma.dump_yaml(ma.decode_manifest(_manifest("2026-01-01T00:00:00Z")))
    path.write_text(text.replace("start_epoch: '2026-01-01T00:00:00Z'", "start_epoch: 2026-01-01"))
    with pytest.raises(ma.DecodeError) as err:
        ma.load_manifest_yaml(path)
    assert err.value.path == "$.start_epoch" and err.value.reason.startswith(FORMAT)
