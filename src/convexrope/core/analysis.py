"""The public shell of the engine: :func:`ropes` validates, runs the passes once, wraps.

Sec. VI / ``heart.c``: the CCW pass, then the CW pass as the CCW pass on the
mirrored (y -> -y), reversed polygon; then shadow ray shooting for both
senses; then every index is mapped back to the caller's numbering.
"""

from __future__ import annotations

import threading

import numpy as np

from ..config import PARALLEL_MIN_N, kernel
from ..errors import InvalidPolygonError
from . import _assemble as A
from . import raycast
from .consistency import ring_fault
from .raycast import shoot_all_fast, shoot_with_trees
from .result import STAT_NAMES, Ropes, _ro
from .rope_fast import rope_pass_fast
from .rope_pass import N_STATS, rope_pass
from .shooting import shoot_all
from .validate import Prepared, _intersection_message, prepare, simplicity_fault, star_simple

#: The engines :func:`ropes` offers.
ENGINES = ("fast", "paper")


def _stats_dict(a: np.ndarray) -> dict:
    return {name: int(a[k]) for k, name in enumerate(STAT_NAMES)}


def ropes(vertices, *, validate: bool = True, engine: str = "fast") -> Ropes:
    """Convex ropes, external visibility and shadows of a simple polygon.

    Parameters
    ----------
    vertices : array_like (n, 2), sequence of pairs, or shapely Polygon/LinearRing
        A simple polygon, either orientation, any start vertex, open or
        closed (a repeated first point at the end is dropped).  Of a shapely
        Polygon only the exterior ring is used (holes cannot affect external
        visibility; their number is kept in ``holes_ignored``).
    validate : bool, default True
        Check that the ring is simple (exact: O(n) for a star-shaped ring,
        O(n log n) otherwise).  With ``False`` the O(n log n) sweep is
        skipped (for trusted input; a star-shaped ring is still proven
        simple in O(n) and needs nothing more); coercion, finiteness,
        repeated vertices and orientation are always checked, and the result
        is certified by cheaper necessary conditions (the boundary winds
        once, the hull is the vertices' convex hull;
        :mod:`convexrope.core.consistency`), so a ring whose hull,
        orientation or winding is off raises instead of giving a meaningless
        answer.  That certificate is not a proof of simplicity: a ring that
        crosses itself inside one pocket of its hull can pass it (about a
        quarter of random stars with one vertex moved anywhere do) and may
        then get a wrong visible set.  Use it only for rings known to be
        simple.

    engine : {"fast", "paper"}, default "fast"
        ``"paper"`` runs the paper's algorithm as printed (Sec. V-VI; the
        work counters in ``stats`` count its predicate calls) with shadows by
        the pocket chain scan; ``"fast"`` finds the same shadows by exact
        ray shooting over a box tree of the edges
        (:mod:`convexrope.core.raycast`) after the same rope pass with
        logarithmic jumps (:mod:`convexrope.core.rope_fast`).  Both give identical results
        (``docs/algorithm.md``).

    Returns
    -------
    Ropes

    Raises
    ------
    InvalidPolygonError
        If the input is not a valid simple polygon; the message names the
        fault and the vertex or edge indices.

    Examples
    --------
    >>> import convexrope
    >>> r = convexrope.ropes([(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)])
    >>> r.hull.tolist(), r.visible.tolist()
    ([0, 1, 2, 4], [True, True, True, True, True])
    >>> r.ccw_source.tolist(), r.cw_source.tolist()
    ([4, 0, 1, 2, 2], [1, 2, 4, 4, 0])
    >>> float(r.ccw_shadow.clearance[3])
    0.0
    """
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {', '.join(map(repr, ENGINES))}, got {engine!r}")
    prep = prepare(vertices, validate=False)
    fault = None
    if validate and prep.n >= PARALLEL_MIN_N:
        # the exact simplicity sweep runs on a thread of its own meanwhile,
        # beside the analysis's two (paired runs on 3e4-1.3e5-vertex
        # coastline-like polygons: 0.72-0.79x the time with one analysis thread)
        fut = _Beside(simplicity_fault, prep)
        try:
            result = _analyse(prep, threads=True, engine=engine)
        except ValueError:
            result = None
        fault = fut.result()
    else:
        # without the sweep, a ring proven simple in O(n) by being star-shaped
        # needs none of the cheaper necessary conditions either
        proven = False
        if validate:
            fault = simplicity_fault(prep)
        elif prep.n >= PARALLEL_MIN_N:
            proven = _Beside(star_simple, prep)  # on a thread beside the passes
        else:
            proven = star_simple(prep)
        result = None
        if fault is None:
            try:
                result = _analyse(prep, certify=not validate, proven=proven, engine=engine)
            except InvalidPolygonError:
                raise
            except ValueError as exc:  # raised by the kernels on non-simple input
                raise InvalidPolygonError(
                    f"{exc}; the analysis needs a simple polygon (run with validate=True "
                    "to find the edges that meet)"
                ) from None
    if fault is not None:
        raise InvalidPolygonError(_intersection_message(prep.points, *fault))
    if result is None:  # pragma: no cover - the kernels only fail on non-simple input
        raise InvalidPolygonError("the analysis needs a simple polygon")
    return result


class _Beside:
    """One call run on a thread of its own, started at once; :meth:`result`
    joins it and returns (or raises) what the call did.

    A thread per call, never a pool kept between calls: a process forked
    after a pool's threads started inherits the pool but not its threads,
    and its first call would wait forever.  Starting a thread costs tens of
    microseconds; it is only used on polygons of :data:`PARALLEL_MIN_N`
    vertices or more, whose analysis takes milliseconds.
    """

    __slots__ = ("_thread", "_value", "_error")

    def __init__(self, f, *args):
        self._value = None
        self._error = None
        self._thread = threading.Thread(target=self._run, args=(f, args),
                                        name="convexrope", daemon=True)
        self._thread.start()

    def _run(self, f, args):
        try:
            self._value = f(*args)
        except BaseException as exc:  # noqa: BLE001 - handed to the caller
            self._error = exc

    def result(self):
        self._thread.join()
        if self._error is not None:
            raise self._error
        return self._value


def _pair(f, args_a, args_b, threads):
    """Run two independent kernel calls, on two threads when asked (the
    kernels release the GIL)."""
    if not threads:
        return f(*args_a), f(*args_b)
    fut = _Beside(f, *args_b)
    ra = f(*args_a)
    return ra, fut.result()


def _analyse(prep: Prepared, threads: bool | None = None, certify: bool = False,
             engine: str = "fast", proven=False) -> Ropes:
    """The passes on a prepared polygon.  With ``certify`` (the ring was not
    swept for simplicity) the rope pass's hull and the boundary's winding are
    checked first (:mod:`convexrope.core.consistency`), unless ``proven``
    (a bool, or a :class:`_Beside` call that gives one) says the ring was
    proven simple meanwhile."""
    n = prep.n
    order = prep.order
    if threads is None:
        threads = n >= PARALLEL_MIN_N
    st_ccw = np.zeros(N_STATS, np.int64)
    st_cw = np.zeros(N_STATS, np.int64)
    st_sh = np.zeros(N_STATS, np.int64)
    st_sh2 = np.zeros(N_STATS, np.int64)
    # Sec. VI / heart.c: the CCW pass, and the CW pass as the CCW pass on the
    # mirrored (y -> -y), reversed polygon.
    (src_p, hull_p), (src_q, _) = _pair(
        kernel(rope_pass if engine == "paper" else rope_pass_fast, n),
        (prep.x, prep.y, st_ccw), (prep.xq, prep.yq, st_cw), threads
    )
    corner = kernel(A.hull_corners, n)(prep.x, prep.y, hull_p)
    if isinstance(proven, _Beside):
        proven = proven.result()
    if certify and not proven:
        why = ring_fault(prep.x, prep.y, hull_p[corner], order)
        if why is not None:
            raise InvalidPolygonError(
                f"the polygon cannot be simple: {why} (validate=True names the edges "
                "that meet)"
            )
    ccw, cw, vis, js = kernel(A.contacts, n)(prep.x, prep.y, src_p, src_q)
    if engine == "paper":
        jq = (n - js) % n
        (kind_c, idx_c), (kind_w, idx_w) = _pair(
            kernel(shoot_all, n),
            (prep.x, prep.y, js, ccw[js], cw[js], st_sh),
            (prep.xq, prep.yq, jq, (n - cw[js]) % n, (n - ccw[js]) % n, st_sh2),
            threads,
        )
    else:
        shoot = kernel(shoot_all_fast, n)
        sj, s2j = ccw[js], cw[js]
        m = js.shape[0]
        kind_c, idx_c, kind_w, idx_w = (np.empty(m, np.int64) for _ in range(4))
        # with threads: the contacts in two halves on two threads (each
        # builds a box tree only if one of its pockets is long)
        h = m // 2 if threads else m
        # the box tree's budget (docs/algorithm.md, "The worst case"): past it
        # the rest of each half is answered from the pockets' shortest path trees
        budget = raycast.BUDGET * n * max(1, int(n).bit_length()) // (2 if threads else 1)
        done_a, done_b = _pair(
            shoot,
            (prep.x, prep.y, prep.xq, prep.yq, js[:h], sj[:h], s2j[:h], raycast.LOCAL,
             budget, st_sh, kind_c[:h], idx_c[:h], kind_w[:h], idx_w[:h]),
            (prep.x, prep.y, prep.xq, prep.yq, js[h:], sj[h:], s2j[h:], raycast.LOCAL,
             budget, st_sh2, kind_c[h:], idx_c[h:], kind_w[h:], idx_w[h:]),
            threads)
        a = done_a
        b = h + done_b
        if a < h or b < m:
            hb_p = np.ascontiguousarray(hull_p, dtype=np.int64)
            _pair(kernel(shoot_with_trees, n),
                  (prep.x, prep.y, prep.xq, prep.yq, js[a:h], sj[a:h], s2j[a:h], hb_p,
                   raycast.LOCAL, st_sh, kind_c[a:h], idx_c[a:h], kind_w[a:h], idx_w[a:h]),
                  (prep.x, prep.y, prep.xq, prep.yq, js[b:], sj[b:], s2j[b:], hb_p,
                   raycast.LOCAL, st_sh2, kind_c[b:], idx_c[b:], kind_w[b:], idx_w[b:]),
                  threads)
    itype = np.int32 if n < 2**31 - 1 else np.int64
    visible, sources, partial, hit_kind, hit_edge = kernel(A.compact, n)(
        order, prep.input_ccw, ccw, cw, vis, js, kind_c, idx_c, kind_w, idx_w, itype
    )
    hb = order[hull_p].astype(itype)
    st_sh += st_sh2
    stats = {"ccw": _stats_dict(st_ccw), "cw": _stats_dict(st_cw), "shadow": _stats_dict(st_sh)}
    return Ropes(
        vertices=prep.points,
        n=n,
        input_ccw=prep.input_ccw,
        start=int(order[0]),
        hull=_ro(hb[corner]),
        hull_boundary=_ro(hb),
        visible=_ro(visible),
        _sources=_ro(sources),
        _partial=_ro(partial),
        _hit_kind=_ro(hit_kind),
        _hit_edge=_ro(hit_edge),
        _inv=prep.inv,
        stats=stats,
        holes_ignored=prep.holes,
    )
