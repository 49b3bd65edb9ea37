"""Fast DDS settings of every deploy_planner process (no rclpy import: call before rclpy.init).

Two profiles in ``deploy_planner/data/`` (docs/operations.md, "DDS timing", "Network exposure"):

- :data:`LOOPBACK_PROFILE` on one machine (``ROS_AUTOMATIC_DISCOVERY_RANGE`` LOCALHOST, unset or
  OFF, and no ``ROS_STATIC_PEERS``): every socket on 127.0.0.1 (UDPv4 allowlist, shared memory,
  no builtin transports), unicast discovery to 127.0.0.1, 20 ms writer heartbeats. In LOCALHOST
  mode rmw_fastrtps appends an unrestricted UDPv4 transport of its own (sockets on 0.0.0.0 and on
  every interface), so :func:`use_dds_profile` sets ``ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT``
  (rmw then leaves transports and discovery to the profile, which holds what LOCALHOST sets) and
  remembers LOCALHOST in ``DEPLOY_PLANNER_DISCOVERY_RANGE``, so that child processes, which
  inherit both variables and the profile file, choose the same.
- :data:`TIMING_PROFILE` on several machines (SUBNET, SYSTEM_DEFAULT, or static peers): the
  heartbeat period only; transports and discovery are rmw_fastrtps's.

A profile file the user chose (``FASTDDS_DEFAULT_PROFILES_FILE`` or
``FASTRTPS_DEFAULT_PROFILES_FILE`` naming another file) is left alone, with the user's range.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import MutableMapping, Optional

_DATA = Path(__file__).resolve().parent.parent / "data"
#: One machine: loopback sockets only, 20 ms heartbeats.
LOOPBACK_PROFILE = _DATA / "fastdds_profiles_loopback.xml"
#: Several machines: writer heartbeat period 20 ms instead of Fast DDS's 3 s, nothing else.
TIMING_PROFILE = _DATA / "fastdds_profiles.xml"

RANGE = "ROS_AUTOMATIC_DISCOVERY_RANGE"
#: The range the user asked for where use_dds_profile replaced LOCALHOST by SYSTEM_DEFAULT.
REQUESTED_RANGE = "DEPLOY_PLANNER_DISCOVERY_RANGE"
_VARIABLES = ("FASTDDS_DEFAULT_PROFILES_FILE", "FASTRTPS_DEFAULT_PROFILES_FILE")
_ONE_MACHINE = ("LOCALHOST", "OFF")


def _ours(path: Optional[str]) -> Optional[Path]:
    """The package profile ``path`` names, or None (unset or another file)."""
    if not path:
        return None
    resolved = Path(path).resolve()
    return next((p for p in (LOOPBACK_PROFILE, TIMING_PROFILE) if p == resolved), None)


def _chosen_profile(environ: MutableMapping[str, str]) -> Optional[str]:
    """The Fast DDS profile file the environment names, if any."""
    return next((environ[v] for v in _VARIABLES if environ.get(v)), None)


def discovery_range(environ: MutableMapping[str, str] = os.environ) -> str:
    """The discovery range the user asked for: ``ROS_AUTOMATIC_DISCOVERY_RANGE`` upper-cased,
    LOCALHOST when unset, and LOCALHOST again where use_dds_profile (here or in a parent
    process) replaced it by SYSTEM_DEFAULT."""
    value = (environ.get(RANGE) or "LOCALHOST").strip().upper()
    chosen = _chosen_profile(environ)
    if value == "SYSTEM_DEFAULT" and environ.get(REQUESTED_RANGE) and _ours(chosen) == LOOPBACK_PROFILE:
        return environ[REQUESTED_RANGE]
    return value


def loopback_only(environ: MutableMapping[str, str] = os.environ) -> bool:
    """True for a deployment on one machine: range LOCALHOST (or unset) or OFF, no static peers."""
    return discovery_range(environ) in _ONE_MACHINE and not environ.get("ROS_STATIC_PEERS", "").strip()


def use_dds_profile(environ: MutableMapping[str, str] = os.environ) -> Optional[Path]:
    """Point Fast DDS at the package profile of this deployment (module docstring) and return it;
    None, with nothing changed, when the user has chosen a profile file of their own."""
    chosen = _chosen_profile(environ)
    if chosen and _ours(chosen) is None:
        return None
    if loopback_only(environ):
        requested = discovery_range(environ)
        environ["FASTDDS_DEFAULT_PROFILES_FILE"] = str(LOOPBACK_PROFILE)
        if requested == "LOCALHOST":
            environ[REQUESTED_RANGE] = requested
            environ[RANGE] = "SYSTEM_DEFAULT"
        return LOOPBACK_PROFILE
    environ.pop(REQUESTED_RANGE, None)
    environ["FASTDDS_DEFAULT_PROFILES_FILE"] = str(TIMING_PROFILE)
    return TIMING_PROFILE


# --- free DDS domains on this machine (tests, benchmarks) ---------------------------------------

#: RTPS well-known ports (RTPS 2.2 §9.6.1.1, Fast DDS's defaults): domain d uses UDP ports
#: PORT_BASE + DOMAIN_GAIN * d + [0, DOMAIN_GAIN) (discovery multicast, then two unicast ports per
#: participant on the machine).
PORT_BASE, DOMAIN_GAIN = 7400, 250
#: Candidates of free_domains: 1..100 without 42 (deploy-ops demo's default); 0 is every ROS tool's.
CANDIDATE_DOMAINS = tuple(d for d in range(1, 101) if d != 42)


def domain_ports(domain: int) -> range:
    """The UDP ports of ``domain``'s participants on one machine."""
    start = PORT_BASE + DOMAIN_GAIN * int(domain)
    return range(start, start + DOMAIN_GAIN)


def bound_udp_ports(net: str = "/proc/net") -> set:
    """Local ports of every UDP socket (IPv4 and IPv6) of this network namespace, any process."""
    ports = set()
    for name in ("udp", "udp6"):
        try:
            with open(os.path.join(net, name)) as fh:
                lines = fh.read().splitlines()[1:]
        except OSError:
            continue
        ports.update(int(line.split()[1].rsplit(":", 1)[1], 16) for line in lines if line.strip())
    return ports


def domain_in_use(domain: int, bound: Optional[set] = None) -> bool:
    """True when a socket on this machine is bound to one of ``domain``'s ports (a participant,
    or a reservation of :func:`free_domains`)."""
    bound = bound_udp_ports() if bound is None else bound
    return not bound.isdisjoint(domain_ports(domain))


class DomainLease:
    """Domains reserved by :func:`free_domains`: one bound socket on the last port of each (a
    participant id no node set reaches), so that every other picker sees them in use; the
    reservation ends with :meth:`release` or with the process."""

    def __init__(self, ids, sockets):
        self.ids, self._sockets = list(ids), list(sockets)

    def release(self) -> None:
        for s in self._sockets:
            s.close()
        self._sockets = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()


def free_domains(n: int = 1, start: int = 0, candidates=CANDIDATE_DOMAINS) -> DomainLease:
    """Reserve ``n`` domains no socket on this machine uses, trying ``candidates`` from index
    ``start`` (wrapping); raises RuntimeError when fewer are free."""
    import socket

    ids, held = [], []
    order = [candidates[(start + k) % len(candidates)] for k in range(len(candidates))]
    bound = bound_udp_ports()  # once: the bind below still catches a picker that raced us
    for domain in order:
        if len(ids) == n:
            break
        if domain_in_use(domain, bound):
            continue
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            s.bind(("127.0.0.1", domain_ports(domain)[-1]))
        except OSError:  # reserved by another picker just now
            s.close()
            continue
        ids.append(domain)
        held.append(s)
    if len(ids) < n:
        for s in held:
            s.close()
        raise RuntimeError(f"only {len(ids)} of {n} DDS domains free on this machine "
                           f"(candidates {candidates[0]}..{candidates[-1]})")
    return DomainLease(ids, held)
