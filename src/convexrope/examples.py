"""Built-in example parts (coordinates in millimetres).

:data:`EXAMPLES` are the parts the command line analyses when no file is
given (``--example``); :data:`DEMO_PARTS` those of ``convexrope demo`` and the
gallery.  :data:`YOKE` is the demo's main part: pointed lugs on both flanks,
so the best squeeze grasps touch each jaw at two vertices not joined by an
edge (virtual surfaces, Fig. 1), and a J-shaped pocket whose far end is
hidden from every direction.  :data:`HOOK` is a crane-hook-like profile
whose tip curls back over the throat, so ropes into it bend around the tip
(Figs. 3-4) and the bowl's inner face under the tip is hidden.
"""

from __future__ import annotations

import numpy as np

#: A punched bracket: a deep slot opening upward, a side notch, and a wide
#: mouth whose two lips form virtual surfaces (two-vertex contacts, Fig. 1).
BRACKET = np.array(
    [
        (0, 0), (60, 0), (60, 30), (52, 34), (60, 38), (60, 50), (38, 50),
        (38, 20), (34, 16), (30, 24), (26, 16), (22, 20), (22, 50), (0, 50),
        (0, 30), (6, 26), (0, 22),
    ],
    dtype=np.float64,
)

#: Fig. 3-like spiral pocket: the innermost vertices cannot be seen from outside.
SPIRAL = np.array(
    [
        (0, 0), (10, 0), (10, 10), (2, 10), (2, 4), (7, 4), (7, 7), (5, 7),
        (5, 6), (6, 6), (6, 5), (3, 5), (3, 9), (9, 9), (9, 1), (0, 1),
    ],
    dtype=np.float64,
)

#: Block with pointed lugs on both sides and a J-shaped pocket from the top.
YOKE = np.array(
    [
        (4, 0), (76, 0), (80, 10), (75, 20), (80, 30), (76, 40), (42, 40), (42, 18),
        (56, 18), (56, 10), (34, 10), (34, 40), (4, 40), (0, 30), (5, 20), (0, 10),
    ],
    dtype=np.float64,
)

#: A J-hook: a shank (left), a round bowl and a tip curling back over the
#: throat, hiding the inner face of the bowl below it.
HOOK = np.array(
    [
        (0, 90), (0, 30), (1, 22.2), (4, 15), (8.8, 8.8), (15, 4), (22.2, 1), (30, 0),
        (37.8, 1), (45, 4), (51.2, 8.8), (56, 15), (59, 22.2), (60, 30), (59, 37.8),
        (56, 45), (30, 52), (43.8, 41.6), (46.3, 37.6), (47.7, 33.1), (47.9, 28.4),
        (46.9, 23.8), (44.7, 19.7), (41.6, 16.2), (37.6, 13.7), (33.1, 12.3), (28.4, 12.1),
        (23.8, 13.1), (19.7, 15.3), (16.2, 18.4), (13.7, 22.4), (12, 30), (12, 90),
    ],
    dtype=np.float64,
)

DEMO_PARTS = {"yoke": YOKE, "hook": HOOK}

EXAMPLES = {"bracket": BRACKET, "spiral": SPIRAL}
