"""Analytical 3D shape-based low-thrust transfers (seed 002; docs/shape_based.md).

Public surface:

- :func:`single_arc`, :func:`arc_profile`: one arc between two states, TOF free
  (chi7) or with a given chi8 coefficient;
- :func:`tof_imposed_arc`: one arc with imposed time of flight (Newton on a_s);
- :func:`multi_rev`: multi-revolution transfer through intermediate orbits that
  saturate the available thrust, thrusting in sunlight only.
"""
from .single_arc import arc_profile, single_arc
from .multi_rev import multi_rev, transfer_profile
from .tof_imposed import tof_imposed_arc

__all__ = ["single_arc", "arc_profile", "tof_imposed_arc", "multi_rev", "transfer_profile"]
