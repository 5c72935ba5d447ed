"""Named codes of the grasp kernels: statuses, kinds, senses, end kinds,
undecided-test bits and the columns of the evaluation tables.

Plain module-level integers, so that numba freezes them into the kernels as
compile-time constants (``from .codes import FEASIBLE`` works inside
``@jit`` code).  Numba's cache is keyed on the source file of each kernel,
not on the globals it reads: after changing a value here, clear the
``__pycache__`` of :mod:`convexrope.grasp`.
"""

from __future__ import annotations

# --------------------------------------------------------------------------
# senses (Sec. III: the two classes of rope segments) and grasp kinds
# --------------------------------------------------------------------------

#: A contact whose part lies on the left of the approach (rope segment
#: ``(j, ccw_source[j])``); index into ``SENSES``.
CCW = 0
#: A contact whose part lies on the right of the approach.
CW = 1
SENSES = ("ccw", "cw")

#: The fingers close onto the part from outside; index into ``KINDS``.
SQUEEZE = 0
#: The fingers open against the part from inside (a pocket or slot).
EXPANSION = 1
#: The two grasp kinds: fingers closing onto the part from outside, or
#: opening against it from inside (Sec. I, the matter distribution requirement).
KINDS = ("squeeze", "expansion")

# --------------------------------------------------------------------------
# where a finger's tip ray first meets the part ahead of the tip (Fig. 7);
# 0-3 are the hit kinds of convexrope.core.shooting
# --------------------------------------------------------------------------

#: A vertex contact's end, not shot yet.
END_PENDING = -1
#: The tip ray escapes: unlimited depth.
END_ESCAPES = 0
#: Clearance 0: the finger line enters the part at the head.
END_AT_HEAD = 1
#: The first hit is a vertex (``end_a``); that depth is allowed.
END_VERTEX = 2
#: The first hit is inside the edge ``(end_a, end_b)``.
END_EDGE = 3
#: The first hit is the vertex ``end_a`` where the next contact on the same
#: finger line begins: that depth itself is excluded (an open end).
END_OPEN = 4

# --------------------------------------------------------------------------
# status of every (sense, vertex) rope segment while surfaces are built
# --------------------------------------------------------------------------

#: Not visible: no rope segment.
SEG_HIDDEN = 0
#: The head of a surface record.
SEG_RECORD = 1
#: Part of a longer collinear run, whose last vertex carries the record.
SEG_ABSORBED = 2
#: Dropped: touches the part from both sides of the finger line.
SEG_DROPPED = 3

# --------------------------------------------------------------------------
# candidate status, tri-state tests and undecided-test bits
# --------------------------------------------------------------------------

#: The candidate violates the gripper model.
REJECTED = 0
#: The candidate is a grasp.
FEASIBLE = 1
#: The float filter left a test open (bits in ``I_UNDECIDED``): decided
#: again with Fractions.
UNDECIDED = 2

#: Result of a filtered test: false, true, or not decided by the filter.
TEST_FALSE = 0
TEST_TRUE = 1
TEST_UNSURE = 2

#: Undecided tests (bits of ``I_UNDECIDED``): width >= min_opening ...
UNSURE_MIN_OPENING = 1
#: ... width <= max_opening ...
UNSURE_MAX_OPENING = 2
#: ... contact 0's start depth <= contact 1's end depth ...
UNSURE_END1 = 4
#: ... contact 1's start depth <= contact 0's end depth ...
UNSURE_END0 = 8
#: ... the palm clears the part at the deeper start depth.
UNSURE_PALM = 16

# --------------------------------------------------------------------------
# pocket envelopes
# --------------------------------------------------------------------------

#: Group count of a pocket with no envelope (empty, or not worth building).
NO_ENVELOPE = -1
#: Envelope query answer: the ray runs exactly along a group direction
#: (through a chain vertex); the caller scans the chain instead.
ON_GROUP = -2

# --------------------------------------------------------------------------
# columns of the evaluation tables: one row per candidate pair
# --------------------------------------------------------------------------

# float table F
F_WIDTH = 0  # distance between the finger lines
F_UX = 1  # approach direction (unit)
F_UY = 2
F_CLX = 3  # closing direction (unit, finger 0 -> finger 1)
F_CLY = 4
F_MX = 5  # grasp centre
F_MY = 6
F_PX = 7  # pose point: midway between the fingertips at the pose depth
F_PY = 8
F_THETA = 9  # atan2 of the approach
F_TMIN = 10  # feasible tip depths, from the first contact point
F_TMAX = 11
F_TSTAR = 12  # pose depth
F_OVERLAP = 13  # overlap of the contact regions (negative: gap)
F_COFF = 14  # centroid offset / part size
F_MARGIN = 15  # width margin
F_MISAL = 16  # misalignment (radians)
F_SCORE = 17
F_FC = 18  # force closure: 1.0 or 0.0
F_R0 = 19  # region of contact 0: x0, y0, x1, y1
F_R1 = 23  # region of contact 1: x0, y0, x1, y1
N_F = 27

# int table IN
I_STATUS = 0  # REJECTED, FEASIBLE or UNDECIDED
I_KIND = 1  # SQUEEZE or EXPANSION (-1: the lines coincide)
I_REC0 = 2  # record ids: surface index, or m + v for a vertex contact at v
I_REC1 = 3
I_VEK = 4  # the end the kernel shot for the vertex contact (kind, a, b)
I_VEA = 5
I_VEB = 6
I_UNDECIDED = 7  # UNSURE_* bits
N_I = 8
