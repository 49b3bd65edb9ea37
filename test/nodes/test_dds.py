"""deploy_planner.nodes.dds: which Fast DDS profile a process gets, and the free-domain picker."""
import os
import socket
import xml.etree.ElementTree as ET

import pytest

from deploy_planner.nodes import dds

NS = {"f": "http://www.eprosima.com"}


def _chosen(environ):
    got = dds.use_dds_profile(environ)
    return got, environ.get("FASTDDS_DEFAULT_PROFILES_FILE"), environ.get(dds.RANGE)


@pytest.mark.parametrize("given", [{"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"},
                                   {"ROS_AUTOMATIC_DISCOVERY_RANGE": "localhost"}, {}])
def test_localhost_or_unset_gets_the_loopback_profile_and_system_default(given):
    env = dict(given)
    assert _chosen(env) == (dds.LOOPBACK_PROFILE, str(dds.LOOPBACK_PROFILE), "SYSTEM_DEFAULT")
    assert env[dds.REQUESTED_RANGE] == "LOCALHOST"


def test_a_child_inheriting_the_settings_chooses_the_same():
    parent = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    dds.use_dds_profile(parent)
    child = dict(parent)
    assert _chosen(child) == (dds.LOOPBACK_PROFILE, str(dds.LOOPBACK_PROFILE), "SYSTEM_DEFAULT")
    again = dict(child, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")  # a launcher setting it again
    assert _chosen(again)[0] == dds.LOOPBACK_PROFILE and again[dds.RANGE] == "SYSTEM_DEFAULT"


def test_a_child_asking_for_subnet_gets_the_timing_profile():
    parent = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    dds.use_dds_profile(parent)
    child = dict(parent, ROS_AUTOMATIC_DISCOVERY_RANGE="SUBNET")
    assert _chosen(child) == (dds.TIMING_PROFILE, str(dds.TIMING_PROFILE), "SUBNET")
    assert dds.REQUESTED_RANGE not in child


def test_off_keeps_its_range_with_the_loopback_profile():
    env = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "OFF"}
    assert _chosen(env) == (dds.LOOPBACK_PROFILE, str(dds.LOOPBACK_PROFILE), "OFF")


@pytest.mark.parametrize("given", [{"ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET"},
                                   {"ROS_AUTOMATIC_DISCOVERY_RANGE": "SYSTEM_DEFAULT"},
                                   {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
                                    "ROS_STATIC_PEERS": "10.0.0.2;10.0.0.3"}])
def test_several_machines_get_the_timing_profile_and_their_range(given):
    env = dict(given)
    assert _chosen(env) == (dds.TIMING_PROFILE, str(dds.TIMING_PROFILE), given["ROS_AUTOMATIC_DISCOVERY_RANGE"])


@pytest.mark.parametrize("variable", ["FASTDDS_DEFAULT_PROFILES_FILE", "FASTRTPS_DEFAULT_PROFILES_FILE"])
def test_a_profile_of_the_users_own_is_left_alone(variable, tmp_path):
    env = {variable: str(tmp_path / "mine.xml"), "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    before = dict(env)
    assert dds.use_dds_profile(env) is None
    assert env == before


def test_profiles_keep_the_heartbeat_and_the_loopback_one_allows_only_127_0_0_1():
    for path in (dds.LOOPBACK_PROFILE, dds.TIMING_PROFILE):
        root = ET.parse(path).getroot()
        hb = root.find("f:profiles/f:data_writer/f:times/f:heartbeat_period", NS)
        assert (hb.findtext("f:sec", namespaces=NS), hb.findtext("f:nanosec", namespaces=NS)) == ("0", "20000000")
    root = ET.parse(dds.LOOPBACK_PROFILE).getroot()
    rtps = root.find("f:profiles/f:participant/f:rtps", NS)
    assert rtps.findtext("f:useBuiltinTransports", namespaces=NS) == "false"
    used = [t.text for t in rtps.findall("f:userTransports/f:transport_id", NS)]
    kinds = {d.findtext("f:transport_id", namespaces=NS): d for d in
             root.findall("f:profiles/f:transport_descriptors/f:transport_descriptor", NS)}
    assert sorted(kinds[t].findtext("f:type", namespaces=NS) for t in used) == ["SHM", "UDPv4"]
    udp = next(kinds[t] for t in used if kinds[t].findtext("f:type", namespaces=NS) == "UDPv4")
    assert [a.text for a in udp.findall("f:interfaceWhiteList/f:address", NS)] == ["127.0.0.1"]
    assert ET.parse(dds.TIMING_PROFILE).getroot().find("f:profiles/f:participant", NS) is None


def test_domain_ports_follow_the_rtps_formula():
    assert dds.domain_ports(0)[0] == 7400 and dds.domain_ports(1)[0] == 7650
    assert dds.domain_ports(42)[10] == 7400 + 250 * 42 + 10  # participant 0's discovery port
    assert len(dds.domain_ports(3)) == 250


def test_free_domains_skips_a_domain_whose_port_is_bound():
    candidates = dds.CANDIDATE_DOMAINS
    with dds.free_domains(1) as first:
        target = first.ids[0]
    start = candidates.index(target)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", dds.domain_ports(target)[10]))  # what a participant binds first
        assert dds.domain_in_use(target)
        with dds.free_domains(1, start=start) as lease:
            assert lease.ids[0] != target
    with dds.free_domains(1, start=start) as lease:  # released: free again
        assert lease.ids == [target]


def test_reserved_domains_are_in_use_for_other_pickers_until_released():
    with dds.free_domains(3) as lease:
        assert len(set(lease.ids)) == 3 and all(dds.domain_in_use(d) for d in lease.ids)
        with dds.free_domains(2, start=dds.CANDIDATE_DOMAINS.index(lease.ids[0])) as other:
            assert not set(other.ids) & set(lease.ids)
    assert not any(dds.domain_in_use(d) for d in lease.ids + other.ids)


def test_free_domains_fails_when_too_few_are_free():
    with dds.free_domains(1) as lease:
        with pytest.raises(RuntimeError, match="only 0 of 1"):
            dds.free_domains(1, candidates=tuple(lease.ids))


def test_the_domain_fixture_reserves_a_free_domain(domain_id):
    if os.environ.get("ROS_DOMAIN_ID", "").strip():
        assert domain_id == int(os.environ["ROS_DOMAIN_ID"])
        return
    assert domain_id in dds.CANDIDATE_DOMAINS and dds.domain_in_use(domain_id)  # our reservation
