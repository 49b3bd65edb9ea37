"""Publish a manifest (and constraints) to a running node set.

``deploy-ops publish MANIFEST.yaml [CONSTRAINTS.yaml]``: a scenario file (a
``manifest`` and a ``constraints`` document) gives both. The documents are
validated here first (same checks as the planner), then the constraints are
published and acknowledged before the manifest, both on their latched topics.
The command waits up to ``--wait`` s for the planner to subscribe.

The planner binds a manifest to the constraints received before it, so constraints
apply to the manifests that follow them; to re-plan a manifest with new constraints,
publish both again (``deploy-ops publish SCENARIO NEW_CONSTRAINTS``).

Then it waits (``--wait`` s) for the planner's announcement of the run: the first
status (``queued``) of a run id that starts with the manifest's id and the digests of
the texts published (``nodes._common.make_run_id``), and prints the run id, which
``deploy-ops watch --run RUN_ID`` follows and ``deploy-ops cancel RUN_ID`` aborts.
Exit 1 if the planner rejects the manifest or announces no run.

Before publishing, when the node set has a recorder (``deploy-ops up`` reports one, or the
graph shows it), the command waits up to 30 s (``$DEPLOY_OPS_WAIT_RECORDER_S``; 0: not at all)
until the recorder has matched its writers, saying on stderr what it waits for: documents
published while the recorder is being restarted would be in no bag
(deploy_planner.cli._wait_recorder).
"""
import json
import sys
from pathlib import Path

HELP = "publish a manifest (and constraints) to the planner"


def add_arguments(parser):
    parser.add_argument("manifest", help="manifest@1 YAML, or a scenario YAML with both documents")
    parser.add_argument("constraints", nargs="?", help="constraints@1 YAML")
    parser.add_argument("--wait", type=float, default=10.0, help="seconds to wait for the planner")
    parser.add_argument("--readers", type=int, default=1,
                        help="wait for this many readers of /deploy/manifest (default 1)")


def load_documents(manifest_path, constraints_path=None):
    """(manifest JSON text, constraints JSON text or None), validated by msg_adapters: the
    texts of their typed messages (msg_adapters.typed.document_text), which the planner's run
    ids digest."""
    import msg_adapters
    from msg_adapters import typed

    tree = msg_adapters.parse_yaml(Path(manifest_path).read_text(encoding="utf-8"))
    ctree = None
    if isinstance(tree, dict) and "manifest" in tree and "schema" not in tree:
        ctree = tree.get("constraints")
        tree = tree["manifest"]
    if constraints_path:
        ctree = msg_adapters.parse_yaml(Path(constraints_path).read_text(encoding="utf-8"))
    def wire(doc, name):
        return typed.document_text(typed.to_msg(msg_adapters.decode_tree(doc, name)))

    return wire(tree, "manifest"), None if ctree is None else wire(ctree, "constraints")


def announced(prefix: str, before, statuses):
    """The first status document of a run id starting with ``prefix`` not in ``before``."""
    for text in statuses:
        st = json.loads(text)
        if st["run_id"].startswith(prefix) and st["run_id"] not in before:
            return st
    return None


def rejected(manifest: str, errors):
    """The error report of the planner on this manifest text, if any."""
    for text in errors:
        e = json.loads(text)
        if e["topic"] == "/deploy/manifest" and e["raw"] and manifest.startswith(e["raw"]):
            return e
    return None


def main(args) -> int:
    import time

    import msg_adapters
    from msg_adapters import topics as T

    from ..nodes._common import run_id_prefix
    from ._control import reader_matched, wait_for
    from ._ros import session

    try:
        manifest, constraints = load_documents(args.manifest, args.constraints)
    except msg_adapters.DecodeError as exc:
        print(f"deploy-ops publish: rejected: {exc.path}: {exc.reason}", file=sys.stderr)
        return 2
    with session("deploy_ops_publish") as s:
        statuses, errors = [], []
        status_sub = s.subscribe(T.STATUS, statuses.append)
        s.subscribe(T.ERRORS, errors.append)
        if not s.wait_for_node_set(T.MANIFEST, args.wait, args.readers):
            print(f"deploy-ops publish: no subscriber on {T.MANIFEST.name} after {args.wait:g} s",
                  file=sys.stderr)
            return 1
        if constraints is not None and not s.wait_for_matched(T.CONSTRAINTS, args.wait):
            print(f"deploy-ops publish: the readers of {T.CONSTRAINTS.name} did not all match "
                  f"within {args.wait:g} s", file=sys.stderr)
            return 1
        if not s.spin_until(lambda: reader_matched(s, status_sub, T.STATUS), args.wait):
            print(f"deploy-ops publish: no planner status writer matched this console within "
                  f"{args.wait:g} s", file=sys.stderr)
            return 1
        s.wait_recorder([T.MANIFEST] + ([T.CONSTRAINTS] if constraints is not None else []))
        before = {json.loads(t)["run_id"] for t in statuses}
        if constraints is not None:
            s.publish(T.CONSTRAINTS, constraints)
        s.publish(T.MANIFEST, manifest)
        s.linger([T.MANIFEST] + ([T.CONSTRAINTS] if constraints is not None else []), timeout_s=args.wait)
        mid = msg_adapters.decode_manifest(manifest).id
        prefix = run_id_prefix(mid, manifest, constraints) + ("." if constraints is not None else "")
        got = wait_for(s, lambda: announced(prefix, before, statuses) or rejected(manifest, errors),
                       time.monotonic() + args.wait)
    head = f"published manifest {mid!r}" + (" with constraints" if constraints else "")
    if got is None:
        print(f"{head}; deploy-ops publish: the planner announced no run of it within {args.wait:g} s",
              file=sys.stderr)
        return 1
    if got["schema"].startswith("error"):
        print(f"{head}; deploy-ops publish: rejected by {got.get('node') or 'the planner'}: "
              f"{got['path']}: {got['reason']}", file=sys.stderr)
        return 1
    print(f"{head}: run {got['run_id']} {got['state']}")
    print(f"follow it: deploy-ops watch --run {got['run_id']}")
    return 0
