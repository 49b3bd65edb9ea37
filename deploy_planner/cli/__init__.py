"""``deploy-ops``: the operations console. One subcommand per module, each with
``add_arguments(parser)`` and ``main(args) -> int`` (the ros2cli verb layout)."""
import argparse
import sys

from . import bag, compile as compile_, demo, plan, transfer
from . import cancel, publish, replan, replay, select, up, watch  # ROS verbs import rclpy lazily

VERBS = {"transfer": transfer, "demo": demo, "plan": plan, "compile": compile_, "bag": bag}
VERBS.update({"up": up, "publish": publish, "watch": watch, "select": select, "cancel": cancel,
              "replay": replay, "replan": replan})


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="deploy-ops", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="verb", metavar="VERB")
    sub.required = True
    for name, module in VERBS.items():
        p = sub.add_parser(name, help=module.HELP, description=module.__doc__)
        module.add_arguments(p)
        p.set_defaults(_main=module.main)
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args._main(args) or 0)
    except KeyboardInterrupt:
        return 130
    except (ValueError, OSError) as exc:
        print(f"deploy-ops {args.verb}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
