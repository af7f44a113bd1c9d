#!/usr/bin/env python3
"""Diagnosis only, not the oracle and not the method (docs/synthesis.md, issue 22's tenth pass):
can the shipped backpack (backpack_0.obj, z up, two straps sewn to its body's top across its
long axis x, at |x| 0.126-0.208 of its units) hang upright through one strap on the shipped mug
rack's peg (simple_rack.obj: rising 50 degrees, radius 9.5 mm, 16 cm long from the surface of a
2.54 cm post), clear of peg and post, at a given scale? `python3 scripts/strap_peg_fit_check.py
SCALE...` (metres per backpack unit; the synthesis fits it at 0.13-0.33).

Exhaustive on a grid, in the backpack's frame (upright: its z is up): the peg's yaw to the long
axis (0-90 degrees by 15, rising either way along it), the point where the peg's axis crosses
the strap's middle plane (x = 0.167; the point inside the strap's hole: closer to the hole's
centre (0, 0.2) than the strap and body round it), and how far along the
peg that crossing is (every 2 cm, at least 1 cm from the tip). A placement is clear when no
surface sample of the backpack (about 0.03 units apart) is within the peg's radius of its axis
segment or within the post's radius of the post's vertical axis. Prints per scale how many
placements are clear, and the first clear one."""
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hanging_drop_check import load_obj, sample  # noqa: E402
from strap_hole_check import BINS, HOLE_C, hole_profile  # noqa: E402

BACKPACK = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                        '../../shared/data/meshes/hanging/backpack_0.obj')
RISE, PEG_R, PEG_LEN, POST_R = math.radians(50.0), 0.0095, 0.16, 0.0254
STRAP_X = 0.167


def in_hole(rad, y, z, margin):
    a = math.atan2(z - HOLE_C[1], y - HOLE_C[0])
    return math.hypot(y - HOLE_C[0], z - HOLE_C[1]) + margin < rad[int((a + math.pi) / (2 * math.pi) * BINS) % BINS]


def clear_of(bag, a, d, length, radius, post):
    """No sample within `radius` of the peg's axis (a + t d, t in [0, length]) nor within `post`
    of the post's (vertical through a)."""
    for p in bag:
        w = (p[0] - a[0], p[1] - a[1], p[2] - a[2])
        if w[0] * w[0] + w[1] * w[1] < post * post:
            return False
        t = min(length, max(0.0, w[0] * d[0] + w[1] * d[1] + w[2] * d[2]))
        q = (w[0] - t * d[0], w[1] - t * d[1], w[2] - t * d[2])
        if q[0] * q[0] + q[1] * q[1] + q[2] * q[2] < radius * radius:
            return False
    return True


def main():
    if len(sys.argv) < 2:
        sys.exit('usage: strap_peg_fit_check.py SCALE... (metres per backpack unit)')
    try:
        scales = [float(x) for x in sys.argv[1:]]
    except ValueError:
        sys.exit('strap_peg_fit_check.py: a scale is a number')
    if not all(s > 0 for s in scales):
        sys.exit('strap_peg_fit_check.py: a scale must be positive')
    v, f = load_obj(BACKPACK)
    bag = sample(v, f, 0.03, random.Random(1))
    rad = hole_profile(v)
    for s in scales:
        r, length, post = PEG_R / s, PEG_LEN / s, POST_R / s
        clear, tried, first = 0, 0, None
        for y in [i * 0.025 for i in range(-10, 11)]:
            for z in [0.1 + i * 0.015 for i in range(17)]:
                if not in_hole(rad, y, z, 0.0):
                    continue
                for yaw in range(0, 91, 15):
                    for sign in (1, -1):
                        d = (sign * math.cos(RISE) * math.cos(math.radians(yaw)),
                             math.cos(RISE) * math.sin(math.radians(yaw)), math.sin(RISE))
                        for k in range(0, 17, 2):
                            along = k * 0.01 / s
                            if along > length - 0.01 / s:
                                break
                            root = (STRAP_X - along * d[0], y - along * d[1], z - along * d[2])
                            tried += 1
                            if clear_of(bag, root, d, length, r, post):
                                clear += 1
                                first = first or (yaw, sign, round(y, 3), round(z, 3), k)
        print(f'scale {s:.3f} (backpack {0.70 * s * 100:.1f} cm tall): {clear} of {tried} placements through a strap '
              f'clear of peg and post' + (f' (the first: yaw {first[0]}, rising {"+x" if first[1] > 0 else "-x"}, '
              f'crossing y {first[2]} z {first[3]}, {first[4]} cm along the peg)' if first else ''), flush=True)


if __name__ == '__main__':
    main()
