#!/usr/bin/env python3
"""Diagnosis only (docs/synthesis.md, fifth pass; `python3 scripts/hanging_link_check.py DIR...`, DIR a
synthesize output of bag_on_rack_generated) (not the oracle, not the method): for generated bags and racks, is a peg
through the handle's hole? The handle is the bag's torus component (its core circle fitted:
centre, plane normal, major radius; hole = major - minor); each rack peg is a non-vertical
cylinder component (its axis segment). Linked = a peg's axis segment crosses the torus plane at
a point nearer the core centre than the hole radius."""
import json, os, sys, glob, math

def load_obj(path):
    v, f = [], []
    for line in open(path):
        if line.startswith('v '): v.append([float(x) for x in line.split()[1:4]])
        elif line.startswith('f '): f.append([int(x.split('/')[0]) - 1 for x in line.split()[1:]])
    return v, f

def components(n, f):
    parent = list(range(n))
    def find(a):
        while parent[a] != a: parent[a] = parent[parent[a]]; a = parent[a]
        return a
    for face in f:
        for a in face[1:]:
            ra, rb = find(face[0]), find(a)
            if ra != rb: parent[ra] = rb
    comps = {}
    for i in range(n): comps.setdefault(find(i), []).append(i)
    return list(comps.values())

def sub(a, b): return [a[i] - b[i] for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def norm(a): return math.sqrt(dot(a, a))
def scale(a, s): return [x * s for x in a]
def add(a, b): return [a[i] + b[i] for i in range(3)]

def eig3(C):  # Jacobi, symmetric 3x3: (values ascending, vectors as columns list)
    A = [row[:] for row in C]; V = [[1.0 if i == j else 0.0 for j in range(3)] for i in range(3)]
    for _ in range(50):
        p, q = max(((0, 1), (0, 2), (1, 2)), key=lambda t: abs(A[t[0]][t[1]]))
        if abs(A[p][q]) < 1e-15: break
        th = 0.5 * math.atan2(2 * A[p][q], A[q][q] - A[p][p]); c, s = math.cos(th), math.sin(th)
        for k in range(3):
            akp, akq = A[k][p], A[k][q]; A[k][p], A[k][q] = c * akp - s * akq, s * akp + c * akq
        for k in range(3):
            apk, aqk = A[p][k], A[q][k]; A[p][k], A[q][k] = c * apk - s * aqk, s * apk + c * aqk
        for k in range(3):
            vkp, vkq = V[k][p], V[k][q]; V[k][p], V[k][q] = c * vkp - s * vkq, s * vkp + c * vkq
    vals = [A[i][i] for i in range(3)]; order = sorted(range(3), key=lambda i: vals[i])
    return [vals[i] for i in order], [[V[k][i] for k in range(3)] for i in order]

def pca(P):
    c = [sum(p[i] for p in P) / len(P) for i in range(3)]
    C = [[sum((p[i] - c[i]) * (p[j] - c[j]) for p in P) / len(P) for j in range(3)] for i in range(3)]
    w, e = eig3(C); return c, w, e

def placed(scene_dir, obj):
    path = obj['mesh'] if os.path.isabs(obj['mesh']) else os.path.join(scene_dir, obj['mesh'])
    v, f = load_obj(path)
    T = obj.get('transform', [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    out = [[T[4 * r] * p[0] + T[4 * r + 1] * p[1] + T[4 * r + 2] * p[2] + T[4 * r + 3] for r in range(3)] for p in v]
    return out, f

def check(rf):
    s = json.load(open(rf)); up = s.get('up', [0, 0, 1.0]); up = scale(up, 1 / norm(up))
    objs = {o['name']: o for o in s['objects']}
    bv, bf = placed(os.path.dirname(rf), objs['bag']); rv, rfc = placed(os.path.dirname(rf), objs['rack'])
    best = None
    for comp in components(len(bv), bf):
        P = [bv[i] for i in comp]
        if len(P) < 50: continue
        c, w, e = pca(P); n = e[0]
        r = [norm(sub(sub(p, c), scale(n, dot(sub(p, c), n)))) for p in P]
        m = sum(r) / len(r); sd = math.sqrt(sum((x - m) ** 2 for x in r) / len(r))
        if best is None or sd / m < best[0]: best = (sd / m, c, n, m, max(r) - m)
    _, tc, tn, major, minor = best; hole = major - minor
    hits = []
    for comp in components(len(rv), rfc):
        P = [rv[i] for i in comp]
        c, w, e = pca(P); ax = e[2]
        if abs(dot(ax, up)) > 0.95: continue
        t = [dot(sub(p, c), ax) for p in P]
        a, b = add(c, scale(ax, min(t))), add(c, scale(ax, max(t)))
        da, db = dot(sub(a, tc), tn), dot(sub(b, tc), tn)
        if da * db > 0: continue
        x = add(a, scale(sub(b, a), da / (da - db)))
        hits.append(norm(sub(x, tc)) / hole)
    h = min(hits) if hits else 9.9
    com = [sum(p[i] for p in bv) / len(bv) for i in range(3)]
    return h < 1.0, h, dot(sub(tc, com), up)

def main(d):
    res = json.load(open(os.path.join(d, 'results.json')))['results']
    n = lk = 0
    for i, r in enumerate(res):
        rf = os.path.join(d, 'result_%02d.json' % (i + 1))
        if not os.path.exists(rf): continue
        linked, h, above = check(rf); n += 1; lk += linked
        o = r.get('oracle', {}); p = o.get('pairs', [{}])[0]
        print('%s rank %d linked=%d crossing/hole=%.2f oracle=%s gap=%.0f' % (d, i + 1, linked, h, o.get('valid'), p.get('hanging_gap_deg', -1)))
    print('%s: %d of %d linked' % (d, lk, n))

if __name__ == '__main__':
    for d in sys.argv[1:]: main(d)
