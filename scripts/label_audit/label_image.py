# Evidence for hand support labels, not part of any method: the scan's colour image (the organized
# cloud's RGB) with each object's label drawn at its pixel centroid, the objects named after the
# output dimmed around and outlined (CROP=x0,y0,x1,y1 also writes a 2x crop):
#   python3 scripts/label_audit/label_image.py A.pcd OUT.png [LABEL...]
# A.pcd is ASCII (pcl_convert_pcd_ascii_binary SCAN.pcd A.pcd 0): an mOSD scan (label x y z rgba,
# its labels read as mOSD's: 1-9 the table, 20-29 -> 2, ...), or an unlabelled scan (x y z rgb)
# with SEGMENTS=S.pcd, the ASCII form of what `pcl_ibs segment` wrote: each pixel takes the label
# of the segment point with its coordinates (as-is labels), 0 (dimmed) where no segment has it,
# and every segment's border is drawn.
import sys, os, collections
path, out = sys.argv[1], sys.argv[2]; focus = set(int(a) for a in sys.argv[3:])
W, H = 640, 480
def rows(p):
    with open(p) as f:
        fields = []
        for line in f:
            if line.startswith('FIELDS'): fields = line.split()[1:]
            if line.startswith('DATA'): break
        for line in f:
            v = line.split(); yield dict(zip(fields, v))
segments = os.environ.get('SEGMENTS')
seg_of = {(r['x'], r['y'], r['z']): int(r['label']) for r in rows(segments)} if segments else {}
rgb = []; labs = []
for r in rows(path):
    c = int(r.get('rgba', r.get('rgb')))
    if segments: labs.append(seg_of.get((r['x'], r['y'], r['z']), 0))
    else: l = int(r['label']); labs.append(0 if l == 0 else (1 if l < 10 else l // 10))
    rgb.append(((c >> 16) & 255, (c >> 8) & 255, c & 255))
border = bool(segments) and not focus
cen = collections.defaultdict(lambda: [0, 0, 0])
for i, l in enumerate(labs):
    if l: cen[l][0] += i % W; cen[l][1] += i // W; cen[l][2] += 1
buf = bytearray()
for i, (r, g, b) in enumerate(rgb):
    l = labs[i]
    edge = False
    if (focus and l in focus) or (border and l):
        x, y = i % W, i // W
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            xx, yy = x + dx, y + dy
            if 0 <= xx < W and 0 <= yy < H and labs[yy * W + xx] != l: edge = True
    if edge: r, g, b = 255, 0, 255
    elif (focus and l not in focus) or (border and not l): r, g, b = r // 2, g // 2, b // 2
    buf += bytes((r, g, b))

FONT = {'0':'111101101101111','1':'010110010010111','2':'111001111100111','3':'111001111001111','4':'101101111001001',
        '5':'111100111001111','6':'111100111101111','7':'111001001001001','8':'111101111101111','9':'111101111001111'}
img = [list(buf[3*i:3*i+3]) for i in range(W*H)]
def put(x, y, col):
    if 0 <= x < W and 0 <= y < H: img[y*W+x] = col
for l, (sx, sy, n) in cen.items():
    t = str(l); x0 = sx // n - 4*len(t); y0 = sy // n - 5; S = 2
    col = (255, 255, 0) if l in focus else (255, 255, 255)
    for ci, ch in enumerate(t):
        bits = FONT[ch]
        for r in range(5):
            for c in range(3):
                if bits[r*3+c] == '1':
                    for a in range(-1, S+1):
                        for b in range(-1, S+1): put(x0+ci*8+c*S+a, y0+r*S+b, (0, 0, 0))
    for ci, ch in enumerate(t):
        bits = FONT[ch]
        for r in range(5):
            for c in range(3):
                if bits[r*3+c] == '1':
                    for a in range(S):
                        for b in range(S): put(x0+ci*8+c*S+a, y0+r*S+b, col)
import zlib, struct
raw = b''.join(b'\x00' + bytes(v for p in img[y*W:(y+1)*W] for v in p) for y in range(H))
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
open(out, 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', W, H, 8, 2, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
import os
if os.environ.get('CROP'):
    x0, y0, x1, y1 = map(int, os.environ['CROP'].split(',')); S = 2
    w, h = (x1 - x0) * S, (y1 - y0) * S
    rows = []
    for y in range(h):
        r = bytearray(b'\x00')
        for x in range(w):
            r += bytes(img[(y0 + y // S) * W + x0 + x // S])
        rows.append(bytes(r))
    open(out.replace('.png', '_crop.png'), 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(b''.join(rows))) + chunk(b'IEND', b''))
