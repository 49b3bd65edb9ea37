"""deploy_planner: plan the release of many satellites from one deployer vehicle.

Layers (each depends only on those above it): ``astro`` (numba kernels),
``transfers`` (leg models), ``routing``, ``optimise``, ``model`` and
``schedule`` (domain), ``nodes`` (rclpy façades), ``recording`` (MCAP).

Importing the package sets the numba kernel cache directory when ``NUMBA_CACHE_DIR``
is unset (:mod:`deploy_planner._kernel_cache`), before any kernel module imports numba.
"""
from . import _kernel_cache

_kernel_cache.configure()

__version__ = "0.1.0"
