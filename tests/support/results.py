"""Comparing two results field by field (the differential tests)."""

from __future__ import annotations

import numpy as np

FIELDS = ("hull", "hull_boundary", "visible", "ccw_source", "cw_source",
          "raw_ccw_source", "raw_cw_source", "arc_start", "arc_end")


def ropes_differences(a, b) -> list[str]:
    """Every reported field in which the results ``a`` and ``b`` differ, bit
    for bit (NaN where NaN), the shadows of both senses included."""
    out = [f for f in FIELDS
           if not np.array_equal(getattr(a, f), getattr(b, f), equal_nan=True)]
    for sense in ("ccw", "cw"):
        sa, sb = a.shadow(sense), b.shadow(sense)
        out += [f"{sense}_shadow.{f}" for f in sa._fields
                if not np.array_equal(getattr(sa, f), getattr(sb, f), equal_nan=True)]
    return out
