"""Built-in demo parts for ``convexrope demo`` and the gallery (millimetres).

:data:`YOKE` is the demo's main part: pointed lugs on both flanks, so the
best squeeze grasps touch each jaw at two vertices not joined by an edge
(virtual surfaces, Fig. 1), and a J-shaped pocket whose far end is hidden
from every direction.  :data:`HOOK` is a crane-hook-like profile whose
tip curls back over the throat, so ropes into it bend around the tip
(Figs. 3-4) and the bowl's inner face under the tip is hidden.
"""

from __future__ import annotations

import numpy as np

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
