"""Transfer (leg) models. Public surface:

- :class:`LegBatch` and the status codes in :mod:`.leg`
- impulsive strategies as LegBatch: :func:`phasing`, :func:`lambert`, :func:`j2_drift`
- kernels for hot paths: :mod:`.phasing`, :mod:`.lambert_leg`, :mod:`.j2_drift`
- low thrust: :mod:`.shape_based`, :mod:`.analytical`
"""
from .impulsive import j2_drift, lambert, phasing
from .leg import STATUS_NAMES, LegBatch

__all__ = ["LegBatch", "STATUS_NAMES", "j2_drift", "lambert", "phasing"]
