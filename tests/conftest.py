"""Shared test set-up: the oracle and generator modules are importable by name
(``import naive``, ``import polygons as G``) from every test folder."""

import sys
from pathlib import Path

_TESTS = Path(__file__).resolve().parent
for _p in (_TESTS / "oracles", _TESTS / "support"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

# The suite checks the compiled kernels: small polygons would otherwise run
# interpreted while numba's cache is cold (convexrope.config.kernel).  The
# interpreted twins are checked against them in tests/test_jit.py; tests that
# run the command line in a subprocess get the default policy.
import convexrope.config  # noqa: E402

convexrope.config.set_jit_mode("compiled")
