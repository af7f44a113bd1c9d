"""The table of scripts/synthesis.sh: per experiment, time per new object and the results'
validity. A result is valid when it is upright (tilt <= the limit), does not penetrate (depth and
share of samples inside within the tolerances) and the relation classifier gives its object
pairs the classes it gives the example's. Two readings of "its pairs": every pair the classifier
finds interacting in the example (strict), and the pairs the synthesis constrains (the example's
interactions in results.json: close pairs, each with its IBS)."""
import json
import statistics
import sys

THESIS_S = {"chair_under_desk": 661, "bag_on_rack": 226, "desk_chair_lamp": 661}


def classes(path):
    r = json.load(open(path))
    return {(p["reference"], p["other"]): p["class"] for p in r["relations"]}


root, names = sys.argv[1], sys.argv[2:]
print("| experiment | new meshes | fits kept | valid combinations | top results | "
      "time per object, median (max) | thesis | valid, every pair | valid, constrained pairs |")
print("|---|---|---|---|---|---|---|---|---|")
totals = [0, 0, 0]
for name in names:
    d = f"{root}/{name}"
    r = json.load(open(f"{d}/results.json"))
    per = list(r["timings_ms"]["per_object"].values())
    fits = r["fits"]
    example = classes(f"{d}/example_relations.json")
    constrained = {(x["a"], x["b"]) for x in r["interactions"]}
    constrained |= {(b, a) for a, b in constrained}
    valid = valid_constrained = 0
    for res in r["results"]:
        got = classes(f"{d}/{res['scene'][:-5]}_relations.json")
        checks = res["tilt_deg"] <= r["criteria"]["upright_deg"] and \
            res["penetration_depth"] <= r["criteria"]["penetration_tolerance"] and \
            res["penetration_fraction"] <= r["criteria"]["penetration_fraction_tolerance"]
        valid += checks and all(got.get(k) == c for k, c in example.items())
        valid_constrained += checks and all(got.get(k) == c for k, c in example.items()
                                            if k in constrained)
    n = len(r["results"])
    print(f"| {name} | {len(per)} | {sum(f['accepted'] for f in fits)} of {len(fits)} | "
          f"{r['valid_combinations']} | {n} | {statistics.median(per) / 1000:.2f} s "
          f"({max(per) / 1000:.2f} s) | {THESIS_S[name]} s | {valid} of {n} | "
          f"{valid_constrained} of {n} |")
    totals = [totals[0] + valid, totals[1] + valid_constrained, totals[2] + n]
print(f"\nall experiments: {totals[0]} of {totals[2]} valid ({100 * totals[0] / max(totals[2], 1):.0f} %) "
      f"by every pair, {totals[1]} of {totals[2]} ({100 * totals[1] / max(totals[2], 1):.0f} %) by the "
      f"constrained pairs")
