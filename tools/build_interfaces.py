"""Build the deploy_planner_msgs interface package and install it into the virtual environment.

The venv is the ament prefix: the ROS wheels put their CMake configs under ``<venv>/share``,
their libraries under ``<venv>/lib`` and their Python packages under site-packages, so a
package installed with ``CMAKE_INSTALL_PREFIX=<venv>`` loads with no extra variables.

The message wheels carry one known defect: their
``share/<pkg>/cmake/export_<pkg>__rosidl_generator_pyExport.cmake`` names the wheel build
machine's Python and numpy include directories, and CMake stops on a missing directory. This
script rewrites those two entries to this interpreter's (``sysconfig`` and
``numpy.get_include()``) and stops with a message naming the file if an entry is missing that
is neither.

Usage: python tools/build_interfaces.py [--jobs N]   (run with the venv's interpreter)
"""
from __future__ import annotations

import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "deploy_planner_msgs"
BUILD = ROOT / "build" / "deploy_planner_msgs"
_INCLUDES = re.compile(r'(INTERFACE_INCLUDE_DIRECTORIES\s+")([^"]*)(")')


class BuildError(RuntimeError):
    pass


def prefix() -> Path:
    """The venv this interpreter runs in (the ament prefix)."""
    if sys.prefix == sys.base_prefix:
        raise BuildError(f"{sys.executable} is not a virtual environment's interpreter; run "
                         "this script with .venv/bin/python (make does)")
    return Path(sys.prefix)


def python_includes() -> dict:
    """Kind of include directory -> this interpreter's directory of that kind."""
    import numpy

    return {"python": sysconfig.get_paths()["include"], "numpy": numpy.get_include()}


def _kind(path: str) -> str | None:
    if "numpy" in path:
        return "numpy"
    if re.search(r"/include/python3\.\d+$", path):
        return "python"
    return None


def fix_export_files(venv: Path) -> int:
    """Rewrite the missing include directories of the wheels' python export files; how many
    files changed. BuildError if none is found or an entry cannot be placed."""
    files = sorted(glob.glob(str(venv / "share" / "*" / "cmake" / "export_*__rosidl_generator_pyExport.cmake")))
    if not files:
        raise BuildError(f"no share/*/cmake/export_*__rosidl_generator_pyExport.cmake under {venv}: "
                         "the ROS message wheels are missing or laid out differently than expected")
    ours = python_includes()
    changed = 0
    for name in files:
        text = Path(name).read_text()

        def repl(m):
            out = []
            for entry in m.group(2).split(";"):
                if not entry or os.path.isdir(entry) or "$" in entry:
                    out.append(entry)
                    continue
                kind = _kind(entry)
                if kind is None:
                    raise BuildError(f"{name}: include directory {entry!r} does not exist and is "
                                     "not a Python or numpy include directory; cannot repair it")
                out.append(ours[kind])
            return m.group(1) + ";".join(out) + m.group(3)

        new = _INCLUDES.sub(repl, text)
        if new != text:
            Path(name).write_text(new)
            changed += 1
    return changed


def run(cmd, env) -> None:
    print("+", " ".join(map(str, cmd)), flush=True)
    proc = subprocess.run(cmd, env=env)
    if proc.returncode:
        raise BuildError(f"{Path(cmd[0]).name} failed with exit code {proc.returncode} "
                         f"(build directory {BUILD})")


def build(jobs: int) -> None:
    venv = prefix()
    for tool in ("cmake", "g++"):
        if shutil.which(tool) is None:
            raise BuildError(f"{tool} is not on PATH; the interface package needs cmake and a C++ compiler")
    n = fix_export_files(venv)
    if n:
        print(f"repaired the include directories of {n} wheel export file(s)")
    env = dict(os.environ, AMENT_PREFIX_PATH=str(venv),
               PATH=f"{venv / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}")
    env.pop("CMAKE_PREFIX_PATH", None)
    BUILD.mkdir(parents=True, exist_ok=True)
    run(["cmake", "-S", str(PACKAGE), "-B", str(BUILD), "-DCMAKE_BUILD_TYPE=Release",
         f"-DCMAKE_PREFIX_PATH={venv}", f"-DCMAKE_INSTALL_PREFIX={venv}",
         f"-DPython3_EXECUTABLE={sys.executable}", "-DBUILD_TESTING=OFF", "--no-warn-unused-cli"], env)
    run(["cmake", "--build", str(BUILD), "--parallel", str(jobs)], env)
    run(["cmake", "--install", str(BUILD)], env)
    check = subprocess.run([sys.executable, "-c", "from deploy_planner_msgs.msg import PlanSet; PlanSet()"],
                           env=env, capture_output=True, text=True)
    if check.returncode:
        raise BuildError("deploy_planner_msgs was installed but does not import:\n" + check.stderr[-2000:])
    print(f"deploy_planner_msgs installed into {venv}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    args = ap.parse_args(argv)
    try:
        build(args.jobs)
    except BuildError as exc:
        print(f"build_interfaces: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
