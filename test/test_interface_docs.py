"""docs/interfaces.md is generated from the .msg files and up to date; the installed package is
the one in the repository (make rebuilds it when a .msg changes)."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_interfaces_page_matches_the_msg_files():
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "msg_docs.py"), "--check"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


def test_the_installed_definitions_are_the_repository_s():
    from deploy_planner.recording.definitions import _file

    for msg in sorted((ROOT / "deploy_planner_msgs" / "msg").glob("*.msg")):
        installed = _file("deploy_planner_msgs", msg.stem, ".msg")
        assert installed.read_text() == msg.read_text(), f"{msg.name}: run make (the package is stale)"
