import os

from deploy_planner.cli import main


def test_demo_prints_the_front_and_writes_the_plot(tmp_path, capsys):
    rc = main(["demo", "--out", str(tmp_path), "--samples", "4000"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "j2_drift" in out and "lambert" in out
    png = tmp_path / "j2_drift_front.png"
    assert png.exists() and png.stat().st_size > 10000
    with open(png, "rb") as fh:
        assert fh.read(8) == b"\x89PNG\r\n\x1a\n"
