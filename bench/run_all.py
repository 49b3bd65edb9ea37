"""``make bench``: every benchmark, each in its own process (a crash or a leaked
extension in one does not take the others down), in a fixed order.

Each benchmark prints its figures beside the baseline it measured in the same
run, and the goal it is checked against. Exit status is non-zero only if a
benchmark crashed; an unmet goal is reported, not fatal.
"""
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
BENCHES = ["bench_lambert.py", "bench_shape_based.py", "bench_routing.py", "bench_wire.py", "bench_nodes.py",
           # the default against the Table 4.17 hybrid (5 s budget), then bench_scaling.py
           # --no-scaling (48- and 96-satellite wall times, peak memory): a few minutes
           "bench_quality.py"]


def main() -> int:
    env = dict(os.environ)
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    env["PYTHONPATH"] = os.pathsep.join([os.path.dirname(HERE), env.get("PYTHONPATH", "")])
    failed = []
    for name in BENCHES:
        path = os.path.join(HERE, name)
        if not os.path.exists(path):
            continue
        print(f"== {name}", flush=True)
        t0 = time.perf_counter()
        rc = subprocess.call([sys.executable, path], env=env)
        print(f"-- {name}: exit {rc}, {time.perf_counter() - t0:.1f} s wall", flush=True)
        if rc != 0:
            failed.append(name)
    if failed:
        print("benchmarks that crashed: " + ", ".join(failed))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
