#!/usr/bin/env python3
"""Diagnosis only, not the oracle and not the method (docs/synthesis.md, eighth pass): would a
hung object stay where a synthesis result put it? `python3 scripts/hanging_drop_check.py
RESULT.json... [--hung bag --holder rack]`. Physics without a solver: the object is held by
something going through it when, counting only the holder's surface above the object's centre
of mass (a base it stands on or a post it leans on below that does not hold it up), it cannot
be moved, without touching that surface, by its height in any direction within 60 degrees of
down (down and two rings of 6 round it, so a loop hooked past a peg's end slides off), nor up
by half its height (a strap only draped over a peg lifts off; a loop round it catches the peg
on its lower side). Touching: a sample of the object within one 2 mm cell (3 x 3 x 3 cells) of a
cell holding the holder's samples (area-uniform, 1 mm apart; the object's 3 mm apart); samples
touching before any move are left out (they are where it rests). Up is the scene's up."""
import json, math, os, random, sys


def load_obj(path):
    v, f = [], []
    try:
        lines = open(path).read().splitlines()
    except (OSError, UnicodeDecodeError) as e:
        sys.exit(f'hanging_drop_check.py: cannot read mesh {path}: {e}')
    for line in lines:
        if line.startswith('v '):
            v.append([float(x) for x in line.split()[1:4]])
        elif line.startswith('f '):
            idx = [int(x.split('/')[0]) for x in line.split()[1:]]
            idx = [i - 1 if i > 0 else len(v) + i for i in idx]
            for k in range(1, len(idx) - 1):
                f.append((idx[0], idx[k], idx[k + 1]))
    if not v or not f:
        sys.exit(f'hanging_drop_check.py: {path} is no OBJ mesh with faces')
    return v, f


def placed(scene_dir, obj, unit):
    path = obj['mesh'] if os.path.isabs(obj['mesh']) else os.path.join(scene_dir, obj['mesh'])
    v, f = load_obj(path)
    T = obj.get('transform', [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    return [[unit * (T[4 * r] * p[0] + T[4 * r + 1] * p[1] + T[4 * r + 2] * p[2] + T[4 * r + 3])
             for r in range(3)] for p in v], f


def sub(a, b): return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def norm(a): return math.sqrt(dot(a, a))


def sample(v, f, spacing, rng, keep=None):
    """Area-uniform samples about `spacing` apart (one per spacing^2 of area); `keep(tri)` picks faces."""
    out = []
    for t in f:
        a, b, c = v[t[0]], v[t[1]], v[t[2]]
        if keep and not keep(a, b, c):
            continue
        area = 0.5 * norm(cross(sub(b, a), sub(c, a)))
        n = area / spacing ** 2
        k = int(n) + (1 if rng.random() < n - int(n) else 0)
        for _ in range(k):
            r1, r2 = rng.random(), rng.random()
            s = math.sqrt(r1)
            out.append([a[i] * (1 - s) + b[i] * s * (1 - r2) + c[i] * s * r2 for i in range(3)])
    return out


def check(path, hung='bag', holder='rack'):
    try:
        scene = json.load(open(path))
    except (OSError, ValueError) as e:
        sys.exit(f'hanging_drop_check.py: {path}: {e}')
    d = os.path.dirname(path)
    objs = {o['name']: o for o in scene.get('objects', [])}
    for name in (hung, holder):
        if name not in objs or 'mesh' not in objs[name]:
            sys.exit(f"hanging_drop_check.py: {path}: no mesh object named '{name}'")
    up = scene.get('up', [0, 0, 1])
    if not isinstance(up, list) or len(up) != 3 or norm(up) == 0:
        sys.exit(f'hanging_drop_check.py: {path}: "up" is no nonzero 3-vector')
    u = [x / norm(up) for x in up]
    # The cells and spacings are metres: a scene in other units is scaled by its "unit".
    unit = float(scene.get('unit', 1.0))
    if not unit > 0:
        sys.exit(f'hanging_drop_check.py: {path}: "unit" must be positive')
    rng = random.Random(1)
    bv, bf = placed(d, objs[hung], unit)
    bag = sample(bv, bf, 0.003, rng)
    # the centre of mass: area-uniform samples' mean (as the oracle's), and the height
    com = [sum(p[i] for p in bag) / len(bag) for i in range(3)]
    hs = [dot(p, u) for p in bag]
    height = max(hs) - min(hs)
    lo = [min(p[i] for p in bag) - height for i in range(3)]
    hi = [max(p[i] for p in bag) + height for i in range(3)]
    hcom = dot(com, u)
    rv, rf = placed(d, objs[holder], unit)
    near = lambda a, b, c: all(min(a[i], b[i], c[i]) <= hi[i] and max(a[i], b[i], c[i]) >= lo[i] for i in range(3))
    rack = [p for p in sample(rv, rf, 0.001, rng, near) if dot(p, u) > hcom]
    cell = 0.002
    key = lambda p: (math.floor(p[0] / cell), math.floor(p[1] / cell), math.floor(p[2] / cell))
    occupied = set()
    for p in rack:
        k = key(p)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    occupied.add((k[0] + dx, k[1] + dy, k[2] + dz))
    free = [p for p in bag if key(p) not in occupied]

    def blocked_at(direction, reach):
        steps = int(reach / cell) + 1
        for s in range(1, steps + 1):
            t = s * cell
            for p in free:
                if key([p[0] + t * direction[0], p[1] + t * direction[1], p[2] + t * direction[2]]) in occupied:
                    return t
        return None

    e1 = cross(u, [1, 0, 0]) if abs(u[0]) < 0.9 else cross(u, [0, 1, 0])
    e1 = [x / norm(e1) for x in e1]
    e2 = cross(u, e1)
    downs = [[-x for x in u]]
    for tilt in (30, 60):
        for k in range(6):
            a, t = 2 * math.pi * k / 6, math.radians(tilt)
            downs.append([-math.cos(t) * u[i] + math.sin(t) * (math.cos(a) * e1[i] + math.sin(a) * e2[i]) for i in range(3)])
    down = [blocked_at(dd, height) for dd in downs]
    upward = blocked_at(u, 0.5 * height)
    stays = all(x is not None for x in down) and upward is not None
    return stays, down, upward, height


def main():
    args = sys.argv[1:]
    hung, holder = 'bag', 'rack'
    for flag in ('--hung', '--holder'):
        if flag in args:
            i = args.index(flag)
            if i + 1 >= len(args) or args[i + 1].startswith('--'):
                sys.exit(f'hanging_drop_check.py: {flag} needs a name')
            if flag == '--hung':
                hung = args[i + 1]
            else:
                holder = args[i + 1]
            del args[i:i + 2]
    if not args:
        sys.exit('usage: hanging_drop_check.py RESULT.json... [--hung NAME] [--holder NAME]')
    for path in args:
        if not os.path.isfile(path):
            sys.exit(f'hanging_drop_check.py: no file {path}')
        stays, down, upward, height = check(path, hung, holder)
        fmt = lambda x: 'free' if x is None else '%.0f' % (1000 * x)
        print(f"{path}: {'stays' if stays else 'falls or lifts off'} (height {1000 * height:.0f} mm; "
              f"down blocked at {fmt(down[0])} mm, 30/60 deg: {' '.join(fmt(x) for x in down[1:])}; up {fmt(upward)})")


if __name__ == '__main__':
    main()
