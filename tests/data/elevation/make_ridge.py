#!/usr/bin/env python3
"""Writes ridge.png and ridge.r16: a 257 x 257 16-bit elevation model over 32 km (125 m spacing)
for the scenario ridge_runway.xml. The field sits in a valley at ~450 m; a ridge up to ~1700 m
runs north-south 6 km east of it (ahead on runway 09), lower hills to the west and north.
The PNG is written here, not by OSG, so that the decoder is checked against an independent writer.
Rows run north to south (an image's top row is the north edge); sample v -> min + v/65535 (max - min)
with min 300 m, max 1800 m."""
import math, struct, zlib, pathlib

SIDE, SIZE, LO, HI = 257, 32000.0, 300.0, 1800.0

def height(e, n):
    ridge = 1150.0 * math.exp(-((e - 6000.0) / 2600.0) ** 2) * (0.8 + 0.2 * math.sin(n / 2300.0))
    west = 350.0 * math.exp(-((e + 8000.0) / 3000.0) ** 2)
    north = 500.0 / (1.0 + math.exp(-(n - 9000.0) / 1500.0))
    return 450.0 + ridge + west + north

def samples():
    rows = []
    for r in range(SIDE):
        n = SIZE / 2 - r * SIZE / (SIDE - 1)
        rows.append([round((min(max(height(-SIZE / 2 + c * SIZE / (SIDE - 1), n), LO), HI) - LO) / (HI - LO) * 65535)
                     for c in range(SIDE)])
    return rows

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)

here = pathlib.Path(__file__).parent
rows = samples()
raw = b"".join(b"\0" + struct.pack(">%dH" % SIDE, *row) for row in rows)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", SIDE, SIDE, 16, 0, 0, 0, 0)) + \
      chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
(here / "ridge.png").write_bytes(png)
(here / "ridge.r16").write_bytes(b"".join(struct.pack("<%dH" % SIDE, *row) for row in rows))
