"""Where the repository's files are, for every test."""

from pathlib import Path

TESTS = Path(__file__).resolve().parents[1]
ROOT = TESTS.parent
DATA = TESTS / "data"
EXAMPLES = ROOT / "examples"
DOCS = ROOT / "docs"
SRC = ROOT / "src"
#: Folders holding the shared test modules (oracles, generators): put on
#: ``sys.path`` by ``tests/conftest.py`` and by subprocess tests.
SHARED = [TESTS / "oracles", TESTS / "support"]
