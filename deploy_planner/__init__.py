"""deploy_planner: plan the release of many satellites from one deployer vehicle.

Layers (each depends only on those above it): ``astro`` (numba kernels),
``transfers`` (leg models), ``routing``, ``optimise``, ``model`` and
``schedule`` (domain), ``nodes`` (rclpy façades), ``recording`` (MCAP).
"""

__version__ = "0.1.0"
