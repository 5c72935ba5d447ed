"""Shared test set-up: the oracle and generator modules are importable by name
(``import naive``, ``import polygons as G``) from every test folder."""

import sys
from pathlib import Path

_TESTS = Path(__file__).resolve().parent
for _p in (_TESTS / "oracles", _TESTS / "support"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))
