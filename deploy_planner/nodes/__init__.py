"""rclpy nodes of deploy_planner: thin plumbing around the planning layers.

One ``Node`` subclass per module, each with its ``main()``:

    planner      /deploy/manifest + /deploy/constraints -> /deploy/plan, /deploy/status, /deploy/errors
    evaluator    /deploy/eval/request -> /deploy/eval/result (stateless batch evaluation)
    scheduler    /deploy/plan + /deploy/select -> /deploy/timeline
    recorder     every /deploy/* topic -> bags/<UTC stamp>_<manifest id>.mcap
    launch       all of them in one process (MultiThreadedExecutor)

:mod:`.remote` (no rclpy) holds the remote-evaluation adapter the planner hands
to :func:`deploy_planner.planning.plan`. Topics, QoS and parameters:
docs/operations.md. Importing this package does not import rclpy.
"""
