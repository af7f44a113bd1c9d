#!/usr/bin/env python3
"""Where MULTI+PFH loses against POS+OBJ on a clip folder's cached descriptions (issue 19,
motion36): keyframes per class and where they sit in the clip (the first described frame, the
last, between), and for pairs of classes (a class and its twin, e.g. pick_up / reach_past) the
terms of d_multi per level, d_PFH and POS+OBJ between clips of the same class and between the
twins, at the start and at the frame of contact (each clip's frame of largest raw eq. 3.1
weight: the body closest to the object), and the share of each DTW path's cost in cells
whose two keyframes are both a clip's first described frame (the shared standing start).
A diagnosis, not the pipeline (motion_retrieval.h).

  scripts/motion_diagnose.py out/dev/mixed_seed101/clips [--pair pick_up,reach_past]
"""
import argparse, os, statistics, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import motion_levers as L  # noqa: E402


def terms(a, b):
    return [L.W[r] / len(a["V"][r]) *
            L.math.sqrt(sum((u - v) ** 2 for u, v in zip(a["V"][r], b["V"][r]))) for r in range(5)]


def med(xs):
    return statistics.median(xs) if xs else float("nan")


def path_share(A, B, cost, first_a, first_b):
    """DTW (mean per cell) of keyframes A, B, and the share of its path's cost in start cells."""
    C = [[cost(x, y) for y in B] for x in A]
    n, m = len(C), len(C[0])
    D = [[0.0] * m for _ in range(n)]
    P = [[None] * m for _ in range(n)]
    for i in range(n):
        for j in range(m):
            if i == 0 and j == 0:
                D[0][0] = C[0][0]
                continue
            best = min(((a, b) for a, b in ((i - 1, j - 1), (i - 1, j), (i, j - 1))
                        if a >= 0 and b >= 0), key=lambda c: D[c[0]][c[1]])
            D[i][j], P[i][j] = C[i][j] + D[best[0]][best[1]], best
    cells, c = [], (n - 1, m - 1)
    while c is not None:
        cells.append(c)
        c = P[c[0]][c[1]]
    total = sum(C[i][j] for i, j in cells)
    start = sum(C[i][j] for i, j in cells if first_a[i] and first_b[j])
    return total / len(cells), (start / total if total > 0 else 0.0), len(cells)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--pair", action="append", default=[])
    o = ap.parse_args()
    clips = L.load(o.folder, "frame")
    raw = L.load(o.folder, "clip")  # only for the raw weights' place
    by = {}
    for c, r in zip(clips, raw):
        c["contact"] = max(range(len(r["frames"])), key=lambda f: sum(r["frames"][f]["V"][0]))
        by.setdefault(c["cls"], []).append(c)
    print("keyframes per clip by class (mean; share of clips whose keyframes include the first "
          "/ the last described frame; the contact frame)")
    for cls in sorted(by):
        cs = by[cls]
        n = len(cs[0]["frames"])
        print("  %-13s %.2f  first %.2f  last %.2f  contact %.2f  (contact at frame %s of %d)" % (
            cls, statistics.mean(len(c["keys"]) for c in cs),
            statistics.mean(0 in c["keys"] for c in cs),
            statistics.mean(n - 1 in c["keys"] for c in cs),
            statistics.mean(c["contact"] in c["keys"] for c in cs),
            sorted(c["contact"] for c in cs), n))
    pairs = o.pair or ["pick_up,reach_past", "sit_down,squat_beside", "lean,hands_on_box"]
    for pair in pairs:
        x, y = pair.split(",")
        print("\n%s / %s: medians over clip pairs (same class: both of %s; twins: %s x %s)" %
              (x, y, x, x, y))
        for where in ("start", "contact"):
            pick = (lambda c: c["frames"][0]) if where == "start" else \
                (lambda c: c["frames"][c["contact"]])
            for name, group in (("same", [(a, b) for i, a in enumerate(by[x]) for b in by[x][i + 1:]]),
                                ("twins", [(a, b) for a in by[x] for b in by[y]])):
                t = [terms(pick(a), pick(b)) for a, b in group]
                print("  %-7s %-5s d_multi %.4f (levels %s)  d_PFH %.3f  POS+OBJ %.2f" % (
                    where, name, med([sum(v) for v in t]),
                    " ".join("%.4f" % med([v[r] for v in t]) for r in range(5)),
                    med([L.dpfh(pick(a), pick(b)) for a, b in group]),
                    med([L.dpos(pick(a), pick(b)) for a, b in group])))
        for mname, cost in (("multi+pfh", lambda a, b: L.dmulti(a, b) + L.dpfh(a, b)),
                            ("pos+obj", L.dpos)):
            for name, group in (("same", [(a, b) for i, a in enumerate(by[x]) for b in by[x][i + 1:]]),
                                ("twins", [(a, b) for a in by[x] for b in by[y]])):
                res = [path_share([a["frames"][k] for k in a["keys"]],
                                  [b["frames"][k] for k in b["keys"]], cost,
                                  [k == 0 for k in a["keys"]], [k == 0 for k in b["keys"]])
                       for a, b in group]
                print("  DTW %-9s %-5s distance %.4f  share of cost in start-start cells %.2f  "
                      "path cells %.1f" % (mname, name, med([r[0] for r in res]),
                                           med([r[1] for r in res]),
                                           statistics.mean(r[2] for r in res)))


if __name__ == "__main__":
    main()
