"""Regenerate the binary fixtures of this folder (WKB, DXF).

Run from anywhere: ``python tests/data/make_fixtures.py`` (needs ezdxf).  The
WKB bytes are packed here with ``struct`` directly, independently of
convexrope's own writer, so that the reader is tested against the format and
not against itself.
"""

import struct
from pathlib import Path

HERE = Path(__file__).parent


def ring(e, pts, dims=2):
    out = struct.pack(e + "I", len(pts))
    for p in pts:
        out += struct.pack(e + "d" * dims, *p)
    return out


def main():
    # 1. big-endian EWKB MultiPolygon with SRID 4326 (two parts, the second
    #    with a hole); 2. little-endian ISO Polygon Z; 3. a LineString.
    be = ">"
    mp = b"\x00" + struct.pack(be + "II", 6 | 0x20000000, 4326) + struct.pack(be + "I", 2)
    mp += b"\x00" + struct.pack(be + "II", 3, 1) + ring(be, [(10, 0), (14, 0), (12, 3), (10, 0)])
    mp += b"\x00" + struct.pack(be + "II", 3, 2)
    mp += ring(be, [(20, 0), (24, 0), (24, 4), (20, 4), (20, 0)])
    mp += ring(be, [(21, 1), (22, 1), (22, 2), (21, 1)])
    le = "<"
    pz = b"\x01" + struct.pack(le + "II", 1003, 1)
    pz += ring(le, [(0, 0, 1), (4, 0, 1), (4, 4, 1), (2, 1, 1), (0, 4, 1), (0, 0, 1)], dims=3)
    ls = b"\x01" + struct.pack(le + "II", 2, 2) + struct.pack(le + "4d", 0, 0, 1, 1)
    (HERE / "parts.wkb").write_bytes(mp + pz + ls)
    (HERE / "parts.hexwkb").write_text(mp.hex().upper() + "\n" + pz.hex() + "\n")
    (HERE / "truncated.wkb").write_bytes(pz[:-12])
    (HERE / "unknown.bin").write_bytes(bytes(range(200, 256)) * 3)

    import ezdxf

    doc = ezdxf.new("R2010")
    msp = doc.modelspace()
    # a 10 x 10 square whose right side bulges out as a half circle
    msp.add_lwpolyline([(0, 0, 0, 0, 0), (10, 0, 0, 0, 1), (10, 10, 0, 0, 0), (0, 10, 0, 0, 0)],
                       format="xyseb", close=True, dxfattribs={"layer": "PARTS"})
    msp.add_polyline2d([(20, 0), (24, 0), (24, 4), (22, 1), (20, 4)], close=True,
                       dxfattribs={"layer": "PARTS"})
    msp.add_lwpolyline([(0, 20), (5, 25), (10, 20)], dxfattribs={"layer": "SKETCH"})
    msp.add_line((0, -5), (30, -5))
    doc.saveas(HERE / "parts.dxf")

    doc = ezdxf.new("R2010")
    doc.modelspace().add_lwpolyline([(0, 0), (5, 5), (10, 0)])
    doc.saveas(HERE / "open_only.dxf")

    # group code 90 (vertex count) must be an integer
    (HERE / "broken.dxf").write_text("  0\nSECTION\n  2\nENTITIES\n  0\nLWPOLYLINE\n 90\n"
                                     "abc\n 10\n1.0\n")


if __name__ == "__main__":
    main()
