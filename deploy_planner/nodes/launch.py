"""The whole node set in one process: planner, N evaluators, scheduler, recorder,
spun by one MultiThreadedExecutor.

``python -m deploy_planner.nodes.launch [--evaluators N] [--bag-dir DIR] [--no-recorder]
[--ros-args ...]`` (console script ``deploy-node-set``). Evaluators in the same
process share its GIL, so they add no speed; use ``deploy-ops up`` (one process
per node) for that.
"""
from __future__ import annotations

import argparse
import sys

import rclpy
from rclpy.executors import MultiThreadedExecutor
from rclpy.parameter import Parameter

from ._common import init_ros, spin_and_close
from .evaluator import EvaluatorNode
from .planner import PlannerNode
from .recorder import RecorderNode
from .scheduler import SchedulerNode


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="deploy-node-set", description=__doc__.splitlines()[0])
    p.add_argument("--evaluators", type=int, default=1, help="evaluator nodes (default 1; 0: in-process)")
    p.add_argument("--bag-dir", default="bags", help="recorder bag directory (default bags)")
    p.add_argument("--no-recorder", action="store_true", help="do not record")
    return p


def main(argv=None) -> int:
    argv = sys.argv if argv is None else argv
    ros_args = rclpy.utilities.remove_ros_args(argv)
    args = build_parser().parse_args(ros_args[1:])
    stop = init_ros(argv)

    def make_nodes():
        yield PlannerNode()
        for k in range(args.evaluators):
            yield EvaluatorNode(f"evaluator_{k + 1}")
        yield SchedulerNode()
        if not args.no_recorder:
            yield RecorderNode(parameter_overrides=[Parameter("bag_dir", value=args.bag_dir)])
    n_nodes = args.evaluators + 2 + (0 if args.no_recorder else 1)
    return spin_and_close(make_nodes, lambda: MultiThreadedExecutor(num_threads=max(4, n_nodes + 1)), stop)


if __name__ == "__main__":
    raise SystemExit(main())
