"""Compile the route kernels into the kernel cache (or load them if they are there).

``deploy-ops compile`` plans a tiny route of each leg family, as a node does at start
(deploy_planner.warm); ``make`` runs it at install time, so that the first ``make demo``
finds the kernels compiled. It prints the cache directory and the seconds spent. Several
processes started on an empty cache compile once: the first holds a lock in the cache
directory and the others wait for it.
"""
import os
import time

HELP = "compile (or load) the numba kernels into the kernel cache"


def add_arguments(parser):
    pass


def main(args) -> int:
    from ..warm import compile_kernels

    t0 = time.perf_counter()
    seconds = compile_kernels(lambda text: print(text, flush=True))
    print(f"kernels ready in {os.environ['NUMBA_CACHE_DIR']} ({seconds:.1f} s; "
          f"{time.perf_counter() - t0:.1f} s with imports)")
    return 0
