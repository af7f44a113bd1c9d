# Evidence for hand support labels (data/scans/mosd_cluttered_support_labels.json), not part of
# any method: reads an mOSD scan as ASCII PCD (pcl_convert_pcd_ascii_binary SCAN.pcd A.pcd 0),
# fits the table's plane (label 1) for up, and prints per object its heights above the table's
# median height and per pair X,Y the geometry a viewer can check against the colour image:
#   python3 scripts/label_audit/pair_geometry.py A.pcd 8,1 11,1 ...
# or, on the segments of an unlabelled scan (pcl_ibs segment, then converted to ASCII):
#   LABELS=as-is python3 scripts/label_audit/pair_geometry.py S.pcd 2,1 3,1 ...
import sys, os, math, collections
def load(path):
    # (label, x, y, z) of every point; the fields found by name, so an mOSD scan (label x y z
    # rgba) and what `pcl_ibs segment` writes (x y z label) both read.
    pts = []
    with open(path) as f:
        fields = []
        for line in f:
            if line.startswith('FIELDS'): fields = line.split()[1:]
            if line.startswith('DATA'): break
        il, ix, iy, iz = (fields.index(n) for n in ('label', 'x', 'y', 'z'))
        for line in f:
            v = line.split()
            pts.append((int(v[il]), float(v[ix]), float(v[iy]), float(v[iz])))
    return pts
# mOSD's labels (1-9 the table, 20-29 -> 2, ...), or as they are with LABELS=as-is (the labels
# `pcl_ibs segment` writes: 1 the table, 2, 3, ... the segments).
AS_IS = os.environ.get('LABELS') == 'as-is'
def lab(l): return l if AS_IS else (0 if l == 0 else (1 if l < 10 else l // 10))
def plane(P):
    n = len(P); c = [sum(p[i] for p in P) / n for i in range(3)]
    C = [[0.0]*3 for _ in range(3)]
    for p in P:
        d = [p[i]-c[i] for i in range(3)]
        for i in range(3):
            for j in range(3): C[i][j] += d[i]*d[j]
    # smallest eigenvector: inverse power iteration via solving with the adjugate
    def inv(M):
        a,b,c_,d,e,f,g,h,i = M[0][0],M[0][1],M[0][2],M[1][0],M[1][1],M[1][2],M[2][0],M[2][1],M[2][2]
        A=e*i-f*h; B=-(d*i-f*g); Cc=d*h-e*g; det=a*A+b*B+c_*Cc
        return [[A/det,-(b*i-c_*h)/det,(b*f-c_*e)/det],[B/det,(a*i-c_*g)/det,-(a*f-c_*d)/det],[Cc/det,-(a*h-b*g)/det,(a*e-b*d)/det]]
    Mi = inv(C); v = [0.3, -0.8, -0.5]
    for _ in range(50):
        v = [sum(Mi[r][k]*v[k] for k in range(3)) for r in range(3)]
        s = math.sqrt(sum(x*x for x in v)); v = [x/s for x in v]
    # up points from the table towards the camera side (camera at origin, looking +z)
    if sum(v[i]*(0-c[i]) for i in range(3)) < 0: v = [-x for x in v]
    return v, c
def main():
    path = sys.argv[1]; pairs = [tuple(map(int, p.split(','))) for p in sys.argv[2:]]
    pts = load(path)
    objs = collections.defaultdict(list)
    for l, x, y, z in pts:
        if l and not math.isnan(z): objs[lab(l)].append((x, y, z))
    up, c0 = plane(objs[1])
    # plan axes
    a = [1, 0, 0]; d = sum(a[i]*up[i] for i in range(3)); e1 = [a[i]-d*up[i] for i in range(3)]
    s = math.sqrt(sum(x*x for x in e1)); e1 = [x/s for x in e1]
    e2 = [up[1]*e1[2]-up[2]*e1[1], up[2]*e1[0]-up[0]*e1[2], up[0]*e1[1]-up[1]*e1[0]]
    def proj(p):
        q = [p[i]-c0[i] for i in range(3)]
        return (sum(q[i]*e1[i] for i in range(3)), sum(q[i]*e2[i] for i in range(3)), sum(q[i]*up[i] for i in range(3)))
    P = {k: [proj(p) for p in v] for k, v in objs.items()}
    th = sorted(h for _, _, h in P[1]); table_h = th[len(th)//2]
    print('up', [round(x, 3) for x in up], 'table median height', round(table_h*1000, 1), 'mm; objects', sorted(P))
    def cells(Q):
        lo, hi = {}, {}
        for u, v, h in Q:
            k = (math.floor(u/0.01), math.floor(v/0.01))
            lo[k] = min(lo.get(k, 9), h); hi[k] = max(hi.get(k, -9), h)
        return lo, hi
    C = {k: cells(v) for k, v in P.items()}
    for k, Q in sorted(P.items()):
        hs = sorted(h for _, _, h in Q)
        print(' obj %2d  n=%6d  base(2%%)=%6.1f mm  min=%6.1f  top=%6.1f  cells=%d' % (k, len(Q), hs[int(0.02*len(hs))]*1000 - table_h*1000, hs[0]*1000-table_h*1000, hs[-1]*1000-table_h*1000, len(C[k][0])))
    for X, Y in pairs:
        lx, hx = C[X]; ly, hy = C[Y]
        both = [k for k in lx if k in ly]
        hsx = sorted(h for _, _, h in P[X]); base = hsx[int(0.02*len(hsx))]
        gaps = sorted(lx[k]-hy[k] for k in both)
        contact = [k for k in both if abs(lx[k]-hy[k]) <= 0.015 and lx[k] <= base+0.02]
        # 3D closest points
        grid = collections.defaultdict(list)
        for q in P[Y]: grid[(int(q[0]//0.01), int(q[1]//0.01), int(q[2]//0.01))].append(q)
        best = 9  # stays 9 when no point of Y is within the 1 cm voxel neighbourhood
        for p in P[X]:
            k = (int(p[0]//0.01), int(p[1]//0.01), int(p[2]//0.01))
            for a in (-1, 0, 1):
                for b in (-1, 0, 1):
                    for c in (-1, 0, 1):
                        for q in grid.get((k[0]+a, k[1]+b, k[2]+c), ()):
                            dd = (p[0]-q[0])**2+(p[1]-q[1])**2+(p[2]-q[2])**2
                            if dd < best: best = dd
        # footprint of X over Y's plan bounds
        us = [u for u, _, _ in P[Y]]; vs = [v for _, v, _ in P[Y]]
        cu = sum(u for u, _, _ in P[X])/len(P[X]); cv = sum(v for _, v, _ in P[X])/len(P[X])
        print('pair %d on %d: closest 3D %s; X base above table %.1f mm; X cells %d, shared cells %d (%.0f%%), '
              'gap X.low-Y.high in shared cells: min %s med %s mm; contact cells %d; X centroid in Y bounds %s' % (
              X, Y, '%.1f mm' % (math.sqrt(best)*1000) if best < 9 else '> 10 mm', (base-table_h)*1000, len(lx), len(both), 100.0*len(both)/len(lx),
              '%.1f' % (gaps[0]*1000) if gaps else '-', '%.1f' % (gaps[len(gaps)//2]*1000) if gaps else '-', len(contact),
              min(us) <= cu <= max(us) and min(vs) <= cv <= max(vs)))
main()
