"""SVG geometry: transforms and path data, curves flattened to chains.

``parse_transform`` reads a ``transform`` attribute into an affine matrix;
``parse_path`` reads path data (``M L H V C S Q T A Z``, absolute and
relative) into subpaths of points in user coordinates, replacing each curve
(cubic and quadratic Bezier, elliptical arc) by a chain no farther than the
tolerance from it.  The document side (elements, nesting, holes) is
:mod:`convexrope.io.formats.svg`.
"""

from __future__ import annotations

import math
import re

from ._flatten import Flattening, cubic, quad

_NUM = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
Matrix = tuple[float, float, float, float, float, float]
IDENTITY: Matrix = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)


class _Fault(Exception):
    """An element-level fault: becomes an error record for that element."""


def _mul(m: Matrix, n: Matrix) -> Matrix:
    a, b, c, d, e, f = m
    A, B, C, D, E, F = n
    return (a * A + c * B, b * A + d * B, a * C + c * D, b * C + d * D,
            a * E + c * F + e, b * E + d * F + f)


def _apply(m: Matrix, x: float, y: float) -> tuple[float, float]:
    return (m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5])


def _norm(m: Matrix) -> float:
    """Largest singular value of the linear part (how much lengths can grow)."""
    a, b, c, d = m[:4]
    s = a * a + b * b + c * c + d * d
    det = a * d - b * c
    return math.sqrt(max(s / 2 + math.sqrt(max(s * s / 4 - det * det, 0.0)), 0.0))


_TF = re.compile(r"\s*(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)\s*,?", re.I)


def parse_transform(text: str) -> Matrix:
    """An SVG ``transform`` attribute as a matrix (a, b, c, d, e, f)."""
    m = IDENTITY
    pos = 0
    text = text or ""
    while pos < len(text.rstrip()):
        mt = _TF.match(text, pos)
        if mt is None:
            raise _Fault(f"transform: expected matrix(), translate(), scale(), rotate(), "
                         f"skewX() or skewY() at character {pos + 1}, got {text[pos:pos + 12]!r}")
        name = mt.group(1).lower()
        args = [float(v) for v in _NUM.findall(mt.group(2))]
        want = {"matrix": (6,), "translate": (1, 2), "scale": (1, 2), "rotate": (1, 3),
                "skewx": (1,), "skewy": (1,)}[name]
        if len(args) not in want:
            raise _Fault(f"transform: {name}() takes {' or '.join(map(str, want))} numbers, "
                         f"got {len(args)}")
        if name == "matrix":
            t = tuple(args)
        elif name == "translate":
            t = (1.0, 0.0, 0.0, 1.0, args[0], args[1] if len(args) > 1 else 0.0)
        elif name == "scale":
            sx = args[0]
            sy = args[1] if len(args) > 1 else sx
            t = (sx, 0.0, 0.0, sy, 0.0, 0.0)
        elif name == "rotate":
            r = math.radians(args[0])
            co, si = math.cos(r), math.sin(r)
            t = (co, si, -si, co, 0.0, 0.0)
            if len(args) == 3:
                cx, cy = args[1], args[2]
                t = _mul(_mul((1.0, 0.0, 0.0, 1.0, cx, cy), t), (1.0, 0.0, 0.0, 1.0, -cx, -cy))
        elif name == "skewx":
            t = (1.0, 0.0, math.tan(math.radians(args[0])), 1.0, 0.0, 0.0)
        else:
            t = (1.0, math.tan(math.radians(args[0])), 0.0, 1.0, 0.0, 0.0)
        m = _mul(m, t)
        pos = mt.end()
    return m


# --------------------------------------------------------------------------
# Flattening
# --------------------------------------------------------------------------
#: Radii and chords between this and its inverse are computed with the plain
#: formulas of the SVG specification; beyond, with ratios.
_MODERATE = 1e-100


def _arc(m: Matrix, p0, rx, ry, phi_deg, large, sweep, p1, fl: Flattening):
    """Elliptical arc (SVG endpoint form, in local coordinates) flattened, the
    points transformed by ``m``; the tolerance is in user units.  Radii are
    used only through ratios, so no square overflows (radius 1e300) or
    underflows."""
    if p0 == p1:
        return []
    rx, ry = abs(rx), abs(ry)
    if rx == 0 or ry == 0:
        return [_apply(m, *p1)]
    phi = math.radians(phi_deg % 360)
    co, si = math.cos(phi), math.sin(phi)
    dx, dy = (p0[0] - p1[0]) / 2, (p0[1] - p1[1]) / 2
    x1 = co * dx + si * dy
    y1 = -si * dx + co * dy
    if _MODERATE < min(rx, ry) and max(rx, ry, abs(x1), abs(y1)) < 1 / _MODERATE:
        lam = (x1 / rx) ** 2 + (y1 / ry) ** 2
        if lam > 1:
            rx *= math.sqrt(lam)
            ry *= math.sqrt(lam)
        num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1
        den = rx * rx * y1 * y1 + ry * ry * x1 * x1
        coef = math.sqrt(max(num / den, 0.0)) if den else 0.0
    else:
        # radii or chord near the ends of the float range: the same centre,
        # written with ratios so that no square overflows or underflows
        h = math.hypot(x1 / rx, y1 / ry)  # the square root of the spec's lambda
        if h > 1:  # radii too small for the chord: scale them up (SVG 2, F.6.6)
            rx, ry = math.hypot(x1, y1 * (rx / ry)), math.hypot(x1 * (ry / rx), y1)
            h = 1.0
        if not (math.isfinite(rx) and math.isfinite(ry)) or rx == 0 or ry == 0:
            return [_apply(m, *p1)]  # degenerate beyond float range: the chord
        if not large:
            # a minor arc whose sagitta is within the tolerance is its chord
            # (radius 1e300 through two near points); in local units
            q = min(1.0, math.hypot(dx, dy) / min(rx, ry))
            sag = min(rx, ry) * q * q / (1.0 + math.sqrt(max(0.0, 1.0 - q * q)))
            if sag * _norm(m) <= fl.tol:
                return [_apply(m, *p1)]
        # (rx^2 ry^2 - rx^2 y1^2 - ry^2 x1^2) / (rx^2 y1^2 + ry^2 x1^2) = 1/lam - 1
        coef = math.sqrt(max(1.0 / (h * h) - 1.0, 0.0)) if h > 0 else 0.0
    if large == sweep:
        coef = -coef
    cxp = coef * rx * y1 / ry
    cyp = -coef * ry * x1 / rx
    cx = co * cxp - si * cyp + (p0[0] + p1[0]) / 2
    cy = si * cxp + co * cyp + (p0[1] + p1[1]) / 2

    def ang(ux, uy, vx, vy):
        return math.atan2(ux * vy - uy * vx, ux * vx + uy * vy)

    t1 = ang(1, 0, (x1 - cxp) / rx, (y1 - cyp) / ry)
    dt = ang((x1 - cxp) / rx, (y1 - cyp) / ry, (-x1 - cxp) / rx, (-y1 - cyp) / ry)
    if not sweep and dt > 0:
        dt -= 2 * math.pi
    elif sweep and dt < 0:
        dt += 2 * math.pi
    r = max(rx, ry) * _norm(m)
    tol = fl.tol
    if r <= tol:
        step = math.pi / 2
    elif tol / r > 1e-12:
        step = 2 * math.acos(max(-1.0, 1 - tol / r))
    else:  # acos(1 - e) = sqrt(2 e) (1 + e/12 + ...): 1 - e would round to 1
        step = 2 * math.sqrt(2 * (tol / r))
    n = fl.take(abs(dt) / step if step > 0 else math.inf, "an elliptical arc")
    out = []
    for k in range(1, n + 1):
        t = t1 + dt * k / n
        ex, ey = rx * math.cos(t), ry * math.sin(t)
        out.append(_apply(m, co * ex - si * ey + cx, si * ex + co * ey + cy))
    out[-1] = _apply(m, *p1)
    return out


# --------------------------------------------------------------------------
# Path data
# --------------------------------------------------------------------------
_PATH_TOK = re.compile(r"\s*,?\s*(?:([MmLlHhVvCcSsQqTtAaZz])|([+-]?(?:\d+\.?\d*|\.\d+)"
                       r"(?:[eE][+-]?\d+)?))")
_ARGS = {"m": 2, "l": 2, "h": 1, "v": 1, "c": 6, "s": 4, "q": 4, "t": 2, "a": 7, "z": 0}


def _path_tokens(d: str):
    pos = 0
    toks = []
    while True:
        while pos < len(d) and (d[pos].isspace() or d[pos] == ","):
            pos += 1
        if pos >= len(d):
            break
        m = _PATH_TOK.match(d, pos)
        if m is None or m.end() == pos:
            raise _Fault(f"path data, character {pos + 1}: expected a command letter or a "
                         f"number, got {d[pos:pos + 10]!r}")
        toks.append((m.group(1), m.group(2), pos))
        pos = m.end()
    return toks


def parse_path(d: str, m: Matrix, fl: Flattening) -> list[list[tuple[float, float]]]:
    """Subpaths of SVG path data ``d``, flattened, in user coordinates."""
    toks = _path_tokens(d or "")
    if toks and toks[0][0] not in ("M", "m"):
        raise _Fault(f"path data, character {toks[0][2] + 1}: expected the path to start "
                     "with 'M' or 'm'")
    subpaths: list[list] = []
    cur = (0.0, 0.0)
    start = (0.0, 0.0)
    sub: list | None = None
    prev_ctrl = None
    prev_cmd = ""
    i = 0
    cmd = None

    def numbers(k, letter, pos):
        nonlocal i
        vals = []
        while len(vals) < k:
            if i >= len(toks) or toks[i][1] is None:
                at = toks[i][2] + 1 if i < len(toks) else len(d) + 1
                raise _Fault(f"path data, character {at}: expected {k} numbers after "
                             f"{letter!r}, got {len(vals)}")
            vals.append(float(toks[i][1]))
            i += 1
        return vals

    def numbers_arc(pos):
        # rx ry rot large sweep x y; the flags may be glued ("01", "1 1").
        nonlocal i
        vals = numbers(3, "a", pos)
        flags = []
        while len(flags) < 2:
            if i >= len(toks) or toks[i][1] is None:
                raise _Fault(f"path data, character {pos + 1}: expected arc flags 0 or 1")
            s = toks[i][1]
            if s.startswith(("0", "1")) and len(flags) < 2:
                flags.append(int(s[0]))
                rest = s[1:]
                if rest:
                    toks[i] = (None, rest, toks[i][2] + 1)
                else:
                    i += 1
            else:
                raise _Fault(f"path data, character {toks[i][2] + 1}: expected an arc flag "
                             f"0 or 1, got {s!r}")
        vals += flags
        vals += numbers(2, "a", pos)
        return vals

    while i < len(toks):
        letter, num, pos = toks[i]
        if letter is not None:
            cmd = letter
            i += 1
            if cmd in "Zz":
                if sub is not None:
                    subpaths.append(sub)
                    sub = None
                cur = start
                prev_ctrl = None
                prev_cmd = "z"
                continue
        elif cmd is None or cmd in "Zz":
            raise _Fault(f"path data, character {pos + 1}: expected a command letter, got "
                         f"{num!r}")
        lower = cmd.lower()
        rel = cmd.islower()
        ox, oy = cur if rel else (0.0, 0.0)
        if lower == "a":
            a = numbers_arc(pos)
        else:
            a = numbers(_ARGS[lower], cmd, pos)
        if lower == "m":
            if sub is not None:
                subpaths.append(sub)
            cur = (ox + a[0], oy + a[1])
            start = cur
            sub = [_apply(m, *cur)]
            cmd = "l" if rel else "L"
            prev_ctrl = None
            prev_cmd = "m"
            continue
        if sub is None:
            sub = [_apply(m, *cur)]
            start = cur
        if lower == "l":
            cur = (ox + a[0], oy + a[1])
            sub.append(_apply(m, *cur))
            prev_ctrl = None
        elif lower == "h":
            cur = (ox + a[0] if rel else a[0], cur[1])
            sub.append(_apply(m, *cur))
            prev_ctrl = None
        elif lower == "v":
            cur = (cur[0], oy + a[0] if rel else a[0])
            sub.append(_apply(m, *cur))
            prev_ctrl = None
        elif lower in "cs":
            if lower == "c":
                c1 = (ox + a[0], oy + a[1])
                c2 = (ox + a[2], oy + a[3])
                end = (ox + a[4], oy + a[5])
            else:
                c1 = (2 * cur[0] - prev_ctrl[0], 2 * cur[1] - prev_ctrl[1]) \
                    if prev_cmd in "cs" and prev_ctrl else cur
                c2 = (ox + a[0], oy + a[1])
                end = (ox + a[2], oy + a[3])
            pts = [_apply(m, *p) for p in (cur, c1, c2, end)]
            sub += cubic(*pts, fl)
            prev_ctrl = c2
            cur = end
        elif lower in "qt":
            if lower == "q":
                c1 = (ox + a[0], oy + a[1])
                end = (ox + a[2], oy + a[3])
            else:
                c1 = (2 * cur[0] - prev_ctrl[0], 2 * cur[1] - prev_ctrl[1]) \
                    if prev_cmd in "qt" and prev_ctrl else cur
                end = (ox + a[0], oy + a[1])
            pts = [_apply(m, *p) for p in (cur, c1, end)]
            sub += quad(*pts, fl)
            prev_ctrl = c1
            cur = end
        elif lower == "a":
            end = (ox + a[5], oy + a[6])
            sub += _arc(m, cur, a[0], a[1], a[2], bool(a[3]), bool(a[4]), end, fl)
            prev_ctrl = None
            cur = end
        prev_cmd = lower
    if sub is not None:
        subpaths.append(sub)
    return subpaths
