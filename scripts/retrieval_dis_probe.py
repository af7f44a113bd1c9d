#!/usr/bin/env python3
"""Is the DIS baseline strong because of metres? (docs/hierarchy_and_retrieval.md, eighth pass)

  python3 scripts/retrieval_dis_probe.py INDEX.sqlite ROLES.json [dis] [disn] [box]

Reads an index of `pcl_ibs index add` and re-ranks it the way `pcl_ibs retrieval report` ranks
the baselines (depth-1 profiles, eq. 4.8's sum of s_sr^16 over max self-kernel, each number's
|x1 - x2| over its spread in the database), then prints precision at 50 % recall, mean over
roles and per role (the report's criterion). `dis` and `box` reproduce the report's DIS and BOX
rows (seed 173: 0.577 and 0.743, as the report). `disn` is DIS's two numbers divided by the
pair's mean box diagonal (the index's dis_signed, absolute values): the same relation at
another size gives the same numbers, so what DIS retrieves beyond `disn` comes from sizes in
metres. A diagnostic of the test data, not a measure of the library (slow: pure Python).
"""
import json, sqlite3, struct, sys

if len(sys.argv) < 3 or any(k not in ("dis", "disn", "box") for k in sys.argv[3:]):
    sys.exit("usage: retrieval_dis_probe.py INDEX.sqlite ROLES.json [dis] [disn] [box]")
db, roles_path = sys.argv[1], sys.argv[2]
P = 16.0
try:
    con = sqlite3.connect("file:%s?mode=ro" % db, uri=True)
    con.execute("select 1 from relations limit 1")
except sqlite3.Error as e:
    sys.exit("retrieval_dis_probe.py: '%s' is not a pcl_ibs index (%s)" % (db, e))
roles = json.load(open(roles_path))["scenes"]
scenes = {i: n for i, n in con.execute("select id, name from scenes")}
def floats(b):
    return list(struct.unpack("<%df" % (len(b) // 4), b)) if b else []
rel = {}
for s, pos, dis, box, dsg in con.execute("select scene, position, dis, box, dis_signed from relations"):
    rel[(s, pos)] = {"dis": floats(dis), "box": floats(box), "disn": [abs(x) for x in floats(dsg)]}
objs = []  # (scene, position, name, [relation keys at depth 0])
prof = {}
for s, o, d, p, r in con.execute("select scene, object, depth, position, relation from profiles order by scene, object, depth, position"):
    if d == 0:
        prof.setdefault((s, o), []).append((s, r))
for s, pos, name in con.execute("select scene, position, name from objects order by scene, position"):
    objs.append((s, pos, name, prof.get((s, pos), [])))

def ranges(key):
    vals = [v[key] for v in rel.values() if len(v[key])]
    return [max(c) - min(c) for c in zip(*vals)]

def measure(key):
    rg = ranges(key)
    def ssr(a, b):
        if len(a) == 0 or len(b) == 0:
            return 0.0
        d = sum(min(1.0, abs(x - y) / r) for x, y, r in zip(a, b, rg) if r > 0) / len(rg)
        return max(0.0, 1.0 - d)
    feats = [[rel[k][key] for k in o[3]] for o in objs]
    def K(f1, f2):
        return sum(ssr(a, b) ** P for a in f1 for b in f2)
    self_k = [K(f, f) for f in feats]
    n = len(objs)
    S = [[0.0] * n for _ in range(n)]
    for i in range(n):
        for j in range(n):
            if i != j and feats[i] and feats[j]:
                norm = max(self_k[i], self_k[j])
                S[i][j] = K(feats[i], feats[j]) / norm if norm > 0 else 0.0
    return S

def evaluate(S):
    role = [roles.get(scenes[o[0]], {}).get(o[2], "") for o in objs]
    per_role = {}
    n = len(objs)
    for q in range(n):
        if not role[q]:
            continue
        total = sum(1 for j in range(n) if j != q and role[j] == role[q])
        if total == 0:
            continue
        order = sorted((j for j in range(n) if j != q), key=lambda j: -S[q][j])  # stable: db order
        hits, best = 0, 0.0
        prec = []
        for k, j in enumerate(order):
            hits += role[j] == role[q]
            if hits / total >= 0.5 - 1e-12:
                best = max(best, hits / (k + 1))
        per_role.setdefault(role[q], []).append(best)
    means = {r: sum(v) / len(v) for r, v in per_role.items()}
    return sum(means.values()) / len(means), means

for key in sys.argv[3:] or ["dis", "disn", "box"]:
    mean, per = evaluate(measure(key))
    print("%-5s mean %.3f  " % (key, mean) + " ".join("%s:%.2f" % kv for kv in sorted(per.items())))
