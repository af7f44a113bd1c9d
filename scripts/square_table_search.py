#!/usr/bin/env python3
"""Every chair placement round the household square table, as a folder `pcl_ibs oracle` judges.

Issue 22, eighth pass (docs/synthesis.md): is any placement of the household chairs tucked under
homedecor_table_small_square valid by the oracle? Writes OUT/scene_NNNN.json and OUT/results.json
(the example: data/scenes/chair_under_desk.json) for the table at scales 0.75 and 0.9 and each
chair at its fitted scale, all on the example's floor, facing each side of the table (yaw +-30
degrees, +-15 % of the side off centre) or each corner (yaw +-10, +-8 %), from well under the top
to clear of it. Then:
  pcl_ibs oracle OUT --relation chair,desk=tucked_under
usage: python3 scripts/square_table_search.py OUT side|corner
"""
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HH = os.path.join(ROOT, "..", "shared", "data", "meshes", "household")
FLOOR = -0.76  # the example desk's lowest point (y up)


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat4(r, s, t):
    return [r[0][0] * s, r[0][1] * s, r[0][2] * s, t[0], r[1][0] * s, r[1][1] * s, r[1][2] * s,
            t[1], r[2][0] * s, r[2][1] * s, r[2][2] * s, t[2], 0, 0, 0, 1]


# Each chair's own frame to y up with its front toward -z; its lowest point at -0.5 (own units);
# its scale as the synthesis fits it (dev seeds 11-25: 0.75-0.77 and 0.61).
CHAIRS = {
    "kitchen": ("homedecor_kitchen_chair.obj", [[0, -1, 0], [0, 0, 1], [-1, 0, 0]], 0.76),
    "office": ("homedecor_office_chair_basic.obj", [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 0.61),
}


def main():
    if len(sys.argv) != 3 or sys.argv[2] not in ("side", "corner"):
        sys.exit("usage: square_table_search.py OUT side|corner")
    out, mode = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    side = mode == "side"
    yaws, laterals = ((-30, 0, 30), (-0.15, 0.0, 0.15)) if side else ((-10, 0, 10), (-0.08, 0.0, 0.08))
    results = []
    for ts in (0.75, 0.9):
        table = mat4(rot_y(0), ts, [0, FLOOR + 0.5 * ts, 0])
        for name, (mesh, base, cs) in CHAIRS.items():
            for k in range(4):
                phi = k * math.pi / 2 + (0 if side else math.pi / 4)  # table centre -> chair
                for yaw in yaws:
                    for lateral in laterals:
                        for step in range(9 if side else 12):
                            # the chair's centre from the table's: its seat's front from about
                            # 20 cm under the top's edge (side) or corner to clear of it
                            d = (0.5 * ts + 0.05 + 0.05 * step) if side else (0.7071 * ts + 0.03 * step)
                            r = mul(rot_y(phi + math.radians(yaw)), base)
                            dx, dz = math.sin(phi), math.cos(phi)
                            t = [dx * d + dz * lateral * ts, FLOOR + 0.5 * cs, dz * d - dx * lateral * ts]
                            objects = [
                                {"name": "desk", "mesh": os.path.join(HH, "homedecor_table_small_square.obj"),
                                 "transform": table},
                                {"name": "chair", "mesh": os.path.join(HH, mesh), "transform": mat4(r, cs, t)}]
                            scene = "scene_%04d.json" % (len(results) + 1)
                            with open(os.path.join(out, scene), "w") as f:
                                json.dump({"up": [0, 1, 0], "unit": 1.0, "objects": objects}, f)
                            results.append({"scene": scene, "objects": objects, "rank": len(results) + 1,
                                            "placement": {"table_scale": ts, "chair": name, "side": k,
                                                          "yaw": yaw, "lateral": lateral, "distance": d}})
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump({"example": os.path.join(ROOT, "data", "scenes", "chair_under_desk.json"),
                   "results": results}, f)
    print(len(results), "placements in", out)


if __name__ == "__main__":
    main()
