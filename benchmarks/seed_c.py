"""The authors' C code (``ccw.c``, ``heart.c``, ``rope.c``) as a benchmark peer.

The C is not part of this repository: :func:`build` extracts it at run time
from the text of the paper with its code (path from ``--seed-text`` or the
``CONVEXROPE_SEED_TEXT`` environment variable), sizes its fixed arrays for the
polygon at hand (the original caps n at 999; large ones become static so
they do not overflow the stack), adds a small driver that reads the integer
polygon, arranges it as ``readob.c`` does (leftmost vertex first and last)
and times ``heart()`` (both passes, float angles) with ``clock_gettime``,
and builds it with the system C compiler (``cc``, ``-O2``) in a temporary
directory.  Without a compiler or the text, :func:`build` returns ``None``
and says why.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

_DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
int n, sense;
int x[2 * NMAX + 8], y[2 * NMAX + 8];
static int source[2][NMAX], shadow[2][NMAX];
double heart();
int main(int argc, char **argv) {
    FILE *f = fopen(argv[1], "rb");
    int reps = atoi(argv[2]);
    if (fread(&n, sizeof(int), 1, f) != 1) return 2;
    if (fread(x, sizeof(int), n, f) != (size_t)n) return 2;
    if (fread(y, sizeof(int), n, f) != (size_t)n) return 2;
    fclose(f);
    int min = 0, i;
    for (i = 0; i < n; i++) if (x[i] < x[min]) min = i;
    for (i = 0; i <= min; i++) { x[n + i] = x[i]; y[n + i] = y[i]; }
    for (i = 0; i <= n; i++) { x[i] = x[i + min]; y[i] = y[i + min]; }
    double best = 1e30;
    for (int r = 0; r < reps; r++) {
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        heart(source, shadow);
        clock_gettime(CLOCK_MONOTONIC, &b);
        double t = (b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec);
        if (t < best) best = t;
    }
    long vis = 0;
    for (i = 0; i < n; i++) vis += source[0][i] >= 0 && source[1][i] >= 0;
    printf("%.9f %ld\n", best, vis);
    return 0;
}
"""


def seed_text_path(arg: str | None = None) -> Path | None:
    p = arg or os.environ.get("CONVEXROPE_SEED_TEXT")
    return Path(p) if p else None


def extract(text: str) -> str:
    """``ccw.c``, ``heart.c`` and ``rope.c`` from the paper's text, with the
    fixed array sizes replaced by ``NMAX`` and the large locals made static."""
    files: dict[str, list[str]] = {}
    inside = False
    name = None
    for line in text.splitlines():
        if line.startswith("```"):
            inside = not inside
            continue
        s = line.strip()
        if re.fullmatch(r"[a-z]+\.c", s):
            name = s
            files.setdefault(name, [])
            continue
        if re.fullmatch(r"[.:~]+:?", s):
            continue
        if name is not None and inside:
            files[name].append(line)
    missing = [f for f in ("ccw.c", "heart.c", "rope.c") if f not in files]
    if missing:
        raise ValueError(f"the text has no {', '.join(missing)}")
    code = "\n".join("\n".join(files[f]) for f in ("ccw.c", "heart.c", "rope.c"))
    code = code.replace("2000", "NMAX")
    # heart.c declares "double rope();", rope.c defines it with implicit int
    code = re.sub(r"^rope\(source, shadow\)", "double rope(source, shadow)", code, flags=re.M)
    code = re.sub(r"\bint mcw\[", "static int mcw[", code)
    code = re.sub(r"int sp, hul\[NMAX\];", "int sp; static int hul[NMAX];", code)
    code = re.sub(r"\bdouble (cum|ang)\[", r"static double \1[", code)
    return "#include <math.h>\n" + code


class SeedC:
    """A built copy of the authors' program for polygons of up to ``nmax``
    vertices."""

    def __init__(self, exe: Path, tmp: tempfile.TemporaryDirectory):
        self.exe = exe
        self._tmp = tmp

    def time_heart(self, P: np.ndarray, reps: int = 3) -> tuple[float, int]:
        """Best time of ``heart()`` on the integer polygon ``P`` (CCW), and
        the number of vertices it finds with both sources."""
        P = np.asarray(P, dtype=np.int64)
        path = Path(self._tmp.name) / "poly.bin"
        with open(path, "wb") as fh:
            np.array([len(P)], np.int32).tofile(fh)
            P[:, 0].astype(np.int32).tofile(fh)
            P[:, 1].astype(np.int32).tofile(fh)
        out = subprocess.run([str(self.exe), str(path), str(reps)], check=True,
                             capture_output=True, text=True, timeout=600).stdout.split()
        return float(out[0]), int(out[1])


def build(nmax: int, seed_text: str | None = None) -> tuple[SeedC | None, str]:
    """The built program, or ``None`` and why not."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        return None, "no C compiler (cc) on this machine"
    p = seed_text_path(seed_text)
    if p is None or not p.is_file():
        return None, "no seed text (pass --seed-text or set CONVEXROPE_SEED_TEXT)"
    try:
        code = extract(p.read_text(errors="replace"))
    except ValueError as exc:
        return None, f"could not extract the C code: {exc}"
    tmp = tempfile.TemporaryDirectory()
    d = Path(tmp.name)
    (d / "seed.c").write_text(code)
    (d / "driver.c").write_text(_DRIVER)
    exe = d / "heart"
    res = subprocess.run([cc, "-O2", "-w", "-std=gnu89", f"-DNMAX={nmax + 8}", "-c",
                          "seed.c", "-o", "seed.o"], cwd=d, capture_output=True, text=True)
    if res.returncode == 0:
        res = subprocess.run([cc, "-O2", "-w", f"-DNMAX={nmax + 8}", "driver.c", "seed.o",
                              "-o", str(exe), "-lm"], cwd=d, capture_output=True, text=True)
    if res.returncode != 0:
        tmp.cleanup()
        return None, f"the C code did not build: {res.stderr.strip().splitlines()[:1]}"
    return SeedC(exe, tmp), f"built with {Path(cc).name} -O2"
