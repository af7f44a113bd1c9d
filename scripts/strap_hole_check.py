#!/usr/bin/env python3
"""Diagnosis only, not the oracle and not the method (docs/synthesis.md, issue 22's tenth pass):
is anything of the holder inside a strap's hole of the shipped backpack in a synthesis result?
`python3 scripts/strap_hole_check.py RESULT.json...` (the objects named bag and rack, as the
shipped bag_on_rack example names them).

backpack_0.obj (z up) has two straps sewn to its body's top, across its long axis x at |x|
0.126-0.208 of its units; each strap with the body's top panel is a loop whose hole is the
region of the yz plane between them. The holder's surface samples (1 mm apart, scene units), taken
into the backpack's frame, are counted inside a strap's hole when their x is within that strap
and their (y, z) is closer to the hole's centre (0, 0.2) than the strap and the body round it
in that direction (the nearest of their vertices there; 72 directions), with how deep inside
the hole's rim the deepest is (scene units, printed in mm). A part through a strap has samples
as deep as its diameter (a 4.2 mm hook: 8 mm); samples a millimetre or two in are the holder
pressed into the strap's fabric from outside (the oracle's penetration depth)."""
import json
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hanging_drop_check import load_obj, placed, sample  # noqa: E402

HOLE_C, BINS = (0.0, 0.2), 72


def hole_profile(v):
    rad = [None] * BINS
    for p in v:
        if 0.125 < abs(p[0]) < 0.21 and p[2] > 0.09:
            a = math.atan2(p[2] - HOLE_C[1], p[1] - HOLE_C[0])
            k = int((a + math.pi) / (2 * math.pi) * BINS) % BINS
            d = math.hypot(p[1] - HOLE_C[0], p[2] - HOLE_C[1])
            rad[k] = d if rad[k] is None else min(rad[k], d)
    for _ in range(BINS):  # a direction without a vertex takes a neighbour's
        if all(r is not None for r in rad):
            break
        rad = [r if r is not None else next((x for x in (rad[k - 1], rad[(k + 1) % BINS]) if x is not None), None)
               for k, r in enumerate(rad)]
    return rad


def check(path, hung, holder):
    try:
        scene = json.load(open(path))
    except (OSError, ValueError) as e:
        sys.exit(f'strap_hole_check.py: {path}: {e}')
    objs = {o['name']: o for o in scene.get('objects', [])}
    for name in (hung, holder):
        if name not in objs or 'mesh' not in objs[name]:
            sys.exit(f"strap_hole_check.py: {path}: no mesh object named '{name}'")
    if os.path.basename(objs[hung]['mesh']) != 'backpack_0.obj':
        return None
    d = os.path.dirname(path)
    path_mesh = objs[hung]['mesh'] if os.path.isabs(objs[hung]['mesh']) else os.path.join(d, objs[hung]['mesh'])
    rad = hole_profile(load_obj(path_mesh)[0])
    T = objs[hung].get('transform')
    if not isinstance(T, list) or len(T) != 16:
        sys.exit(f'strap_hole_check.py: {path}: {hung} has no 4x4 transform')
    s2 = T[0] ** 2 + T[4] ** 2 + T[8] ** 2  # a similarity: the columns' squared scale

    def into(p):
        q = (p[0] - T[3], p[1] - T[7], p[2] - T[11])
        return [sum(T[4 * i + j] * q[i] for i in range(3)) / s2 for j in range(3)]

    rv, rf = placed(d, objs[holder], 1.0)
    counts, deepest = [0, 0], [0.0, 0.0]
    for p in sample(rv, rf, 0.001, random.Random(1)):
        x, y, z = into(p)
        if not (0.126 < abs(x) < 0.208 and 0.09 < z < 0.36 and abs(y) < 0.3):
            continue
        a = math.atan2(z - HOLE_C[1], y - HOLE_C[0])
        depth = rad[int((a + math.pi) / (2 * math.pi) * BINS) % BINS] - math.hypot(y - HOLE_C[0], z - HOLE_C[1])
        if depth > 0:
            counts[x > 0] += 1
            deepest[x > 0] = max(deepest[x > 0], depth * math.sqrt(s2))
    return counts, deepest


def main():
    if len(sys.argv) < 2:
        sys.exit('usage: strap_hole_check.py RESULT.json...')
    for path in sys.argv[1:]:
        if not os.path.isfile(path):
            sys.exit(f'strap_hole_check.py: no file {path}')
        found = check(path, 'bag', 'rack')
        if found is None:
            print(f'{path}: not the backpack')
            continue
        (n0, n1), (d0, d1) = found
        print(f'{path}: rack samples in the strap holes: {n0} (x < 0, the deepest {1000 * d0:.1f} mm in), '
              f'{n1} (x > 0, {1000 * d1:.1f} mm)')


if __name__ == '__main__':
    main()
