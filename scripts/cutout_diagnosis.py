#!/usr/bin/env python3
"""The cutout hard group of the honest benchmark, member against member (docs/relations.md,
"The cutout group, diagnosed"): for each group, the chair's height, the gap over it and the
hole's margin beyond it, and how far apart the two members' descriptor parts are (L1 between
the histograms of the chair under the solid top and under the holed top, chair as reference).

usage: scripts/cutout_diagnosis.py DATASET...   (described data sets: features.cache.json)
"""
import json
import os
import sys


def vertices(path):
    with open(path) as f:
        return [tuple(map(float, l.split()[1:4])) for l in f if l.startswith("v ")]


def bounds(v):
    return ([min(p[i] for p in v) for i in range(3)], [max(p[i] for p in v) for i in range(3)])


def l1(x, y):
    return sum(abs(a - b) for a, b in zip(x, y))


def main(datasets):
    print("| data set, group | chair height | gap / chair height | hole's margin / gap | "
          "L1 direction + distance (of 4) | L1 shape | L1 layout (of 2) | Betti b1 top / hole |")
    print("|---|---|---|---|---|---|---|---|")
    for d in datasets:
        pairs = json.load(open(os.path.join(d, "index.json")))["pairs"]
        cache = json.load(open(os.path.join(d, "features.cache.json")))["pairs"]
        groups = {}
        for f, p in pairs.items():
            if p.get("hard") == "cutout":
                groups.setdefault(p["group"], []).append(f)
        for g, members in sorted(groups.items()):
            mesh = lambda f, o: vertices(os.path.join(d, f.replace(".json", "_%s.obj" % o)))
            plate = next(f for f in members if pairs[f]["class_id"] == 7)  # chair tucked under
            chair = bounds(mesh(plate, "a"))
            # The other member with the same chair as reference object a.
            hole = next(f for f in members if f != plate and pairs[f]["class_id"] != 8
                        and bounds(mesh(f, "a")) == chair)
            top = mesh(plate, "b")
            under = sorted({round(q[2], 4) for q in top})[-2]  # the top's underside
            rim = [q for q in mesh(hole, "b") if abs(q[2] - under) < 1e-4]
            hx, hy = min(abs(q[0]) for q in rim), min(abs(q[1]) for q in rim)
            height = chair[1][2]
            gap = under - height
            margin = min(hx - chair[1][0], hy - chair[1][1])
            a, b = cache[plate], cache[hole]
            dd = l1(a["direction"], b["direction"]) + l1(a["distance"], b["distance"])
            layout = "%.2f" % l1(a["layout"], b["layout"]) if "layout" in a else "-"
            print("| %s %s | %.2f | %.2f | %.2f | %.2f | %.2f | %s | %d / %d |" % (
                os.path.basename(os.path.normpath(d)), g, height, gap / height, margin / gap, dd,
                l1(a["shape"], b["shape"]), layout, a["betti"][0], b["betti"][0]))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
