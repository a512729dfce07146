#!/usr/bin/env python3
"""derive_expected.py FILE... : the numbers tests/io/assets_test.cpp expects, derived
independently of the C++ readers (plain Python, from the face lists alone):

  V (vertices some face uses), E, F, boundary loops, faces to turn round, and for the
  mesh with every boundary loop closed by one face: F', components, genus.

Faces to turn round: per component, a breadth-first walk from its first face (in file
order) that gives each face the winding that agrees with its neighbour across a shared
edge; the count is the number of faces whose winding had to change. Boundary loops:
the boundary edges (used by one face) grouped into connected cycles.
"""
import sys
from collections import defaultdict, deque


def read(path):
    V, F = [], []
    text = open(path, encoding='utf-8', errors='replace').read()
    if path.lower().endswith('.off'):
        lines = [l.split('#')[0].split() for l in text.splitlines()]
        lines = [l for l in lines if l]
        head = lines[0]
        i = 1
        counts = head[1:] if len(head) > 1 else lines[1]
        if len(head) == 1:
            i = 2
        nv, nf = int(counts[0]), int(counts[1])
        for l in lines[i:i + nv]:
            V.append(tuple(map(float, l[:3])))
        for l in lines[i + nv:i + nv + nf]:
            n = int(l[0])
            F.append([int(x) for x in l[1:1 + n]])
    else:
        for l in text.replace(',', ' ').splitlines():
            p = l.split()
            if not p:
                continue
            if p[0] == 'v':
                V.append(tuple(map(float, p[1:4])))
            elif p[0] == 'f':
                idx = [int(t.split('/')[0]) for t in p[1:]]
                F.append([i - 1 if i > 0 else len(V) + i for i in idx])
    return V, F


def analyse(F):
    used = sorted(set(v for f in F for v in f))
    edge_faces = defaultdict(list)  # undirected edge -> [(face, forward?)]
    for fi, f in enumerate(F):
        for a, b in zip(f, f[1:] + f[:1]):
            edge_faces[(min(a, b), max(a, b))].append((fi, a < b))
    E = len(edge_faces)
    # Orientation walk.
    flip = [None] * len(F)
    neighbours = defaultdict(list)
    for e, lst in edge_faces.items():
        if len(lst) == 2:
            (f, d1), (g, d2) = lst
            neighbours[f].append((g, d1 == d2))
            neighbours[g].append((f, d1 == d2))
    turned = 0
    comp_of_face = [None] * len(F)
    comps = 0
    for seed in range(len(F)):
        if flip[seed] is not None:
            continue
        flip[seed] = False
        comp_of_face[seed] = comps
        q = deque([seed])
        while q:
            f = q.popleft()
            for g, same in neighbours[f]:
                want = flip[f] ^ same
                if flip[g] is None:
                    flip[g] = want
                    comp_of_face[g] = comps
                    q.append(g)
                elif flip[g] != want:
                    raise SystemExit('non-orientable')
        comps += 1
    turned = sum(1 for x in flip if x)
    # Boundary loops: connected groups of boundary edges.
    parent = {}

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    bedges = [e for e, lst in edge_faces.items() if len(lst) == 1]
    for a, b in bedges:
        parent.setdefault(a, a)
        parent.setdefault(b, b)
        parent[find(a)] = find(b)
    loops = len(set(find(a) for a, _ in bedges))
    # Components by vertex connectivity (as meshstat.py), genus after closing.
    vpar = {v: v for v in used}

    def vfind(x):
        while vpar[x] != x:
            vpar[x] = vpar[vpar[x]]
            x = vpar[x]
        return x
    for f in F:
        for v in f[1:]:
            vpar[vfind(v)] = vfind(f[0])
    ncomp = len(set(vfind(v) for v in used))
    chi = len(used) - E + len(F) + loops
    genus = (2 * ncomp - chi) // 2
    return len(used), E, len(F), loops, turned, len(F) + loops, ncomp, genus


for path in sys.argv[1:]:
    V, F = read(path)
    v, e, f, loops, turned, fc, comps, genus = analyse(F)
    print(f"{path}: V={v} E={e} F={f} boundary_loops={loops} turned={turned} closed_F={fc} components={comps} genus={genus}")
