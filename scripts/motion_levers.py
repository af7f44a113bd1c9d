#!/usr/bin/env python3
"""Re-scores a clip folder's cached descriptions (DIR/descriptions/*.json, written by `pcl_ibs
motion report DIR`) under variants of the retrieval that the descriptions already hold the
numbers for, to see which lever moves MULTI+PFH against POS+OBJ before building one into the
library (motion/README.md, "Retrieval levers"). A diagnosis, not the pipeline: the pipeline is
motion_retrieval.h. With the defaults (the cached keyframes, w1 = w2 = 1, V^r as cached) it prints
the mAP `motion report` prints, to the third decimal (checked on seeds 101, 102 and 6067).

Variants: --keyframe-threshold T re-selects keyframes (farthest point on d_multi, the rule of
keyframes.cpp); --keep-pair keeps both frames of the farthest pair whatever their distance (the
thesis, 5.4.1: "the first two keyframes are the two frames with the maximum distance");
--v-scale clip multiplies each frame's V^r by its raw eq. 3.1 weight over the clip's largest
(closeness kept within a clip; the cache must hold raw_weight); --w-pfh W; --contact adds each
clip's frame of largest raw weight (the body nearest the object) to its keyframes and goes on by
the farthest-point rule; --rest-fraction F leaves keyframes under F x the clip's largest raw
weight out of DTW; --pfh-scale geo|min|max scales d_PFH in MULTI+PFH by the two frames' raw
weights over their clips' largest (motion/README.md, motion36). Prints mAP per
measure with a 95 % bootstrap interval (queries resampled, 2,000 draws, seed 1), MULTI+PFH /
POS+OBJ with its paired interval (the same queries for both), per-class AP, and with --confusion
the classes of each class's 5 nearest clips.

  scripts/motion_levers.py out/motion_pooled_seed101/clips [--keyframe-threshold 0.05] ...
"""
import argparse, glob, json, math, os, random, sys
from collections import Counter, defaultdict

W = [0.5, 0.25, 0.125, 0.0625, 0.03125]


def load(folder, v_scale):
    clips = []
    paths = sorted(glob.glob(os.path.join(folder, "descriptions", "*.json")))
    if not paths:
        sys.exit("motion_levers: no descriptions in %s/descriptions (run motion report first)" % folder)
    for p in paths:
        d = json.load(open(p))
        frames = d["frames"]
        if v_scale == "clip" and any("raw_weight" not in f for f in frames):
            sys.exit("motion_levers: %s has no raw_weight (described before it was cached)" % p)
        top = max((f.get("raw_weight", 1.0) for f in frames), default=1.0) or 1.0
        fr = []
        for f in frames:
            s = f["raw_weight"] / top if v_scale == "clip" else 1.0
            fr.append({"V": [[s * x for x in lv] for lv in f["V"]], "pfh": f["pfh"][:125],
                       "pos": f["pos_obj"], "raw": f.get("raw_weight", 0.0)})
        keyset = set(d["keyframes"]["frames"])
        keys = [i for i, f in enumerate(frames) if f["frame"] in keyset]
        clips.append({"cls": d["class"], "frames": fr, "keys": keys})
    return clips


def dmulti(a, b):
    return sum(W[r] / len(a["V"][r]) *
               math.sqrt(sum((u - v) ** 2 for u, v in zip(a["V"][r], b["V"][r]))) for r in range(5))


def dpfh(a, b):
    return 0.5 * sum(abs(u - v) for u, v in zip(a["pfh"], b["pfh"]))


def dpos(a, b):
    return sum(abs(u - v) for u, v in zip(a["pos"], b["pos"]))


def grow(chosen, nearest, D, threshold):
    """The farthest-point rule: the frame farthest from the keyframes joins while beyond it."""
    while True:
        k = max(range(len(nearest)), key=lambda f: nearest[f])
        if not nearest[k] > threshold:
            return sorted(chosen)
        chosen.append(k)
        nearest[:] = [min(a, b) for a, b in zip(nearest, D[k])]


def keyframes(frames, threshold, keep_pair, contact=False):
    n = len(frames)
    D = [[dmulti(frames[i], frames[j]) if i != j else 0.0 for j in range(n)] for i in range(n)]
    far, first, second = 0.0, 0, 0
    for i in range(n):
        for j in range(i + 1, n):
            if D[i][j] > far:
                far, first, second = D[i][j], i, j
    if contact:
        # The frame of the largest raw eq. 3.1 weight (the body nearest the object) is a
        # keyframe, then the farthest-point rule from the thesis's keyframes and it.
        c = max(range(n), key=lambda f: (frames[f]["raw"], -f))
        chosen = keyframes(frames, threshold, keep_pair)
        if c not in chosen:
            chosen.append(c)
        return grow(chosen, [min(D[k][f] for k in chosen) for f in range(n)], D, threshold)
    # keep_pair as KeyframeParameters::keep_pair: two distinct frames, whatever their distance.
    if (keep_pair and first != second) or far > threshold:
        return grow([first, second], [min(a, b) for a, b in zip(D[first], D[second])], D,
                    threshold)
    return [first]


def dtw(C):
    """Mean cost per cell of the least-total path (the shortest among equal totals)."""
    n, m = len(C), len(C[0])
    D = [[0.0] * m for _ in range(n)]
    L = [[0] * m for _ in range(n)]
    for i in range(n):
        for j in range(m):
            if i == 0 and j == 0:
                D[0][0], L[0][0] = C[0][0], 1
                continue
            best = None
            for a, b in ((i - 1, j - 1), (i - 1, j), (i, j - 1)):
                if a >= 0 and b >= 0 and (best is None or D[a][b] < D[best[0]][best[1]] or (
                        D[a][b] == D[best[0]][best[1]] and L[a][b] < L[best[0]][best[1]])):
                    best = (a, b)
            D[i][j] = C[i][j] + D[best[0]][best[1]]
            L[i][j] = L[best[0]][best[1]] + 1
    return D[n - 1][m - 1] / L[n - 1][m - 1]


def matrix(clips, keys, cost):
    n = len(clips)
    M = [[0.0] * n for _ in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            A = [clips[i]["frames"][k] for k in keys[i]]
            B = [clips[j]["frames"][k] for k in keys[j]]
            M[i][j] = M[j][i] = dtw([[cost(a, b) for b in B] for a in A])
    return M


def average_precision(M, labels):
    aps = []
    for q in range(len(labels)):
        order = sorted((j for j in range(len(labels)) if j != q), key=lambda j: (M[q][j], j))
        hits, s = 0, 0.0
        for rank, j in enumerate(order, 1):
            if labels[j] == labels[q]:
                hits += 1
                s += hits / rank
        aps.append(s / hits if hits else float("nan"))
    return aps


def bootstrap(a, b=None, draws=2000):
    rng, n, out = random.Random(1), len(a), []
    for _ in range(draws):
        idx = [rng.randrange(n) for _ in range(n)]
        sa = sum(a[k] for k in idx)
        out.append(sa / n if b is None else sa / sum(b[k] for k in idx))
    out.sort()
    return out[int(0.025 * draws)], out[int(0.975 * draws) - 1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--keyframe-threshold", type=float)
    ap.add_argument("--keep-pair", action="store_true")
    ap.add_argument("--rest-fraction", type=float, default=0.0)
    ap.add_argument("--pfh-scale", choices=("none", "geo", "min", "max"), default="none")
    ap.add_argument("--contact", action="store_true",
                    help="add the frame of the largest raw weight to the keyframes")
    ap.add_argument("--v-scale", choices=("frame", "clip"), default="frame")
    ap.add_argument("--w-pfh", type=float, default=1.0)
    ap.add_argument("--confusion", action="store_true")
    o = ap.parse_args()
    clips = load(o.folder, o.v_scale)
    labels = [c["cls"] for c in clips]
    if o.keyframe_threshold is None and not o.keep_pair and o.v_scale == "frame" and not o.contact:
        keys = [c["keys"] for c in clips]
    else:
        t = 0.15 if o.keyframe_threshold is None else o.keyframe_threshold
        keys = [keyframes(c["frames"], t, o.keep_pair, o.contact) for c in clips]
    if o.rest_fraction > 0:
        # Keyframes at which the body is far from the object (raw weight under the fraction of
        # the clip's largest) left out of DTW, the clip's largest kept.
        for c, k in zip(clips, keys):
            top = max(f["raw"] for f in c["frames"])
            kept = [i for i in k if c["frames"][i]["raw"] >= o.rest_fraction * top]
            k[:] = kept or [max(k, key=lambda i: c["frames"][i]["raw"])]
    print("%d clips, %.2f keyframes a clip" % (len(clips), sum(map(len, keys)) / len(keys)))
    if o.pfh_scale != "none":
        # Each frame's share of its clip's largest raw weight: how near the body is to the
        # object; d_PFH between two frames scaled by the two shares (the IBS's shape of a body
        # far from the object describes the body, not the interaction). Keyframes unchanged.
        for c in clips:
            top = max(f["raw"] for f in c["frames"]) or 1.0
            for f in c["frames"]:
                f["s"] = f["raw"] / top
    scale = {"none": lambda a, b: 1.0, "geo": lambda a, b: math.sqrt(a["s"] * b["s"]),
             "min": lambda a, b: min(a["s"], b["s"]), "max": lambda a, b: max(a["s"], b["s"])}[o.pfh_scale]
    measures = {"multi+pfh": lambda a, b: dmulti(a, b) + o.w_pfh * scale(a, b) * dpfh(a, b), "pfh": dpfh,
                "pos+obj": dpos, "multi": dmulti}
    aps, mats = {}, {}
    for name, cost in measures.items():
        mats[name] = matrix(clips, keys, cost)
        aps[name] = average_precision(mats[name], labels)
        lo, hi = bootstrap(aps[name])
        print("%-10s mAP %.3f [%.3f, %.3f]" % (name, sum(aps[name]) / len(labels), lo, hi))
    lo, hi = bootstrap(aps["multi+pfh"], aps["pos+obj"])
    print("MULTI+PFH / POS+OBJ %.2f, paired [%.2f, %.2f]" %
          (sum(aps["multi+pfh"]) / sum(aps["pos+obj"]), lo, hi))
    classes = sorted(set(labels))
    print("%-13s" % "class" + "".join("%11s" % m for m in measures))
    for c in classes:
        idx = [i for i, l in enumerate(labels) if l == c]
        print("%-13s" % c + "".join("%11.2f" % (sum(aps[m][i] for i in idx) / len(idx))
                                     for m in measures))
    if o.confusion:
        for m in ("multi+pfh", "pos+obj"):
            print("5 nearest under %s:" % m)
            for c in classes:
                count = Counter()
                for q in (i for i, l in enumerate(labels) if l == c):
                    near = sorted((j for j in range(len(labels)) if j != q),
                                  key=lambda j: (mats[m][q][j], j))[:5]
                    count.update(labels[j] for j in near)
                print("  %-13s %s" % (c, ", ".join("%s %d" % kv for kv in count.most_common(4))))


if __name__ == "__main__":
    main()
