"""The unit guess of `pcl_ibs synthesize --size real` on generated shapes, against their
manifest's unit (issue 22, ninth pass, docs/synthesis.md).

    python3 scripts/unit_guess_table.py DIR...   # DIR: `pcl_ibs dataset furniture --output DIR`

Each shape is offered for the example object of its kind in scripts/synthesis.sh (desk and chair
of chair_under_desk.json, lamp of desk_chair_lamp.json, rack and bag of bag_on_rack.json). Two
rules: the one before the ninth pass (the example object's bounding-box diagonal over the
shape's, snapped in log scale to the nearest of mm, cm, inch, dm, foot, m) and the one now
(nominalScale in synthesis/src/object_fitting.cpp: the heights along each one's up, snapped to
the nearest of mm, cm, m; test_nominal_scale asserts it on seeds 1-20). One line per set: its
shapes, how many each rule reads right and which it reads wrong."""
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BEFORE = {0.001: "mm", 0.01: "cm", 0.0254: "in", 0.1: "dm", 0.3048: "ft", 1.0: "m"}
NOW = [0.001, 0.01, 1.0]
ROLES = {"desk": ("chair_under_desk.json", "desk"), "chair": ("chair_under_desk.json", "chair"),
         "lamp": ("desk_chair_lamp.json", "lamp"), "rack": ("bag_on_rack.json", "rack"),
         "bag": ("bag_on_rack.json", "bag")}


def vertices(path):
    return [[float(x) for x in line.split()[1:4]] for line in open(path) if line.startswith("v ")]


def placed(points, t):
    return [[sum(t[4 * i + j] * p[j] for j in range(3)) + t[4 * i + 3] for i in range(3)]
            for p in points]


def diagonal(points):
    return math.sqrt(sum((max(p[i] for p in points) - min(p[i] for p in points)) ** 2
                         for i in range(3)))


def height(points, up):
    n = math.sqrt(sum(u * u for u in up))
    h = [sum(a * b / n for a, b in zip(p, up)) for p in points]
    return max(h) - min(h)


def example(scene_file, name):
    path = os.path.join(ROOT, "data", "scenes", scene_file)
    scene = json.load(open(path))
    for o in scene["objects"]:
        if o["name"] == name:
            points = vertices(os.path.join(os.path.dirname(path), o["mesh"]))
            if "transform" in o:
                points = placed(points, o["transform"])
            return diagonal(points), height(points, scene["up"])
    sys.exit(f"unit_guess_table.py: no object '{name}' in {path}")


def nearest(ratio, units):
    return min(units, key=lambda u: abs(math.log(ratio / u)))


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: python3 scripts/unit_guess_table.py DIR... (sets of pcl_ibs dataset furniture)")
    for d in sys.argv[1:]:
        if not os.path.isfile(os.path.join(d, "manifest.json")):
            sys.exit(f"unit_guess_table.py: {os.path.join(d, 'manifest.json')} is missing")
    examples = {kind: example(*where) for kind, where in ROLES.items()}
    print("| set | shapes | before (diagonals, 6 units): right | wrong (true -> guess) | now "
          "(heights, mm/cm/m): right | wrong |")
    print("|---|---|---|---|---|---|")
    totals = [0, 0, 0]
    for d in sys.argv[1:]:
        manifest = os.path.join(d, "manifest.json")
        wrong_before, wrong_now, n = [], [], 0
        for s in json.load(open(manifest))["shapes"]:
            points = vertices(os.path.join(d, s["file"]))
            ex_diagonal, ex_height = examples[s["kind"]]
            unit = s["metres_per_unit"]
            before = nearest(ex_diagonal / diagonal(points), list(BEFORE))
            now = nearest(ex_height / height(points, s["up"]), NOW)
            if before != unit:
                wrong_before.append(f"{s['name']} {BEFORE[unit]}->{BEFORE[before]}")
            if now != unit:
                wrong_now.append(f"{s['name']} {BEFORE[unit]}->{BEFORE[now]}")
            n += 1
        totals = [totals[0] + n, totals[1] + n - len(wrong_before), totals[2] + n - len(wrong_now)]
        print(f"| {os.path.basename(os.path.normpath(d))} | {n} | {n - len(wrong_before)} | "
              f"{', '.join(wrong_before) or '-'} | {n - len(wrong_now)} | {', '.join(wrong_now) or '-'} |")
    print(f"| all | {totals[0]} | {totals[1]} | | {totals[2]} | |")


if __name__ == "__main__":
    main()
