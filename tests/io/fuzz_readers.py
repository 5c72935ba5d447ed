"""Coverage-guided fuzzing of every reader with atheris (libFuzzer).

The hypothesis suite (``test_fuzz.py``) mutates valid files at random in CI;
this harness lets libFuzzer steer the mutations by the readers' coverage,
for long runs by hand.  The first input byte picks the format (or content
detection), the rest is the file; the property is the same as in
``test_fuzz.py``: a clear :class:`convexrope.ConvexRopeError` or polygons that
the engine analyses with a certified result, within the time bound.

Run (``pip install -e ".[fuzz]"``; libFuzzer flags after the script)::

    python tests/io/fuzz_readers.py -atheris_runs=200000 -max_len=4096 [CORPUS_DIR]

With a corpus directory, the seed files of every format are written into
it first.  A failing input is saved by libFuzzer as ``crash-*``; rerun the
script with that file as its only argument to reproduce it.
"""

from __future__ import annotations

import sys
from pathlib import Path

FORMATS = (None, "xy", "csv", "json", "geojson", "wkt", "wkb", "svg", "dxf")


def one_input(data: bytes) -> None:
    """Check one fuzzer input (first byte: the format, the rest: the file)."""
    from test_fuzz import _check_read

    if not data:
        return
    _check_read(data[1:], FORMATS[data[0] % len(FORMATS)])


def _seed_corpus(folder: Path) -> None:
    from test_fuzz import SEEDS

    folder.mkdir(parents=True, exist_ok=True)
    for name, blob in SEEDS.items():
        (folder / f"seed-{name}").write_bytes(bytes([FORMATS.index(name)]) + blob)


def _reader_functions():
    """Every function and method defined in :mod:`convexrope.io`."""
    import inspect

    import convexrope.io.formats  # noqa: F401

    for name, mod in list(sys.modules.items()):
        if not name.startswith("convexrope.io"):
            continue
        for obj in vars(mod).values():
            if getattr(obj, "__module__", None) != name:
                continue
            if inspect.isfunction(obj):
                yield obj
            elif inspect.isclass(obj):
                yield from (f for f in vars(obj).values() if inspect.isfunction(f))


def main(argv: list[str]) -> None:
    import atheris

    here = Path(__file__).resolve().parent
    sys.path[:0] = [str(here), str(here.parent / "support")]
    # coverage from the readers only: the numba kernels must stay plain Python
    for func in _reader_functions():
        atheris.instrument_func(func)
    for arg in argv[1:]:
        if not arg.startswith("-") and (Path(arg).is_dir() or not Path(arg).exists()):
            _seed_corpus(Path(arg))
    atheris.Setup(argv, one_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main(sys.argv)
