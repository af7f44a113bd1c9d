# Why the shipped row of `classify scans` is wrong on simulated scans (scripts/simulated_scans.sh):
# every false support claim and every miss of its --output JSON put in one cause by the scan's
# construction (DIR/manifest.json: how each object was placed), not by looking at the scans:
#   python3 scripts/simulated_scans_causes.py RUN.json DIR/manifest.json [SEGMENT_TRUTH.json]
# SEGMENT_TRUTH.json (the unlabelled path: DIR/unlabelled/truth.json) maps segments to objects;
# without it segment labels are the objects' (the labelled path). A claim "X rests on Y" is
#   segmentation  X or Y is a fragment or no object (unlabelled path only)
#   transitive    X rests on Z and Z (in turn) on Y: the object between them not seen
#   reversed      Y rests on X
#   touching pair X and Y were placed side by side touching (no support either way)
#   near pair     X and Y were placed 1-3 cm apart: the contact gate let a gap through
#   other         anything else (two objects on the table, not placed together)
# A miss is "contact gate" when the shipped row's gate changed that very claim of the model,
# "level rule" when the level rule did, else "model" (the classifier said another class).
import collections, json, sys

run = json.load(open(sys.argv[1]))
manifest = {s['id']: s for s in json.load(open(sys.argv[2]))['scans']}
truth = json.load(open(sys.argv[3])) if len(sys.argv) > 3 else None
segments = truth['scans'] if truth else None
refused = truth.get('refused', {}) if truth else {}


def label(name):
    # label_N (a labelled scan's objects); table and object_K (segments: label K + 1)
    if name == 'table':
        return 1
    kind, number = name.rsplit('_', 1)
    return int(number) + (1 if kind == 'object' else 0)


claims, misses = collections.Counter(), collections.Counter()
removed = {'contact gate': collections.Counter(), 'level rule': collections.Counter()}
examples = collections.defaultdict(list)
for scan in run['scans']:
    sid = scan['scan'].split('/')[-1].rsplit('.', 1)[0]
    objects = {o['label']: o for o in manifest[sid]['objects']}
    rests = {o['label']: o['rests_on'] for o in objects.values()}
    seg = segments[sid]['segments'] if segments else None
    errors = set(seg['fragments'] + seg['not_objects']) if seg else set()
    obj = (lambda s: seg['object_of'].get(str(s), 0)) if seg else (lambda s: s)

    def resting(claim):
        x, y = label(claim['reference']), label(claim['other'])
        cls = claim.get('predicted') if 'expected' not in claim else claim['expected']
        return (x, y) if cls == 'on_top_of' else (y, x)

    def cause(sx, sy):
        x, y = obj(sx), obj(sy)
        chain, z = [], rests.get(x)
        while z is not None and z != 1 and z != y and len(chain) < 8:
            chain.append(z)
            z = rests.get(z)
        if sx in errors or sy in errors:
            return 'segmentation'
        if chain and z == y:
            return 'transitive'
        if rests.get(y) == x:
            return 'reversed'
        if x in objects and objects[x].get('neighbour') == y:
            return 'touching pair' if objects[x]['placement'] == 'beside_touching' else 'near pair'
        return 'other'

    for c in scan['false_claims']:
        if c['predicted'] not in ('on_top_of', 'supports'):
            continue
        sx, sy = resting(c)
        claims[cause(sx, sy)] += 1
        examples[cause(sx, sy)].append('%s %d on %d' % (sid, sx, sy))
    # The support claims the gate and then the level rule took back that the truth does not
    # hold: what each stage saved the shipped row from.
    true = {(label(r['supported']), label(r['support'])) for r in scan['rests_on']}
    for stage, key in (('contact gate', 'contact_gated'), ('level rule', 'level_rule')):
        for g in scan.get(key, []):
            if g['from'] not in ('on_top_of', 'supports'):
                continue
            sx, sy = resting({'reference': g['reference'], 'other': g['other'],
                              'predicted': g['from']})
            if (sx, sy) not in true:
                removed[stage][cause(sx, sy)] += 1
    gated = {(g['reference'], g['other'], g['from']) for g in scan['contact_gated']}
    levelled = {(g['reference'], g['other'], g['from']) for g in scan.get('level_rule', [])}
    for m in scan['misses']:
        key = (m['reference'], m['other'], m['expected'])
        cause = 'contact gate' if key in gated else 'level rule' if key in levelled else 'model'
        misses[cause] += 1
        if cause == 'model':
            examples['missed: model'].append('%s %s %s %s (%s)' % (sid, m['reference'], m['expected'],
                                                                  m['other'], m['predicted']))

print('false support claims of the shipped row, by cause (directed relations):')
for cause in ('segmentation', 'transitive', 'reversed', 'touching pair', 'near pair', 'other'):
    print('  %-14s %4d  %s' % (cause, claims[cause], '; '.join(examples[cause][:4])))
print('  %-14s %4d' % ('all', sum(claims.values())))
for stage in ('contact gate', 'level rule'):
    print('false support claims the %s took back, by cause: %s; all %d' % (stage, ', '.join(
        '%s %d' % (c, n) for c, n in sorted(removed[stage].items())), sum(removed[stage].values())))
print('misses of the shipped row, by cause (directed relations):')
for cause in ('contact gate', 'level rule', 'model'):
    print('  %-14s %4d' % (cause, misses[cause]))
print('  %-14s %4d  %s' % ('all', sum(misses.values()), '; '.join(examples['missed: model'][:4])))
if segments:
    # The unlabelled path scores the relations between segments; a true relation whose object
    # has no segment of its own is claimed by no method and missing from that table's recall.
    lost = sum(len(segments[s]['segments']['lost_relations']) for s in segments)
    # A scan the pipeline refused loses every relation (one per object).
    lost += sum(len(manifest[s]['objects']) for s in refused)
    print('scans refused by the pipeline: %d (%s)' % (len(refused), '; '.join(
        '%s: %s' % (s, r) for s, r in sorted(refused.items()))))
    merged = sum(segments[s]['segments']['lost_merged'] for s in segments)
    for method in ('model', 'all on the table', 'height rule'):
        tp = sum(s['scores'][method]['true_positives'] for s in run['scans'])
        fn = sum(s['scores'][method]['false_negatives'] for s in run['scans'])
        print('%s: recall over every constructed relation (the %d with no segment pair, %d of '
              'them merged, counted missed): %d / %d = %.1f %%' % (
                  method, lost, merged, tp, tp + fn + 2 * lost, 100.0 * tp / (tp + fn + 2 * lost)))
