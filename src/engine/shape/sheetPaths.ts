/**
 * Paths across a sheet for recursive sheets (sheets.ts): a sheet is a disk of a PolyMesh's
 * faces with a counter-clockwise boundary loop; a path runs from one boundary vertex to another
 * through the sheet's inside only (its inner vertices not on the boundary), so that it cuts the
 * disk in two. The divided sheet's path uses existing edges (the chapter: "try to find an
 * existing path of edges between them"); the other sheet's path between the corresponding
 * vertices "may require creating new vertices and new edges": it may also cross a face along a
 * chord between two of its vertices or edge midpoints (a new vertex on an inner edge).
 * Both are Dijkstra's shortest paths by 3D length.
 */
import type { PolyMesh } from './polyMesh';

/** A sheet's faces and boundary, and what the searches ask of them. */
export class SheetView {
  readonly faces: Set<number>;
  readonly position = new Map<number, number>();   // boundary vertex -> its place on the loop
  private readonly vertexFaces = new Map<number, number[]>();

  constructor(readonly mesh: PolyMesh, faces: Iterable<number>, readonly boundary: number[]) {
    this.faces = new Set(faces);
    boundary.forEach((v, k) => this.position.set(v, k));
    for (const f of this.faces) {
      for (const v of mesh.faces[f]!) {
        const list = this.vertexFaces.get(v);
        if (list) list.push(f); else this.vertexFaces.set(v, [f]);
      }
    }
  }

  private depths: Map<number, number> | null = null;

  inner(v: number): boolean { return !this.position.has(v); }

  /** Hops from the boundary along inner edges (0 on it), found once by breadth-first search. */
  depth(v: number): number {
    if (!this.depths) {
      const depths = new Map<number, number>(), queue = [...this.boundary];
      for (const b of this.boundary) depths.set(b, 0);
      for (let head = 0; head < queue.length; head++) {
        const u = queue[head]!, d = depths.get(u)! + 1;
        for (const w of this.neighbours(u)) if (!depths.has(w)) { depths.set(w, d); queue.push(w); }
      }
      this.depths = depths;
    }
    return this.depths.get(v) ?? 0;
  }

  /** The edge weight of edgePathsFrom (see there), kept with the neighbour lists. */
  weights(v: number): number[] {
    let out = this.weighed.get(v);
    if (out) return out;
    out = this.neighbours(v).map((w) => this.mesh.distance(v, w) * (1 + 2 / (1 + Math.max(this.depth(v), this.depth(w)))));
    this.weighed.set(v, out);
    return out;
  }
  private readonly weighed = new Map<number, number[]>();
  facesAt(v: number): number[] { return this.vertexFaces.get(v) ?? []; }

  /** The edge u w has sheet faces on both sides. */
  innerEdge(u: number, w: number): boolean {
    return this.faces.has(this.mesh.faceLeftOf(u, w)) && this.faces.has(this.mesh.faceLeftOf(w, u));
  }

  private readonly around = new Map<number, number[]>();

  /** Vertices joined to v by inner edges (found once a vertex: the sheet's faces do not change while it is asked). */
  neighbours(v: number): number[] {
    let out = this.around.get(v);
    if (out) return out;
    out = [];
    for (const f of this.facesAt(v)) {
      const cycle = this.mesh.faces[f]!, k = cycle.indexOf(v), w = cycle[(k + 1) % cycle.length]!;
      if (this.innerEdge(v, w)) out.push(w);
    }
    this.around.set(v, out);
    return out;
  }
}

/** A binary min-heap of (key, item). */
class Heap {
  private keys: number[] = [];
  private items: number[] = [];
  get size(): number { return this.keys.length; }
  push(key: number, item: number): void {
    const k = this.keys, it = this.items;
    let i = k.length;
    k.push(key); it.push(item);
    while (i > 0) {
      const p = (i - 1) >> 1;
      if (k[p]! <= key) break;
      k[i] = k[p]!; it[i] = it[p]!; i = p;
    }
    k[i] = key; it[i] = item;
  }
  /** The item of least key (removed); its key in `lastKey`. */
  lastKey = 0;
  pop(): number {
    const k = this.keys, it = this.items, top = it[0]!;
    this.lastKey = k[0]!;
    const key = k.pop()!, item = it.pop()!;
    if (k.length > 0) {
      let i = 0;
      for (;;) {
        let c = 2 * i + 1;
        if (c >= k.length) break;
        if (c + 1 < k.length && k[c + 1]! < k[c]!) c++;
        if (k[c]! >= key) break;
        k[i] = k[c]!; it[i] = it[c]!; i = c;
      }
      k[i] = key; it[i] = item;
    }
    return top;
  }
}

/**
 * Shortest paths of existing inner edges from boundary vertex `from`: to each boundary vertex
 * reached, its path and length. An edge counts its length times 1 + 2 / (1 + d), d the hops of
 * its deeper end from the boundary: in a sheet like a hemisphere the shortest inner path
 * between two boundary vertices runs along the boundary and would peel off a strip; so weighed,
 * paths go through the middle and cut sheets more evenly.
 */
export function edgePathsFrom(view: SheetView, from: number): Array<{ to: number; path: number[]; length: number }> {
  const mesh = view.mesh, stamp = mesh.stamp(), { value: dist, link: prev, mark } = mesh.scratch;
  dist[from] = 0; prev[from] = -1; mark[from] = stamp;
  const heap = new Heap();
  heap.push(0, from);
  const out: Array<{ to: number; path: number[]; length: number }> = [];
  while (heap.size > 0) {
    const v = heap.pop(), d = heap.lastKey;
    if (d > dist[v]!) continue;
    if (v !== from && !view.inner(v)) {
      const path = [v];
      while (path[path.length - 1] !== from) path.push(prev[path[path.length - 1]!]!);
      out.push({ to: v, path: path.reverse(), length: d });
      continue;
    }
    const next = view.neighbours(v), weight = view.weights(v);
    for (let k = 0; k < next.length; k++) {
      const w = next[k]!, e = d + weight[k]!;
      if (mark[w] !== stamp || e < dist[w]!) { mark[w] = stamp; dist[w] = e; prev[w] = v; heap.push(e, w); }
    }
  }
  return out;
}

/** One step of a path across the other sheet: to a vertex, or to the midpoint of edge (u, w); through face `face` (a chord) or along an edge (-1). */
export interface CrossingStep { vertex: number; u: number; w: number; face: number }

const MIDPOINT = 1 << 30;
/** A new edge across a face costs this much more than its length: existing edges are preferred. */
const CHORD_FACTOR = 1.5;

/**
 * The shortest path in `view` from boundary vertex `from` to `to` along inner edges and across
 * faces (chords between two of a face's vertices or midpoints of its inner edges that share no
 * side of it, so each chord really cuts the face); inner nodes only in between. Null if none.
 */
export function crossingPath(view: SheetView, from: number, to: number): CrossingStep[] | null {
  const mesh = view.mesh;
  // midpoints of inner edges, numbered as met: MIDPOINT + k stands for the midpoint of edges[2k] -> edges[2k + 1]
  const edgeIds = new Map<number, number>(), edges: number[] = [];
  const midpoint = (u: number, w: number): number => {
    const key = Math.min(u, w) * 0x4000000 + Math.max(u, w);
    let k = edgeIds.get(key);
    if (k === undefined) { k = edges.length / 2; edgeIds.set(key, k); edges.push(u, w); }
    return MIDPOINT + k;
  };
  const point = (node: number, out: number[]): void => {
    const p = mesh.positions;
    if (node < MIDPOINT) { out[0] = p[3 * node]!; out[1] = p[3 * node + 1]!; out[2] = p[3 * node + 2]!; return; }
    const u = edges[2 * (node - MIDPOINT)]!, w = edges[2 * (node - MIDPOINT) + 1]!;
    for (let d = 0; d < 3; d++) out[d] = (p[3 * u + d]! + p[3 * w + d]!) / 2;
  };
  const a = [0, 0, 0], b = [0, 0, 0];
  const length = (m: number, n: number): number => { point(m, a); point(n, b); return Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!); };
  const sidesOf = new Map<number, Int32Array>();
  const dist = new Map<number, number>([[from, 0]]), prev = new Map<number, number>(), via = new Map<number, number>();
  const heap = new Heap();
  heap.push(0, from);
  const relax = (n: number, m: number, d: number, face: number) => {
    if (d < (dist.get(m) ?? Infinity)) { dist.set(m, d); prev.set(m, n); via.set(m, face); heap.push(d, m); }
  };
  while (heap.size > 0) {
    const n = heap.pop(), d = heap.lastKey;
    if (d > dist.get(n)!) continue;
    if (n === to) break;
    if (n < MIDPOINT && n !== from && !view.inner(n)) continue;
    // the faces this node is on, and where on each (its position, or the edge it halves)
    const places: Array<[number, number, boolean]> = [];   // face, position in its cycle, at a midpoint of the edge from there
    if (n < MIDPOINT) {
      for (const w of view.neighbours(n)) if (w === to || view.inner(w)) relax(n, w, d + mesh.distance(n, w), -1);
      for (const f of view.facesAt(n)) places.push([f, mesh.faces[f]!.indexOf(n), false]);
    } else {
      const u = edges[2 * (n - MIDPOINT)]!, w = edges[2 * (n - MIDPOINT) + 1]!;
      for (const [x, y] of [[u, w], [w, u]] as const) { const f = mesh.faceLeftOf(x, y); places.push([f, mesh.faces[f]!.indexOf(x), true]); }
    }
    for (const [f, k, half] of places) {
      const cycle = mesh.faces[f]!, c = cycle.length;
      let sides = sidesOf.get(f);
      if (!sides) { sides = mesh.sides(f); sidesOf.set(f, sides); }
      // a midpoint lies on the side that runs forward from its edge's first vertex: sides[2k + 1]
      const mySides = half ? [sides[2 * k + 1]!] : [sides[2 * k]!, sides[2 * k + 1]!];
      for (let q = 0; q < c; q++) {
        const v = cycle[q]!, forward = sides[2 * q + 1]!;
        // to a vertex of the face (the target, or an inner vertex), then to the midpoint of its forward edge if inner
        if ((v === to || view.inner(v)) && v !== n && !mySides.includes(sides[2 * q]!) && !mySides.includes(forward)
          && (half || c > 24 || mesh.canSplit(f, n, v))) {
          relax(n, v, d + CHORD_FACTOR * length(n, v), f);
        }
        const next = cycle[(q + 1) % c]!;
        if (!mySides.includes(forward) && view.innerEdge(v, next)) {
          const m = midpoint(v, next);
          if (m !== n) relax(n, m, d + CHORD_FACTOR * length(n, m) + 1 * mesh.distance(v, next), f);
        }
      }
    }
  }
  if (!dist.has(to)) return null;
  const out: CrossingStep[] = [];
  for (let n = to; ; n = prev.get(n)!) {
    const face = n === from ? -1 : via.get(n)!;
    if (n < MIDPOINT) out.push({ vertex: n, u: -1, w: -1, face });
    else out.push({ vertex: -1, u: edges[2 * (n - MIDPOINT)]!, w: edges[2 * (n - MIDPOINT) + 1]!, face });
    if (n === from) break;
  }
  return out.reverse();
}
