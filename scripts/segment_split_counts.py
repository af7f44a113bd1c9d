#!/usr/bin/env python3
"""Under- and over-segmentation of the unlabelled path of simulated scans (docs/scan_metrics.md,
"Objects that touch"), from what `pcl_ibs dataset scans --segment-truth DIR` wrote.

usage: segment_split_counts.py DIR/manifest.json DIR/unlabelled/truth.json [more truth.json ...]

Per truth file: the true supports whose two objects each have a segment of their own (what the
relation step can score: its recall ceiling), those lost because an object's points are mostly
in another object's segment (merged: under-segmentation) or in no segment (missed); the objects
with no segment of their own (merged or missed), and the objects whose points are the majority
of two or more segments (over-segmentation: the extra segments are the fragments). 95 %
intervals: bootstrap over the scans (2000 resamples, seed 1).
"""
import json
import random
import sys


def interval(units, num, den, reps=2000):
    rng = random.Random(1)
    values = []
    for _ in range(reps):
        sample = [units[rng.randrange(len(units))] for _ in units]
        d = sum(den(u) for u in sample)
        values.append(100.0 * sum(num(u) for u in sample) / d if d else 0.0)
    values.sort()
    return values[int(0.025 * reps)], values[int(0.975 * reps) - 1]


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: segment_split_counts.py MANIFEST.json TRUTH.json [TRUTH.json ...]")
    try:
        manifest = {s["id"]: s for s in json.load(open(sys.argv[1]))["scans"]}
    except (OSError, ValueError, KeyError, TypeError) as e:
        sys.exit(f"segment_split_counts.py: cannot read manifest '{sys.argv[1]}': {e}")
    for path in sys.argv[2:]:
        try:
            truth = json.load(open(path))
            scans = truth["scans"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            sys.exit(f"segment_split_counts.py: cannot read truth '{path}': {e}")
        units = []
        for sid, entry in sorted(scans.items()):
            if sid not in manifest:
                sys.exit(f"segment_split_counts.py: scan '{sid}' of '{path}' is not in the manifest")
            seg = entry["segments"]
            holders = {}
            for _, obj in seg["object_of"].items():
                holders[obj] = holders.get(obj, 0) + 1
            labels = [o["label"] for o in manifest[sid]["objects"]]
            scored = len(entry["rests_on"])
            units.append({
                "relations": scored + seg["lost_merged"] + seg["lost_missed"],
                "scored": scored,
                "merged": seg["lost_merged"],
                "missed": seg["lost_missed"],
                "objects": len(labels),
                "no_segment": sum(1 for l in labels if holders.get(l, 0) == 0),
                "over": sum(1 for l in labels if holders.get(l, 0) >= 2),
                "fragments": len(seg["fragments"]),
            })
        if not units:
            sys.exit(f"segment_split_counts.py: '{path}' holds no scan")
        total = {k: sum(u[k] for u in units) for k in units[0]}
        refused = len(truth.get("refused", {}))
        print(f"{path}: {len(units)} scans ({refused} refused), {total['relations']} true supports, "
              f"{total['objects']} objects")
        lo, hi = interval(units, lambda u: u["scored"], lambda u: u["relations"])
        print(f"  supports with a segment pair: {total['scored']} "
              f"({100.0 * total['scored'] / total['relations']:.1f} % [{lo:.1f}, {hi:.1f}]); "
              f"lost: {total['merged']} merged, {total['missed']} missed")
        lo, hi = interval(units, lambda u: u["no_segment"], lambda u: u["objects"])
        print(f"  under-segmented (objects with no segment of their own): {total['no_segment']} "
              f"({100.0 * total['no_segment'] / total['objects']:.1f} % [{lo:.1f}, {hi:.1f}])")
        lo, hi = interval(units, lambda u: u["over"], lambda u: u["objects"])
        print(f"  over-segmented (objects in two or more segments): {total['over']} "
              f"({100.0 * total['over'] / total['objects']:.1f} % [{lo:.1f}, {hi:.1f}]); "
              f"fragments {total['fragments']}")


if __name__ == "__main__":
    main()
