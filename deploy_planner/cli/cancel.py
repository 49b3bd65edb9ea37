"""Abort a planning run, running or queued, or all of them.

``deploy-ops cancel RUN_ID | --all [--timeout S]`` publishes a cancel@1 (with a request id
of its own) on /deploy/cancel once the planner reads it and this console's readers of
/deploy/status and /deploy/errors are matched with the planner's writers, and requires the
planner's acknowledgement. The planner answers at once: ``aborted`` for each queued run it
removed, ``cancelling`` for the running run, which then stops at its next generation (or at
once while it waits for evaluators) and ends ``aborted``. The command waits for the
``aborted`` status of every run concerned, prints them and exits 0; it exits 1 with the
planner's reason when there is no such run (rejected on /deploy/errors), when a run finished
before the cancel took effect, or when no answer came within the timeout.

Like ``select``, it first waits for a recorder that the supervisor or the graph shows to
match its writer (up to 30 s, ``$DEPLOY_OPS_WAIT_RECORDER_S``, not counted in ``--timeout``).
"""
import json
import sys
import time

HELP = "abort a running or queued planning run (or --all)"
TERMINAL = ("finished", "aborted")


def add_arguments(parser):
    parser.add_argument("run_id", nargs="?", help="the run to abort (as publish and watch print it)")
    parser.add_argument("--all", action="store_true", help="the running run and every queued one")
    parser.add_argument("--timeout", type=float, default=30.0,
                        help="seconds for the whole exchange, including the running run's stop")


class Answer:
    """What the planner answered to cancel ``request_id`` (of ``run_id``, ``*``: all)."""

    def __init__(self, request_id: str, run_id: str):
        self.request_id, self.run_id = request_id, run_id
        self.states = {}  # run id -> latest state seen in an answer
        self.error = None
        self.last = None  # monotonic time of the latest answer

    def take(self, statuses, errors) -> None:
        for text in errors:
            e = json.loads(text)
            if e.get("request_id") == self.request_id:
                self.error = e
        for text in statuses:
            st = json.loads(text)
            mine = st.get("request_id") == self.request_id
            if mine or (self.run_id != "*" and st["run_id"] == self.run_id and st["state"] in TERMINAL):
                if self.states.get(st["run_id"]) not in TERMINAL:
                    self.states[st["run_id"]] = st["state"]
                    self.last = time.monotonic()
        statuses.clear()
        errors.clear()

    def done(self, quiet_s: float) -> bool:
        """Rejected, or every run answered ended; for ``*`` the planner's immediate answers
        (one callback) are complete once ``quiet_s`` passed without another."""
        if self.error is not None:
            return True
        if not self.states or any(s not in TERMINAL for s in self.states.values()):
            return False
        return self.run_id != "*" or time.monotonic() - self.last >= quiet_s


def main(args) -> int:
    import msg_adapters
    from msg_adapters import topics as T

    from ._control import ask, new_request_id
    from ._ros import session

    if bool(args.run_id) == bool(args.all):
        raise ValueError("give a run id or --all (not both)")
    rid = new_request_id("cancel")
    target = "*" if args.all else args.run_id
    text = msg_adapters.encode(msg_adapters.Cancel(run_id=target, request_id=rid))  # checks the id
    msg_adapters.decode_cancel(text)
    deadline = time.monotonic() + args.timeout
    ans = Answer(rid, target)
    with session("deploy_ops_cancel") as s:
        statuses, errors = [], []
        answers = [(s.subscribe(T.STATUS, statuses.append), T.STATUS),
                   (s.subscribe(T.ERRORS, errors.append), T.ERRORS)]
        problem = ask(s, T.CANCEL, text, answers, deadline)
        if problem is not None:
            print(f"deploy-ops cancel: the request did not reach the planner: {problem}", file=sys.stderr)
            return 1
        statuses.clear()  # what came before the request is no answer to it
        s.spin_until(lambda: ans.take(statuses, errors) or ans.done(quiet_s=0.5),
                     max(0.0, deadline + s.recorder_wait_s - time.monotonic()))
        ans.take(statuses, errors)
    if ans.error is not None:
        print(f"deploy-ops cancel: rejected by {ans.error.get('node') or 'the planner'}: "
              f"{ans.error['path']}: {ans.error['reason']}", file=sys.stderr)
        return 1
    for run_id, state in sorted(ans.states.items()):
        if state == "aborted":
            print(f"run {run_id}: aborted")
        elif state == "finished":
            print(f"deploy-ops cancel: run {run_id} finished before the cancel took effect", file=sys.stderr)
        else:
            print(f"deploy-ops cancel: run {run_id} still {state} after {args.timeout:g} s", file=sys.stderr)
    if not ans.states:
        print(f"deploy-ops cancel: the planner acknowledged cancel {rid} but did not answer within "
              f"{args.timeout:g} s", file=sys.stderr)
        return 1
    return 0 if all(st == "aborted" for st in ans.states.values()) else 1
