"""CI's share of the paper's test (see ``tests/oracles/paper_test.py``)."""

import pytest
from paper_test import run_range


@pytest.mark.parametrize("block", range(4))
def test_paper_random_polygons(block):
    # 4 blocks x 500 = 2,000 polygons, each also reversed
    assert run_range(500 * block, 500 * (block + 1)) == []
