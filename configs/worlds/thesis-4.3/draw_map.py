#!/usr/bin/env python3
"""Draws the office of the thesis' §4.3 scenario (Fig. 4-19): office.pgm + office.yaml.

20 m x 12 m at 0.05 m (400 x 240 cells), map origin at the lower-left corner. Re-run from any
folder: python3 configs/worlds/thesis-4.3/draw_map.py (writes beside this script).

  y 7..12  | A manager's office (x 0..7) | B boss's office (x 7..14) | K kitchen (x 14..20) |
  y 5..7   |                       corridor (robot start at (10, 6))                       |
  y 0..5   |      M meeting room (x 0..12), table x 3..9    |   lounge (x 12..20)          |
"""
import math
import os

RES = 0.05
W_M, H_M = 20.0, 12.0
W, H = int(round(W_M / RES)), int(round(H_M / RES))
FREE, OCC = 254, 0
img = [[FREE] * W for _ in range(H)]  # img[row][col], row 0 = top (highest y)


def rect(x0, y0, x1, y1):
    """Fills [x0, x1] x [y0, y1] (metres) with obstacle."""
    ix0, ix1 = max(0, math.floor(x0 / RES)), min(W - 1, math.ceil(x1 / RES) - 1)
    iy0, iy1 = max(0, math.floor(y0 / RES)), min(H - 1, math.ceil(y1 / RES) - 1)
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            img[H - 1 - iy][ix] = OCC


T = 0.075  # half wall thickness


def hwall(y, x0, x1, doors=()):
    x = x0
    for a, b in doors:
        rect(x, y - T, a, y + T)
        x = b
    rect(x, y - T, x1, y + T)


def vwall(x, y0, y1):
    rect(x - T, y0, x + T, y1)


# Outer walls.
rect(0, 0, W_M, 0.15)
rect(0, H_M - 0.15, W_M, H_M)
rect(0, 0, 0.15, H_M)
rect(W_M - 0.15, 0, W_M, H_M)
# Corridor y in [5, 7]: doors of A, B, K above and of M and the lounge below.
hwall(7.0, 0, W_M, [(5.0, 6.2), (7.8, 9.0), (15.0, 16.2)])
hwall(5.0, 0, W_M, [(10.0, 11.2), (15.0, 16.2)])
vwall(7.0, 7.0, H_M)
vwall(14.0, 7.0, H_M)
vwall(12.0, 0, 5.0)
# Furniture.
rect(2.5, 10.8, 4.5, 11.4)   # A: the manager's desk (manager sits at (3.5, 10.2) facing it)
rect(9.5, 10.8, 11.5, 11.4)  # B: the boss's desk (boss sits at (10.5, 10.2))
rect(3.0, 1.8, 9.0, 3.2)     # M: meeting table (M at (5, 3.8) north side, C at (7, 1.2) south)
rect(15.0, 11.3, 19.5, 11.85)  # K: kitchen counter (robot fetches at (17, 10.5))
rect(13.0, 0.5, 13.8, 3.5)   # lounge sofa against the wall

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "office.pgm"), "wb") as f:
    f.write(b"P5\n%d %d\n255\n" % (W, H))
    f.write(bytes(v for row in img for v in row))
with open(os.path.join(here, "office.yaml"), "w") as f:
    f.write("image: office.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
print("wrote", os.path.join(here, "office.pgm"), W, "x", H)
