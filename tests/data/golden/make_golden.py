"""Write the golden outputs of ``commands.txt`` (run from the repository root).

The outputs pin the command line's JSON and CSV documents: a refactoring must
leave every one of them byte-identical (``tests/cli/test_golden.py``).
"""

from __future__ import annotations

import shlex
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def commands() -> list[tuple[str, list[str]]]:
    out = []
    for line in (HERE / "commands.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            name, *args = shlex.split(line)
            out.append((name, args))
    return out


def run(args: list[str]) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "convexrope", "-q", *args],
        capture_output=True, cwd=HERE.parents[2], timeout=600,
    )


if __name__ == "__main__":
    for name, args in commands():
        p = run(args)
        if p.returncode != 0:
            sys.exit(f"{name}: exit {p.returncode}: {p.stderr.decode()}")
        (HERE / f"{name}.out").write_bytes(p.stdout)
        print(name, len(p.stdout))
