#!/usr/bin/env python3
# Prints a folder of scripts/cli_outputs.sh runs with timings blanked: JSON keys about time dropped,
# "N ms" and "N.N s" in text made "T", progress-bar lines dropped, other files as their SHA-256.
import hashlib, json, os, re, sys
TIME = re.compile(r'(^|_)(ms|milliseconds|seconds|timings?|time|timings_ms|elapsed|total_ms|build_ms|cast_ms|transform_ms|sample_ms|ibs_ms|segment_ms|load_ms|describe_ms|hierarchy_ms)($|_)')
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if not TIME.search(k)}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
def text(s):
    s = '\n'.join(l for l in s.split('\n') if not re.search(r'\d+% \d+/\d+', l))
    s = re.sub(r' *\d+(\.\d+)? ?ms\b', ' T ms', s)
    s = re.sub(r'\d+(\.\d+)? s\b', 'T s', s)
    s = re.sub(r'\d+(\.\d+)?s\b', 'Ts', s)
    return s
root = sys.argv[1]
for dp, dn, fn in sorted(os.walk(root)):
    dn.sort()
    for f in sorted(fn):
        p = os.path.join(dp, f); rel = os.path.relpath(p, root)
        data = open(p, 'rb').read()
        if f.endswith('.json') or f == 'stdout':
            try:
                print(rel, json.dumps(strip(json.loads(data)), sort_keys=True)); continue
            except Exception: pass
        if f in ('stdout', 'stderr', 'rc') or f.endswith('.md'):
            print(rel, text(data.decode('utf-8', 'replace')))
        else:
            print(rel, hashlib.sha256(data).hexdigest())
