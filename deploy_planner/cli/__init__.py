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


def _quiet_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's final flush raises nothing."""
    import os

    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        rc = int(args._main(args) or 0)
        sys.stdout.flush()  # a closed pipe raises here, inside the handlers below
        return rc
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # the reader went away (deploy-ops bag info BAG | head): not an error
        _quiet_stdout()
        return 141
    except (ValueError, OSError) as exc:
        print(f"deploy-ops {args.verb}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
