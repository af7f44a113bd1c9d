#!/usr/bin/env python3
"""The table of `pcl_ibs classify scans` over several runs' --output JSON (chunks of one scan set
run apart, e.g. scans 0-29 and 30-99 of a simulated seed): every row's TP / FP / FN summed over
the scans, precision, recall and F1 with 95 % percentile bootstrap intervals over scans (2,000
draws, as relation_metrics.h; Python's generator, so an interval's last digit may differ from
the C++ table's on the same scans).

  scan_runs_table.py RUN.json... [--from I] [--to J]   # scans whose name ends in an index I..J
"""
import argparse
import json
import random
import re
import sys


def metrics(c):
    tp, fp, fn = c
    p = tp / (tp + fp) if tp + fp else float('nan')
    r = tp / (tp + fn) if tp + fn else float('nan')
    f = 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else float('nan')
    return p, r, f


def quantile(v, q):
    # Linear between order statistics, as relation_metrics.cpp's quantile.
    x = q * (len(v) - 1)
    lo = int(x)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (x - lo) * (v[hi] - v[lo])


def interval(units, m, draws=2000, seed=1):
    rng = random.Random(seed)
    vals = []
    for _ in range(draws):
        s = [0, 0, 0]
        for _ in units:
            u = units[rng.randrange(len(units))]
            s = [a + b for a, b in zip(s, u)]
        v = metrics(s)[m]
        if v == v:
            vals.append(v)
    if 2 * len(vals) < draws:
        return float('nan'), float('nan')
    vals.sort()
    return quantile(vals, 0.025), quantile(vals, 0.975)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--from', dest='first', type=int, default=None)
    ap.add_argument('--to', dest='last', type=int, default=None)
    a = ap.parse_args()
    scans, rows = {}, []
    for path in a.runs:
        try:
            run = json.load(open(path))
        except (OSError, ValueError) as e:
            sys.exit('scan_runs_table: cannot read %s (%s)' % (path, e))
        # The C++ table's row order where the run holds it.
        rows += [t['method'] for t in run.get('table', []) if t['method'] not in rows]
        for s in run.get('scans', []):
            m = re.search(r'(\d+)\D*$', s['scan'])
            i = int(m.group(1)) if m else None
            if (a.first is not None and (i is None or i < a.first)) or \
               (a.last is not None and (i is None or i > a.last)):
                continue
            if s['scan'] in scans:
                sys.exit('scan_runs_table: scan %s is in two runs' % s['scan'])
            scans[s['scan']] = s
            rows += [r for r in s['scores'] if r not in rows]
    if not scans:
        sys.exit('scan_runs_table: no scan in the runs (or the range)')
    print('%d scans' % len(scans))
    print('| row | TP | FP | FN | precision % | recall % | F1 % |\n|---|---|---|---|---|---|---|')
    for row in rows:
        units = [(s['scores'][row]['true_positives'], s['scores'][row]['false_positives'],
                  s['scores'][row]['false_negatives']) for s in scans.values()]
        total = [sum(u[k] for u in units) for k in range(3)]
        cells = []
        for m, v in enumerate(metrics(total)):
            lo, hi = interval(units, m)
            cells.append('%.1f [%.1f, %.1f]' % (100 * v, 100 * lo, 100 * hi))
        print('| %s | %d | %d | %d | %s |' % (row, *total, ' | '.join(cells)))


if __name__ == '__main__':
    main()
