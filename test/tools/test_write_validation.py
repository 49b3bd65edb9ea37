"""The generator of docs/validation.md runs and fills every table from the models."""
import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_quick_run_writes_every_section(tmp_path):
    spec = importlib.util.spec_from_file_location("write_validation",
                                                  ROOT / "tools" / "write_validation.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = tmp_path / "validation.md"
    mod.main(["--quick", "--out", str(out)])
    text = out.read_text()
    for heading in ("Phasing on one orbit", "J2-exploiting two-leg impulsive transfer",
                    "Low thrust: shape-based", "seed 003 chapter 3 example", "Astrodynamics core"):
        assert heading in text
    assert "{" not in text.split("## Phasing")[1].split("|")[0]  # no unfilled template fields
    assert (tmp_path / "seed000_3_2_front.png").stat().st_size > 10000
    # the Table 4.9 row for 30 deg carries the model's duration
    assert "| 30 | 1.8696 | 1.8696" in text
