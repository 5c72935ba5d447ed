"""Built-in example parts (coordinates in millimetres)."""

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

EXAMPLES = {"bracket": BRACKET, "spiral": SPIRAL}
