"""CI's share of the paper's test (see ``tests/oracles/paper_test.py``)."""

import pytest
from paper_test import run_range


@pytest.mark.parametrize("block", range(4))
def test_paper_random_polygons(block):
    # 4 blocks x 500 = 2,000 polygons, each also reversed
    assert run_range(500 * block, 500 * (block + 1)) == []


def test_paper_test_command_reports_progress():
    """Regression (hardening 8): the long command says how far it is."""
    import subprocess
    import sys

    from paths import TESTS

    p = subprocess.run([sys.executable, str(TESTS / "oracles" / "paper_test.py"), "--count",
                        "12", "--jobs", "1"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "12/12 polygons, 0 disagreements" in p.stderr
    assert "0 disagreements" in p.stdout
