#!/usr/bin/python3
"""Finds the landmarks of Data/quadrupeds-landmarks.json on cow, bull and triceratops.

The record of how each landmark was chosen (paper section 3.1: the user selects a vertex on
each input for each base vertex). Every landmark is a geometric query on each mesh; the
queries and their few hand-set parameters were checked by rendering markers on all three.
Run from the build tree, it prints the landmark file (numpy only; about 30 s):

    /usr/bin/python3 Data/quadrupeds-landmarks.py build/Data/meshes > Data/quadrupeds-landmarks.json

Frames. Body: x forward (the bull, which faces -x, is turned 180 degrees about y), y up, z to
the animal's right, each axis scaled to [-1, 1]. Head: the vertices within 0.25 bounding-box
diagonals of the nose (connected to it), origin their centroid, forward = horizontal direction
to the nose, up, right; each axis scaled to [-1, 1] over the head. Distances along the surface
are shortest edge paths (Dijkstra).
"""
import heapq
import json
import sys

import numpy as np

MESHES = ['cow', 'bull', 'triceratops']
LEGS = (('FL', 'front_left'), ('FR', 'front_right'), ('HL', 'hind_left'), ('HR', 'hind_right'))
RING = 1.6  # leg ring distance from the hoof, in units of the lower-leg length
TAIL_RING = 0.5  # tail ring distance from the tail tip, in units of the tail length
TRIC_NECK = 0.46  # the triceratops' neck section, just behind its frill (body x)
# Anchors: extremities found reliably by queries on every mesh.
ANCHORS = ['nose', 'chin', 'poll', 'horn_left', 'horn_right', 'tail_tip',
           'front_left_hoof', 'front_right_hoof', 'hind_left_hoof', 'hind_right_hoof']
# Landmarks the bull takes by matching distances to the anchors with the cow's (its pose,
# head turned to its left and legs spread, defeats the queries); the triceratops matches the
# last five (its frill and short legs mislead the others less than the queries).
MATCHED = ['ear_left', 'ear_right', 'jaw_left', 'jaw_right', 'neck_left', 'neck_right',
           'cheek_left', 'cheek_right', 'throat', 'crest', 'withers',
           'chest', 'shoulder_left', 'shoulder_right', 'hip_left', 'hip_right']
MATCHED_TRICERATOPS = MATCHED[MATCHED.index('chest'):]

HOW = {
    'nose': 'cow: frontmost head vertex; bull (muzzle turned to its left): leftmost vertex of the '
            'head piece (x > 0.45, y > -0.1); triceratops: frontmost vertex below y = 0.2 (nose horn tip)',
    'chin': 'lowest vertex of the front half of the head',
    'poll': 'cow, bull: highest head vertex on the midline between the horns; triceratops: top of '
            'the frill (the back of its skull; as an anchor of the matching it is the highest midline '
            'point between the brow horns, the query of the others)',
    'horn_left': 'horn tip: cow: highest head vertex on the side; bull: head vertex farthest from '
                 'the head centre, upper half, on the side; triceratops: extreme along forward + 0.3 up (brow horn)',
    'cheek_left': 'widest point of the face (head x 0.3..0.7, below head y 0.3); bull: matched',
    'ear_left': 'extreme along side - 0.5 up, head x -0.4..0.1 (cow: ear tip; triceratops: side of '
                'the frill); bull: matched',
    'jaw_left': 'widest point of the back of the head below head y -0.2; bull: matched',
    'neck_left': 'cow, bull: side of the neck loop (the longest boundary loop of the surface ball '
                 'around the nose that reaches mid-neck); triceratops: extreme side of the section '
                 'x = 0.46 behind the frill, y -0.3..0.1',
    'throat': 'bottom of the neck loop (triceratops: lowest midline vertex of its section)',
    'crest': 'top of the neck loop (triceratops: highest midline vertex of its section)',
    'withers': 'highest midline vertex above the front legs; bull: matched',
    'back': 'highest midline vertex midway between front and hind legs',
    'rump': 'highest midline vertex above the hind legs',
    'chest': 'cow: lowest midline vertex 0.15 in front of the front legs; bull, triceratops: matched',
    'belly': 'lowest midline vertex midway between front and hind legs',
    'tail_base': 'where a surface ball grown from the tail tip first has a boundary 3 times the '
                 'median so far (it reaches the body): its highest vertex',
    'tail_ring': 'on the loop at surface distance %.2f tail lengths from the tail tip (tail length: '
                 'the surface distance from tip to tail base): extreme along the animal\'s left (z = -1 made perpendicular '
                 'to the tail axis, tip to loop centre), or 120 degrees from it about the axis, '
                 'towards the back of the tail (left x axis) or its belly side' % TAIL_RING,
    'udder': 'lowest midline vertex (|z| < 0.15) from 0.2 behind to 0.25 in front of the hind legs, '
             'off the lower legs and the tail (cow: the udder; bull: the scrotum; triceratops: the '
             'belly between its hind legs)',
    'tail_tip': 'farthest vertex from the nose along the surface, behind x = -0.5, off the lower legs',
    'shoulder_left': 'cow: widest point above the front legs (y -0.3..0.5); bull, triceratops: matched',
    'flank_left': 'widest point midway between front and hind legs (y -0.3..0.5)',
    'hip_left': 'cow: widest point above the hind legs (y -0.3..0.5); bull, triceratops: matched',
    'hoof': 'lowest vertex of the lower leg (the four largest pieces below y = -0.6; front and '
            'hind by x, left and right by z)',
    'ring': 'on the loop at surface distance %.1f lower-leg lengths from the hoof (lower leg: the '
            'median over the four legs of the mean distance from the hoof to the y = -0.6 cut): '
            'extreme along the leg\'s own forward direction (x made perpendicular to the leg axis), '
            'against it, outwards or inwards' % RING,
    'matched': 'matched: the vertex whose surface distances to the anchors (%s), scaled by the '
               'median ratio of anchor-to-anchor distances, best fit the cow landmark\'s '
               '(least squares, weights 1 / distance^2)' % ', '.join(ANCHORS),
}


def load_off(path):
    toks = open(path).read().split()
    nv, nf = int(toks[1]), int(toks[2])
    stride = 3 if toks[0] == 'OFF' else 7  # COFF: RGBA after each position
    V = np.array(toks[4:4 + nv * stride], float).reshape(nv, stride)[:, :3]
    i, F = 4 + nv * stride, []
    for _ in range(nf):
        n = int(toks[i])
        F.append([int(t) for t in toks[i + 1:i + 1 + n]])
        i += 1 + n
    adj = [set() for _ in range(nv)]
    for a, b, c in F:
        adj[a].update((b, c)), adj[b].update((a, c)), adj[c].update((a, b))
    return V, adj


def components(mask, adj):
    comp, count = -np.ones(len(mask), int), 0
    for s in np.nonzero(mask)[0]:
        if comp[s] >= 0:
            continue
        stack, comp[s] = [s], count
        while stack:
            u = stack.pop()
            for w in adj[u]:
                if mask[w] and comp[w] < 0:
                    comp[w] = count
                    stack.append(w)
        count += 1
    return comp, count


def dijkstra(V, adj, s):
    d = np.full(len(V), np.inf)
    d[s], heap = 0.0, [(0.0, s)]
    while heap:
        dd, u = heapq.heappop(heap)
        if dd > d[u]:
            continue
        for w in adj[u]:
            nd = dd + float(np.sqrt(((V[u] - V[w]) ** 2).sum()))
            if nd < d[w]:
                d[w] = nd
                heapq.heappush(heap, (nd, w))
    return d


def arg(coords, mask, direction):
    """The vertex of `mask` farthest along `direction`, or -1 if `mask` is empty."""
    idx = np.nonzero(mask)[0]
    return int(idx[np.argmax(coords[idx] @ np.asarray(direction, float))]) if len(idx) else -1


def boundary(mask, adj):
    return np.array([v for v in np.nonzero(mask)[0] if any(not mask[w] for w in adj[v])])


class Mesh:
    def __init__(self, name, directory):
        self.name = name
        self.V, self.adj = load_off('%s/%s.off' % (directory, name))
        P = self.V.copy()
        if name == 'bull':
            P[:, 0] *= -1
            P[:, 2] *= -1
        lo, hi = P.min(0), P.max(0)
        self.N = 2 * (P - lo) / (hi - lo) - 1  # body frame, each axis in [-1, 1]
        self.X = (P - (lo + hi) / 2) / np.linalg.norm(hi - lo)  # the same, isotropic
        self.L = {}

    def lower_legs(self):
        comp, n = components(self.N[:, 1] < -0.6, self.adj)
        pieces = [np.nonzero(comp == c)[0] for c in np.argsort([(comp == c).sum() for c in range(n)])[::-1][:4]]
        by_x = sorted(pieces, key=lambda p: -self.N[p, 0].mean())
        front = sorted(by_x[:2], key=lambda p: self.N[p, 2].mean())
        hind = sorted(by_x[2:], key=lambda p: self.N[p, 2].mean())
        return dict(zip(['FL', 'FR', 'HL', 'HR'], front + hind))

    def query(self):
        """Every landmark by geometric queries (the matched ones are replaced later)."""
        N, X, adj, L, m = self.N, self.X, self.adj, self.L, self.name
        x, y, z = N[:, 0], N[:, 1], N[:, 2]
        legs = self.lower_legs()
        xF = np.mean([N[legs[k], 0].mean() for k in ('FL', 'FR')])
        xH = np.mean([N[legs[k], 0].mean() for k in ('HL', 'HR')])
        xM = 0.5 * (xF + xH)

        # Head.
        if m == 'bull':
            comp, n = components((x > 0.45) & (y > -0.1), adj)
            L['nose'] = arg(N, comp == np.argmax([(comp == c).sum() for c in range(n)]), (0, 0, -1))
        elif m == 'triceratops':
            L['nose'] = arg(N, (x > 0.6) & (y < 0.2), (1, 0, 0))
        else:
            L['nose'] = arg(N, x > 0.6, (1, 0, 0))
        comp, _ = components(np.linalg.norm(X - X[L['nose']], axis=1) < 0.25, adj)
        H = comp == comp[L['nose']]
        self.head = H
        o = X[H].mean(0)
        f = X[L['nose']] - o
        f[1] = 0
        f /= np.linalg.norm(f)
        u = np.array([0, 1.0, 0]) - f[1] * f
        u /= np.linalg.norm(u)
        Q = np.stack([(X - o) @ f, (X - o) @ u, (X - o) @ np.cross(f, u)], 1)
        lo, hi = Q[H].min(0), Q[H].max(0)
        Q = 2 * (Q - lo) / (hi - lo) - 1
        hx, hy, hz = Q[:, 0], Q[:, 1], Q[:, 2]
        L['chin'] = arg(Q, H & (hx > 0.5), (0, -1, 0))
        L['poll'] = arg(Q, H & (abs(hz) < 0.15) & (abs(hx) < 0.3), (0, 1, 0))
        for side, s in (('left', -1), ('right', 1)):
            if m == 'bull':
                far = np.c_[Q, np.linalg.norm(X - o, axis=1)]
                L['horn_' + side] = arg(far, H & (hz * s > 0) & (hy > 0), (0, 0, 0, 1))
            else:
                L['horn_' + side] = arg(Q, H & (hz * s > 0), (1, 0.3, 0) if m == 'triceratops' else (0, 1, 0))
        for side, s in (('left', -1), ('right', 1)):
            L['cheek_' + side] = arg(Q, H & (hx > 0.3) & (hx < 0.7) & (hy < 0.3), (0, 0, s))
        for side, s in (('left', -1), ('right', 1)):
            L['ear_' + side] = arg(Q, H & (hx > -0.4) & (hx < 0.1), (0, -0.5, s))
        for side, s in (('left', -1), ('right', 1)):
            L['jaw_' + side] = arg(Q, H & (hx > -0.4) & (hx < 0.1) & (hy < -0.2), (0, 0, s))
        neck = (x > 0.35) & (x < 0.5) & (y > 0.2) & (y < 0.7)
        for side, s in (('left', -1), ('right', 1)):
            L['neck_' + side] = arg(N, neck, (0, 0, s))
        L['throat'] = arg(Q, H & (hx > -0.6) & (hx < -0.2) & (abs(hz) < 0.3), (0, -1, 0))
        L['crest'] = arg(Q, H & (hx < -0.5) & (abs(hz) < 0.3), (0, 1, 0))

        # Body: slabs across x, on the midline or at the sides.
        slab = lambda c: abs(x - c) < 0.05
        mid = (abs(z) < 0.15) & ~H
        band = (y > -0.3) & (y < 0.5) & ~H
        L['withers'] = arg(N, slab(xF) & mid, (0, 1, 0))
        L['back'] = arg(N, slab(xM) & mid, (0, 1, 0))
        L['rump'] = arg(N, slab(xH) & mid, (0, 1, 0))
        L['chest'] = arg(N, slab(xF + 0.15) & mid, (0, -1, 0))
        L['belly'] = arg(N, slab(xM) & mid, (0, -1, 0))
        for side, s in (('left', -1), ('right', 1)):
            L['shoulder_' + side] = arg(N, slab(xF) & band, (0, 0, s))
            L['flank_' + side] = arg(N, slab(xM) & band, (0, 0, s))
            L['hip_' + side] = arg(N, slab(xH) & band, (0, 0, s))

        # Legs: the hoof, then a ring of four around the leg.
        lower = np.zeros(len(X), bool)
        lengths = []
        for k, name in LEGS:
            piece = np.zeros(len(X), bool)
            piece[legs[k]] = True
            lower |= piece
            L[name + '_hoof'] = arg(N, piece, (0, -1, 0))
            lengths.append(dijkstra(self.V, adj, L[name + '_hoof'])[boundary(piece, adj)].mean())
        for k, name in LEGS:
            hoof = L[name + '_hoof']
            comp, _ = components(dijkstra(self.V, adj, hoof) < RING * np.median(lengths), adj)
            loop = boundary(comp == comp[hoof], adj)
            axis = X[loop].mean(0) - X[hoof]
            axis /= np.linalg.norm(axis)
            fwd = np.array([1.0, 0, 0]) - axis[0] * axis
            fwd /= np.linalg.norm(fwd)
            out = np.cross(fwd, axis)
            out *= np.sign(out[2]) * (-1 if 'left' in name else 1)
            ring = np.zeros(len(X), bool)
            ring[loop] = True
            L[name + '_front'] = arg(X, ring, fwd)
            L[name + '_back'] = arg(X, ring, -fwd)
            L[name + '_outer'] = arg(X, ring, out)
            L[name + '_inner'] = arg(X, ring, -out)

        # Tail.
        dn = dijkstra(self.V, adj, L['nose'])
        L['tail_tip'] = int(np.argmax(np.where(~lower & (x < -0.5), dn, -1)))
        dt = dijkstra(self.V, adj, L['tail_tip'])
        sizes = []
        for r in np.arange(0.01, 0.6, 0.005) * np.linalg.norm(self.V.max(0) - self.V.min(0)):
            comp, _ = components(dt < r, adj)
            loop = boundary(comp == comp[L['tail_tip']], adj)
            if len(sizes) >= 4 and len(loop) > 3 * np.median(sizes):
                L['tail_base'] = int(loop[np.argmax(N[loop, 1])])
                break
            sizes.append(len(loop))
        # A ring of three around the tail, so that the tuft has patches of its own. Left stays
        # the animal's left however the tail bends in its plane of symmetry; the other two
        # follow in the same turning sense on every mesh.
        comp, _ = components(dt < TAIL_RING * dt[L['tail_base']], adj)
        loop = boundary(comp == comp[L['tail_tip']], adj)
        axis = X[loop].mean(0) - X[L['tail_tip']]
        axis /= np.linalg.norm(axis)
        left = np.array([0.0, 0.0, -1.0])
        left -= (left @ axis) * axis
        left /= np.linalg.norm(left)
        back = np.cross(axis, left)
        ring = np.zeros(len(X), bool)
        ring[loop] = True
        L['tail_ring_left'] = arg(X, ring, left)
        L['tail_ring_back'] = arg(X, ring, -0.5 * left + 0.75 ** 0.5 * back)
        L['tail_ring_under'] = arg(X, ring, -0.5 * left - 0.75 ** 0.5 * back)
        comp, _ = components(dt < dt[L['tail_base']], adj)
        tail = comp == comp[L['tail_tip']]
        L['udder'] = arg(N, (x > xH - 0.2) & (x < xH + 0.25) & (abs(z) < 0.15) & ~lower & ~tail,
                         (0, -1, 0))
        self.D = np.stack([dijkstra(self.V, adj, L[a]) for a in ANCHORS], 1)

    def neck_loop(self, radius):
        """Top, bottom and sides of the longest boundary loop of the surface ball around the nose."""
        dn = dijkstra(self.V, self.adj, self.L['nose'])
        comp, _ = components(dn < radius, self.adj)
        edge = np.zeros(len(self.X), bool)
        edge[boundary(comp == comp[self.L['nose']], self.adj)] = True
        comp, n = components(edge, self.adj)
        loop = np.nonzero(comp == np.argmax([(comp == c).sum() for c in range(n)]))[0]
        c = self.X[loop].mean(0)
        normal = np.linalg.eigh(np.cov((self.X[loop] - c).T))[1][:, 0]
        normal *= np.sign(normal @ (self.X[self.L['nose']] - c))
        up = np.array([0, 1.0, 0]) - normal[1] * normal
        up /= np.linalg.norm(up)
        right = np.cross(normal, up)
        pick = lambda d: int(loop[np.argmax(self.X[loop] @ d)])
        self.L.update(crest=pick(up), throat=pick(-up), neck_right=pick(right), neck_left=pick(-right))

    def match(self, cow, names):
        A, Ac = [self.L[a] for a in ANCHORS], [cow.L[a] for a in ANCHORS]
        scale = np.median([self.D[A[j], i] / cow.D[Ac[j], i]
                           for i in range(len(A)) for j in range(len(A)) if i != j])
        taken = set(self.L.values())
        for name in names:
            target = cow.D[cow.L[name]] * scale
            E = ((self.D - target) ** 2 / (target + 0.05 * scale) ** 2).sum(1)
            E[list(taken)] = np.inf
            self.L[name] = int(np.argmin(E))
            taken.add(self.L[name])


def main(directory):
    meshes = {m: Mesh(m, directory) for m in MESHES}
    for mesh in meshes.values():
        mesh.query()
    cow, bull, tri = meshes['cow'], meshes['bull'], meshes['triceratops']
    # The neck loop reaches as far from the nose as the cow's queried throat and crest.
    dn = dijkstra(cow.V, cow.adj, cow.L['nose'])
    radius = 0.5 * (dn[cow.L['throat']] + dn[cow.L['crest']])
    cow.neck_loop(radius)
    bull.match(cow, MATCHED)
    tri.match(cow, MATCHED_TRICERATOPS)
    # The triceratops' frill hides its neck: the neck ring is the section just behind it, and
    # its poll the frill's top (the back of the skull).
    N = tri.N
    section = abs(N[:, 0] - TRIC_NECK) < 0.05
    tri.L['poll'] = arg(N, (N[:, 0] > 0.45) & (abs(N[:, 2]) < 0.15), (0, 1, 0))
    tri.L['crest'] = arg(N, section & (abs(N[:, 2]) < 0.15), (0, 1, 0))
    tri.L['throat'] = arg(N, section & (abs(N[:, 2]) < 0.15), (0, -1, 0))
    sides = section & (N[:, 1] > -0.3) & (N[:, 1] < 0.1)
    tri.L['neck_left'] = arg(N, sides, (0, 0, -1))
    tri.L['neck_right'] = arg(N, sides, (0, 0, 1))
    # The bull's neck loop: as far from its nose, relative to its nose-poll distance.
    dnb = dijkstra(bull.V, bull.adj, bull.L['nose'])
    bull.neck_loop(radius * dnb[bull.L['poll']] / dn[cow.L['poll']])

    def how(name):
        key = name.replace('_right', '_left')
        if name.endswith('_hoof'):
            key = 'hoof'
        elif name.startswith('tail_ring'):
            key = 'tail_ring'
        elif any(name.endswith(s) for s in ('_front', '_back', '_outer', '_inner')) and not name.startswith('horn'):
            key = 'ring'
        text = HOW[key]
        return text + ('; ' + HOW['matched'] if name in MATCHED and key not in ('ring', 'hoof') else '')

    landmarks = []
    for name in cow.L:
        ids = [meshes[m].L[name] for m in MESHES]
        assert min(ids) >= 0, name
        landmarks.append({'name': name, 'ids': ids, 'how': how(name)})
    doc = {'format': 'mimesh-landmarks', 'version': 1,
           'inputs': ['meshes/%s.off' % m for m in MESHES], 'landmarks': landmarks}
    text = json.dumps(doc, indent=2)
    # One landmark per line keeps the file readable and its diffs small.
    for entry in landmarks:
        one = json.dumps(entry)
        text = text.replace(json.dumps(entry, indent=2).replace('\n', '\n    '), one)
    print(text)


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else 'build/Data/meshes')
