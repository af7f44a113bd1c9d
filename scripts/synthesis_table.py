"""The table of scripts/synthesis.sh: per experiment, time per new object and the results'
validity. A result is valid when it is upright (tilt <= the limit), does not penetrate (depth <=
the tolerance) and the relation classifier gives each of its object pairs the class it gives the
example's pair (the pairs the classifier finds interacting in the example)."""
import json
import statistics
import sys

THESIS_S = {"chair_under_desk": 661, "bag_on_rack": 226, "desk_chair_lamp": 661}


def classes(path):
    r = json.load(open(path))
    return {(p["reference"], p["other"]): p["class"] for p in r["relations"]}


root, names = sys.argv[1], sys.argv[2:]
print("| experiment | new meshes | fits kept | valid combinations | top results | time per object, median (max) | thesis | valid by classifier |")
print("|---|---|---|---|---|---|---|---|")
for name in names:
    d = f"{root}/{name}"
    r = json.load(open(f"{d}/results.json"))
    per = list(r["timings_ms"]["per_object"].values())
    fits = r["fits"]
    example = classes(f"{d}/example_relations.json")
    valid = 0
    for res in r["results"]:
        got = classes(f"{d}/{res['scene'][:-5]}_relations.json")
        ok = res["tilt_deg"] <= r["criteria"]["upright_deg"] and \
            res["penetration_depth"] <= r["criteria"]["penetration_tolerance"] and \
            res["penetration_fraction"] <= r["criteria"]["penetration_fraction_tolerance"] and \
            all(got.get(k) == c for k, c in example.items())
        valid += ok
    n = len(r["results"])
    print(f"| {name} | {len(per)} | {sum(f['accepted'] for f in fits)} of {len(fits)} | "
          f"{r['valid_combinations']} | {n} | {statistics.median(per) / 1000:.2f} s "
          f"({max(per) / 1000:.2f} s) | {THESIS_S[name]} s | {valid} of {n} "
          f"({100 * valid / max(n, 1):.0f} %) |")
