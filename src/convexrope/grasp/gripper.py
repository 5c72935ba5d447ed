"""The gripper model: :class:`Gripper`, two straight, infinitely thin,
parallel fingers joined by a palm (the model is described in
:mod:`convexrope.grasp`).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

__all__ = ["Gripper"]


def _real(name: str, v) -> float:
    """``v`` as a float, or ValueError naming the field ``name``."""
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise ValueError(f"Gripper.{name} must be a real number, got {v!r}")
    v = float(v)
    if math.isnan(v):
        raise ValueError(f"Gripper.{name} must not be NaN")
    return v


@dataclass(frozen=True)
class Gripper:
    """A parallel-jaw gripper with two straight, infinitely thin, parallel
    fingers (see :mod:`convexrope.grasp` for the model).

    Lengths are in the polygon's own units.

    Parameters
    ----------
    min_opening : float, default 0
        Smallest distance the jaws can close to.  A grasp needs
        ``min_opening <= width``.
    max_opening : float, default inf
        Largest distance the jaws can open to.  A grasp needs
        ``width <= max_opening``.
    finger_length : float, default inf
        Length of each finger from the palm to its tip.  The palm (the
        segment joining the finger bases) must not meet the part while the
        gripper moves in; ``inf`` ignores the palm.
    mu : float, default 0.5
        Coulomb friction coefficient between finger and part, used by the
        force-closure test (``mu = 0``: no grasp is force closure).

    Raises
    ------
    ValueError
        If a value is not a number, is NaN, negative, or inconsistent.

    Examples
    --------
    >>> Gripper(max_opening=30.0, finger_length=12.0)
    Gripper(min_opening=0.0, max_opening=30.0, finger_length=12.0, mu=0.5)
    >>> Gripper(min_opening=5, max_opening=2)
    Traceback (most recent call last):
    ...
    ValueError: Gripper.max_opening (2.0) must be at least min_opening (5.0)
    """

    min_opening: float = 0.0
    max_opening: float = math.inf
    finger_length: float = math.inf
    mu: float = 0.5

    def __post_init__(self) -> None:
        lo = _real("min_opening", self.min_opening)
        hi = _real("max_opening", self.max_opening)
        fl = _real("finger_length", self.finger_length)
        mu = _real("mu", self.mu)
        if lo < 0 or math.isinf(lo):
            raise ValueError(
                f"Gripper.min_opening must be a finite length >= 0, got {lo!r}"
            )
        if hi <= 0:
            raise ValueError(f"Gripper.max_opening must be > 0, got {hi!r}")
        if hi < lo:
            raise ValueError(
                f"Gripper.max_opening ({hi!r}) must be at least min_opening ({lo!r})"
            )
        if fl <= 0:
            raise ValueError(
                f"Gripper.finger_length must be > 0 (inf for unlimited), got {fl!r}"
            )
        if mu < 0 or math.isinf(mu):
            raise ValueError(f"Gripper.mu must be a finite friction coefficient >= 0, got {mu!r}")
        object.__setattr__(self, "min_opening", lo)
        object.__setattr__(self, "max_opening", hi)
        object.__setattr__(self, "finger_length", fl)
        object.__setattr__(self, "mu", mu)
