"""The package's structure: layers that import one way, modules that import on
their own, files of a readable size, and a clean lint.

The layers and what each may import are drawn in ``docs/architecture.md``;
the contracts themselves are ``[tool.importlinter]`` in ``pyproject.toml``.
"""

from __future__ import annotations

import ast
import os
import pkgutil
import subprocess
import sys

from paths import ROOT, SRC

import convexrope

#: Longest source file, in lines, whose docstring need not say why it is long.
MAX_LINES = 600
#: The phrase a longer file's docstring uses to say why it is one file.
LONG_FILE_MARK = "Why one file"

MODULES = sorted(
    m.name for m in pkgutil.walk_packages(convexrope.__path__, "convexrope.")
    if m.name != "convexrope.__main__"
)


def test_layers_import_one_way():
    """cli -> plotting -> parts -> io -> grasp -> core, no cycle, and the core
    numpy + numba only (the contracts of pyproject.toml)."""
    p = subprocess.run(
        [sys.executable, "-c",
         "import sys; from importlinter.cli import lint_imports; "
         "sys.exit(lint_imports(no_cache=True, no_logo=True))"],
        cwd=ROOT, capture_output=True, text=True, timeout=300,
        env=dict(os.environ, PYTHONPATH=str(SRC)),
    )
    assert p.returncode == 0, p.stdout + p.stderr
    assert "broken" in p.stdout and " 0 broken" in p.stdout, p.stdout


_IMPORT_EACH = """
import importlib, sys, traceback
bad = []
for name in sys.argv[1:]:
    for m in [m for m in sys.modules if m == "convexrope" or m.startswith("convexrope.")]:
        del sys.modules[m]
    try:
        importlib.import_module(name)
    except Exception:
        bad.append(name + ": " + traceback.format_exc(limit=3))
print("\\n".join(bad))
sys.exit(1 if bad else 0)
"""


def test_every_module_imports_first():
    """Each module imported first, with none of the package loaded: an
    import cycle that a package's ``__init__`` hides shows up here."""
    assert len(MODULES) > 20
    p = subprocess.run([sys.executable, "-c", _IMPORT_EACH, *MODULES], capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr


def _source_files():
    yield from sorted((SRC / "convexrope").rglob("*.py"))


def test_files_are_short_or_say_why():
    long_ = []
    for path in _source_files():
        text = path.read_text("utf-8")
        n = text.count("\n")
        if n > MAX_LINES:
            doc = ast.get_docstring(ast.parse(text)) or ""
            if LONG_FILE_MARK not in doc:
                long_.append(f"{path.relative_to(ROOT)}: {n} lines")
    assert not long_, "files over 600 lines without a reason in the docstring: " + ", ".join(long_)


def test_public_api_is_explicit():
    assert "ropes" in convexrope.__all__ and "grasps" in convexrope.__all__
    for name in convexrope.__all__:
        assert hasattr(convexrope, name), name
    assert callable(convexrope.ropes) and callable(convexrope.grasps)
    from convexrope import io

    for name in ("from_json", "schema", "validate", "to_json", "read", "write"):
        assert name in io.__all__ and callable(getattr(io, name))


def test_ruff_clean():
    p = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "src", "tests",
                        "benchmarks", "docs", "examples"],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
