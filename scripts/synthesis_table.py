"""The table of scripts/synthesis.sh: per experiment, time per new object and the results'
validity. A result is valid when it is upright (tilt <= the limit), does not penetrate (depth and
share of samples inside within the tolerances) and the relation classifier gives its object
pairs the classes it gives the example's. Two readings of "its pairs": every pair the classifier
finds interacting in the example (strict), and the pairs the synthesis constrains (the example's
interactions in results.json: close pairs, each with its IBS). `--seeds OUT NAMES...` prints one
line per seed instead, over every OUT/synthesis*/ run (SEED=S bash scripts/synthesis.sh).
`--oracle OUT NAMES...` prints the validity by the geometric oracle (`pcl_ibs oracle`, no IBS, no
classifier) per experiment and seed, zeros shown: results that are the example's own meshes (the
example found again) counted apart, valid ones among the others and among the top 3 of those,
why the others fail, and recall (seeds with at least one valid result that is not the
example); `--oracle-totals OUT NAMES...` the same summed over the seeds, with Wilson
intervals. `--gap-rule OUT NAMES...`: the same counts for hanging results by the linking test
(the oracle's verdict) beside the earlier gap rule's (`gap_rule_valid`, kept in each verdict),
so that a run judged by either reads both ways."""
import glob
import json
import os
import statistics
import sys

THESIS_S = {"chair_under_desk": 661, "bag_on_rack": 226, "desk_chair_lamp": 661}


def classes(path):
    r = json.load(open(path))
    return {(p["reference"], p["other"]): p["class"] for p in r["relations"]}


def tally(d):
    """One experiment: (its results.json, valid by every pair, valid by the constrained pairs,
    the meshes of the results valid by the constrained pairs)."""
    r = json.load(open(f"{d}/results.json"))
    example = classes(f"{d}/example_relations.json")
    constrained = {(x["a"], x["b"]) for x in r["interactions"]}
    constrained |= {(b, a) for a, b in constrained}
    valid = valid_constrained = 0
    meshes = set()
    for res in r["results"]:
        got = classes(f"{d}/{res['scene'][:-5]}_relations.json")
        checks = res["tilt_deg"] <= r["criteria"]["upright_deg"] and \
            res["penetration_depth"] <= r["criteria"]["penetration_tolerance"] and \
            res["penetration_fraction"] <= r["criteria"]["penetration_fraction_tolerance"]
        valid += checks and all(got.get(k) == c for k, c in example.items())
        ok = checks and all(got.get(k) == c for k, c in example.items() if k in constrained)
        valid_constrained += ok
        if ok:
            meshes |= {o["mesh"].split("/")[-1] for o in res["objects"]}
    return r, valid, valid_constrained, meshes


def percent(a, b):
    return f"{a} of {b} ({100 * a / max(b, 1):.0f} %)"


def seed_runs(out):
    """seed -> directory of every OUT/synthesis*/ run; other names are not runs."""
    runs = {1: f"{out}/synthesis"} if os.path.isdir(f"{out}/synthesis") else {}
    for d in glob.glob(f"{out}/synthesis_seed*"):
        suffix = d.rsplit("_seed", 1)[1]
        if suffix.isdigit() and int(suffix) != 1:
            runs[int(suffix)] = d
    return runs


def oracle_seeds(out, name):
    """Per seed run of experiment `name`: (seed, its results.json or None without verdicts,
    the example found again, the others, the valid others, the valid among the top 3 others)."""
    for seed, d in sorted(seed_runs(out).items()):
        path = f"{d}/{name}/results.json"
        if not os.path.isdir(f"{d}/{name}"):
            continue  # this experiment was not part of that run
        r = json.load(open(path)) if os.path.isfile(path) else {"results": []}
        if r["results"] and not all("oracle" in x for x in r["results"]):
            yield seed, None, [], [], [], []
            continue
        own = [x for x in r["results"] if x["oracle"]["is_example"]]
        others = [x for x in r["results"] if not x["oracle"]["is_example"]]
        valid = [x for x in others if x["oracle"]["valid"]]
        top3 = [x for x in others[:3] if x["oracle"]["valid"]]
        yield seed, r, own, others, valid, top3


def oracle_table(out, names):
    print("| experiment | seed | results | the example found again | others | valid (oracle) | "
          "valid in the top 3 | why the others fail |")
    print("|---|---|---|---|---|---|---|---|")
    recall = {name: [0, 0] for name in names}  # seeds with a valid novel result, seeds run
    for name in names:
        for seed, r, own, others, valid, top3 in oracle_seeds(out, name):
            recall[name][1] += 1
            if r is None:
                print(f"| {name} | {seed} | (no oracle verdicts: run pcl_ibs oracle) | | | | | |")
                continue
            why = {}
            for x in others:
                for p in x["oracle"]["pairs"]:
                    if not p["valid"]:
                        key = f"{p['a']}-{p['b']}: {p['reason']}"
                        why[key] = why.get(key, 0) + 1
            own_valid = sum(x["oracle"]["valid"] for x in own)
            recall[name][0] += bool(valid)
            print(f"| {name} | {seed} | {len(r['results'])} | {len(own)} ({own_valid} valid) | "
                  f"{len(others)} | {len(valid)} | {len(top3)} of {min(3, len(others))} | "
                  f"{'; '.join(f'{k} ({n})' for k, n in sorted(why.items())) or '-'} |")
    print("\n| experiment | recall: seeds with a valid result that is not the example |")
    print("|---|---|")
    for name, (hit, runs) in recall.items():
        print(f"| {name} | {percent(hit, runs)} |")


def wilson(k, n, z=1.96):
    """The 95 % Wilson score interval of k successes in n, in percent."""
    if n == 0:
        return "-"
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * (p * (1 - p) / n + z * z / (4 * n * n)) ** 0.5 / (1 + z * z / n)
    return f"{100 * max(0, centre - half):.0f}-{100 * min(1, centre + half):.0f} %"


def oracle_totals(out, names):
    """One line per experiment over all its seed runs, and one for all of them: the others
    valid, the valid among each seed's top 3 others, recall (seeds with a valid other), each
    with its Wilson interval; seeds without a result count in recall, not in the top 3."""
    print("| experiment | seeds | others | valid (oracle) | valid in the top 3 | recall |")
    print("|---|---|---|---|---|---|")
    total = [0] * 7
    for name in names:
        seeds, n_others, n_valid, n_top, top, hit = [], 0, 0, 0, 0, 0
        for seed, r, _, others, valid, top3 in oracle_seeds(out, name):
            if r is None:
                sys.exit(f"{name} seed {seed}: no oracle verdicts (run pcl_ibs oracle)")
            seeds.append(seed)
            n_others += len(others)
            n_valid += len(valid)
            n_top += min(3, len(others))
            top += len(top3)
            hit += bool(valid)
        span = f"{min(seeds)}-{max(seeds)}" if seeds else "-"
        print(f"| {name} | {span} | {n_others} | {n_valid} | {top} of {n_top} "
              f"({wilson(top, n_top)}) | {hit} of {len(seeds)} ({wilson(hit, len(seeds))}) |")
        for i, v in enumerate([len(seeds), n_others, n_valid, n_top, top, hit]):
            total[i] += v
    print(f"| **all** | | {total[1]} | {total[2]} | **{total[4]} of {total[3]} "
          f"({wilson(total[4], total[3])})** | {total[5]} of {total[0]} "
          f"({wilson(total[5], total[0])}) |")


HANGING_REASONS = {"handle not round the peg", "no peg in the handle's reach",
                   "centre of mass not below the peg"}


def gap_rule_valid(result):
    """The result by the earlier gap rule: every pair valid, a hanging pair's relation by
    gap_rule_valid instead (its floor and penetration checks as the oracle's)."""
    for p in result["oracle"]["pairs"]:
        if "gap_rule_valid" not in p:
            if not p["valid"]:
                return False
        elif not ((p["valid"] or p["reason"] in HANGING_REASONS) and p["gap_rule_valid"]):
            return False
    return True


def gap_rule_table(out, names):
    print("| experiment | seed | results (the example found again) | others: valid by linking, "
          "top 3 | by the gap rule, top 3 |")
    print("|---|---|---|---|---|")
    for name in names:
        for seed, d in sorted(seed_runs(out).items()):
            path = f"{d}/{name}/results.json"
            if not os.path.isdir(f"{d}/{name}"):
                continue
            r = json.load(open(path)) if os.path.isfile(path) else {"results": []}
            own = [x for x in r["results"] if x["oracle"]["is_example"]]
            others = [x for x in r["results"] if not x["oracle"]["is_example"]]
            link = [x["oracle"]["valid"] for x in others]
            gap = [gap_rule_valid(x) for x in others]
            print(f"| {name} | {seed} | {len(r['results'])} ({len(own)}) | {sum(link)} of "
                  f"{len(others)}, {sum(link[:3])} of {min(3, len(others))} | {sum(gap)} of "
                  f"{len(others)}, {sum(gap[:3])} of {min(3, len(others))} |")


if sys.argv[1] == "--gap-rule":  # synthesis_table.py --gap-rule OUT NAMES...
    gap_rule_table(sys.argv[2], sys.argv[3:])
    sys.exit(0)

if sys.argv[1] == "--oracle":  # synthesis_table.py --oracle OUT NAMES...
    oracle_table(sys.argv[2], sys.argv[3:])
    sys.exit(0)

if sys.argv[1] == "--oracle-totals":  # synthesis_table.py --oracle-totals OUT NAMES...
    oracle_totals(sys.argv[2], sys.argv[3:])
    sys.exit(0)

if sys.argv[1] == "--seeds":  # synthesis_table.py --seeds OUT NAMES... : one line per seed
    out, names = sys.argv[2], sys.argv[3:]
    print("| seed | results | valid, every pair | valid, constrained pairs | meshes in valid results |")
    print("|---|---|---|---|---|")
    for seed, d in sorted(seed_runs(out).items()):
        if not all(os.path.isfile(f"{d}/{name}/results.json") for name in names):
            print(f"| {seed} | (incomplete run: {d}) | | | |")
            continue
        n = v = vc = 0
        meshes = set()
        for name in names:
            r, a, b, m = tally(f"{d}/{name}")
            n, v, vc, meshes = n + len(r["results"]), v + a, vc + b, meshes | m
        print(f"| {seed} | {n} | {percent(v, n)} | {percent(vc, n)} | {len(meshes)} |")
    sys.exit(0)

root, names = sys.argv[1], sys.argv[2:]
print("| experiment | new meshes | fits kept | valid combinations | top results | "
      "time per object, median (max) | thesis | valid, every pair | valid, constrained pairs |")
print("|---|---|---|---|---|---|---|---|---|")
totals = [0, 0, 0]
for name in names:
    r, valid, valid_constrained, _ = tally(f"{root}/{name}")
    per = list(r["timings_ms"]["per_object"].values())
    fits = r["fits"]
    n = len(r["results"])
    print(f"| {name} | {len(per)} | {sum(f['accepted'] for f in fits)} of {len(fits)} | "
          f"{r['valid_combinations']} | {n} | {statistics.median(per) / 1000:.2f} s "
          f"({max(per) / 1000:.2f} s) | {THESIS_S[name]} s | {valid} of {n} | "
          f"{valid_constrained} of {n} |")
    totals = [totals[0] + valid, totals[1] + valid_constrained, totals[2] + n]
print(f"\nall experiments: {percent(totals[0], totals[2])} valid by every pair, "
      f"{percent(totals[1], totals[2])} by the constrained pairs")
