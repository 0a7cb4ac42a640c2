/**
 * The merge step of Kent, Carlson and Parent ("Shape transformation for polyhedral objects",
 * SIGGRAPH 1992), as the chapter gives it: two triangulations of the unit sphere (both
 * objects mapped onto it), their arc edges intersected, the union of both vertex-edge
 * topologies retriangulated.
 *
 * Every face of the union is the intersection of one triangle of A with one of B (both are
 * convex spherical triangles, so it is a convex polygon), and its neighbours are the faces
 * across its edges: across a piece of A's edge e, (the A triangle on e's other side, the same
 * B triangle); across a piece of B's edge, likewise. So the faces are found by walking: from
 * the B triangle F_b that holds one vertex V_a of A (the chapter's start), a work list of
 * (A triangle, B triangle) pairs; each pair's candidates for intersection are the edges of
 * its two triangles, and crossing a B edge makes the triangle on its other side, G_b, the
 * current face (the chapter's "the other edges of face G_b replace the edges in E_a's
 * intersection-candidate list"). This is the chapter's edge walk done face by face: it
 * meets every crossing exactly where it is needed, O(output) in all, and the order of the
 * crossings along an edge comes out of the walk (entry before exit in a convex face), so
 * nothing is sorted. Each polygon is fanned from its first vertex: it is strictly convex
 * (every vertex a corner of A's or B's triangle or a crossing), so the fan has no flipped
 * triangles.
 *
 * Every decision is a sign of det of three input directions, taken only when |det| >
 * NEAR_ZERO (far above rounding, so two evaluations always agree); a decision that rests on a
 * sign nearer zero (a degenerate input: shared directions, a vertex on the other's arc,
 * overlapping arcs) throws DegenerateOnSphere, and spherical.ts perturbs and starts again.
 */
import type { ProgressCallback } from '../validate';
import { PairTable } from './pairTable';
import { DegenerateOnSphere, NEAR_ZERO as importedNEAR_ZERO, orient as importedOrient, type Adjacency } from './sphere';

// local copies: run by tsx (the bench), an imported binding is read through a getter at every use in the loops
const NEAR_ZERO = importedNEAR_ZERO;
const orient = importedOrient;

/** A triangulation of the unit sphere: unit directions 3 a vertex, counter-clockwise triangles. */
export interface SphereTriangulation {
  readonly directions: Float64Array;
  readonly indices: Uint32Array;
  readonly adjacency: Adjacency;
}

/**
 * The union of two sphere triangulations. Vertices: A's first (vertex i of A is i), then B's
 * (vertex j of B is nA + j), then one for each crossing of an A edge with a B edge.
 */
export interface SphereOverlay {
  readonly vertexCount: number;
  readonly crossingCount: number;
  /** Counter-clockwise triangles on the sphere, 3 indices each. */
  readonly indices: Uint32Array;
  /** Every vertex's unit direction. */
  readonly sphere: Float64Array;
  /** For each vertex of A, the triangle of B it lies in; for each vertex of B, the triangle of A. */
  readonly aInB: Int32Array;
  readonly bInA: Int32Array;
  /**
   * Crossing c lies on A's edge from vertex aFrom[c] to aTo[c] at aAt[c] along its chord:
   * direction ~ (1 - s) a_from + s a_to; and on B's edge bFrom[c] -> bTo[c] at bAt[c].
   */
  readonly aFrom: Uint32Array; readonly aTo: Uint32Array; readonly aAt: Float64Array;
  readonly bFrom: Uint32Array; readonly bTo: Uint32Array; readonly bAt: Float64Array;
}

// Scratch for one pair of triangles (one pair at a time): signs, crossings, the polygon.
const SA = new Int8Array(9);      // SA[3i + j]: sign det(b_j, b_j+1, a_i), 0 when |det| <= NEAR_ZERO
const SB = new Int8Array(9);      // SB[3j + i]: sign det(a_i, a_i+1, b_j)
const A_ENTRY = new Int8Array(3), A_EXIT = new Int8Array(3);   // A edge i enters / leaves B's triangle across B edge j (or -1)
const B_ENTRY = new Int8Array(3), B_EXIT = new Int8Array(3);   // B edge j enters / leaves A's triangle across A edge i
const POLYGON = new Int32Array(16);  // 0..2 A corner i, 3..5 B corner j, 6 + 3i + j the crossing of A edge i and B edge j
const CARRIER = new Int32Array(16);  // the polygon edge from vertex k to k + 1 lies on A edge c (c < 3) or B edge c - 3

function sign(d: number): number {
  return d > NEAR_ZERO ? 1 : d < -NEAR_ZERO ? -1 : 0;
}

function degenerate(what: string): never {
  throw new DegenerateOnSphere(what);
}

/** Corner k inside the other triangle: three signs all + (any - is outside; a 0 that decides is degenerate). */
function inside(s: Int8Array, o: number): boolean {
  const x = s[o]!, y = s[o + 1]!, z = s[o + 2]!;
  if (x < 0 || y < 0 || z < 0) return false;
  if (x === 0 || y === 0 || z === 0) degenerate('a vertex on the other mesh\'s arc');
  return true;
}

/**
 * The intersection of A's triangle ta with B's triangle tb, counter-clockwise, into POLYGON
 * and CARRIER; its vertex count (0 when they do not overlap).
 */
function clip(a: SphereTriangulation, ta: number, b: SphereTriangulation, tb: number): number {
  const A = a.directions, B = b.directions, ia = a.indices, ib = b.indices, oa = 3 * ta, ob = 3 * tb;
  for (let i = 0; i < 3; i++) {
    const v = ia[oa + i]!;
    for (let j = 0; j < 3; j++) SA[3 * i + j] = sign(orient(B, ib[ob + j]!, B, ib[ob + ((j + 1) % 3)]!, A, v));
  }
  for (let j = 0; j < 3; j++) {
    const v = ib[ob + j]!;
    for (let i = 0; i < 3; i++) SB[3 * j + i] = sign(orient(A, ia[oa + i]!, A, ia[oa + ((i + 1) % 3)]!, B, v));
  }
  A_ENTRY.fill(-1); A_EXIT.fill(-1); B_ENTRY.fill(-1); B_EXIT.fill(-1);
  let anyCrossing = -1;
  for (let i = 0; i < 3; i++) {
    const i1 = (i + 1) % 3;
    for (let j = 0; j < 3; j++) {
      const j1 = (j + 1) % 3;
      // arcs a_i a_i1 and b_j b_j1 cross iff each one's ends lie on opposite sides of the other's great circle and
      // det(a_i, a_i1, b_j) = det(b_j, b_j1, a_i1) (not at the antipodes): the test of S2's CrossingSign
      const abc = SB[3 * j + i]!, abd = SB[3 * j1 + i]!, cda = SA[3 * i + j]!, cdb = SA[3 * i1 + j]!;
      if ((abc !== 0 && abc === abd) || (cda !== 0 && cda === cdb)) continue;   // one arc wholly on one side of the other's circle
      if (abc === 0 || abd === 0 || cda === 0 || cdb === 0) degenerate('arcs that touch');
      if (abc !== cdb) continue;
      anyCrossing = 6 + 3 * i + j;
      if (cda < 0) {
        // a_i outside B's edge j: A's edge enters B's triangle here, and B's edge leaves A's
        if (A_ENTRY[i]! >= 0 || B_EXIT[j]! >= 0) degenerate('an edge entering a triangle twice');
        A_ENTRY[i] = j; B_EXIT[j] = i;
      } else {
        if (A_EXIT[i]! >= 0 || B_ENTRY[j]! >= 0) degenerate('an edge leaving a triangle twice');
        A_EXIT[i] = j; B_ENTRY[j] = i;
      }
    }
  }
  let start = -1;
  for (let i = 0; i < 3 && start < 0; i++) if (inside(SA, 3 * i)) start = i;
  for (let j = 0; j < 3 && start < 0; j++) if (inside(SB, 3 * j)) start = 3 + j;
  if (start < 0) start = anyCrossing;
  if (start < 0) return 0;
  let v = start, n = 0;
  do {
    POLYGON[n] = v;
    // from a corner of A (B), go on along its edge; from a crossing, along the edge that enters the other triangle there
    let edgeA = -1, edgeB = -1;
    if (v < 3) edgeA = v;
    else if (v < 6) edgeB = v - 3;
    else if (A_ENTRY[((v - 6) / 3) | 0] === (v - 6) % 3) edgeA = ((v - 6) / 3) | 0;
    else edgeB = (v - 6) % 3;
    let next: number;
    if (edgeA >= 0) {
      CARRIER[n] = edgeA;
      const j = A_EXIT[edgeA]!;
      next = j >= 0 ? 6 + 3 * edgeA + j : (edgeA + 1) % 3;
      if (next < 3 && !inside(SA, 3 * next)) degenerate('an inconsistent polygon');
    } else {
      CARRIER[n] = 3 + edgeB;
      const i = B_EXIT[edgeB]!;
      next = i >= 0 ? 6 + 3 * i + edgeB : 3 + ((edgeB + 1) % 3);
      if (next < 6 && !inside(SB, 3 * (next - 3))) degenerate('an inconsistent polygon');
    }
    n++;
    v = next;
    if (n > 12) degenerate('an inconsistent polygon');
  } while (v !== start);
  if (n < 3) degenerate('a polygon of two vertices');
  return n;
}

/** A typed array that grows by doubling: amortized O(1) pushes, no allocation per item. */
class Grow<A extends Uint32Array | Float64Array> {
  length = 0;
  constructor(public data: A, private readonly make: (size: number) => A) {}
  push(x: number): void {
    if (this.length === this.data.length) { const w = this.make(2 * this.data.length); w.set(this.data); this.data = w; }
    this.data[this.length++] = x;
  }
  take(): A { return this.data.slice(0, this.length) as A; }
}
const growU32 = () => new Grow(new Uint32Array(1024), (n) => new Uint32Array(n));
const growF64 = () => new Grow(new Float64Array(1024), (n) => new Float64Array(n));

/** The first triangle of `m` that holds direction p (strictly, by more than NEAR_ZERO), or -1. */
function locate(m: SphereTriangulation, p: Float64Array, i: number): number {
  const d = m.directions, idx = m.indices;
  for (let t = 0; t < idx.length; t += 3) {
    if (orient(d, idx[t]!, d, idx[t + 1]!, p, i) > NEAR_ZERO && orient(d, idx[t + 1]!, d, idx[t + 2]!, p, i) > NEAR_ZERO
      && orient(d, idx[t + 2]!, d, idx[t]!, p, i) > NEAR_ZERO) return t / 3;
  }
  return -1;
}

/**
 * The union of two sphere triangulations (each a valid embedding: see requireSphereEmbedding),
 * A's directions and B's in one frame. Throws DegenerateOnSphere where a decision rests on a
 * sign within NEAR_ZERO of zero.
 */
export function overlaySpheres(a: SphereTriangulation, b: SphereTriangulation, onProgress?: ProgressCallback): SphereOverlay {
  const nA = a.directions.length / 3, nB = b.directions.length / 3;
  // progress: A's triangles the walk has reached, of all of them (every one is reached once the union is whole)
  const trianglesA = a.indices.length / 3, reached = new Uint8Array(trianglesA);
  let reachedCount = 0;
  const aInB = new Int32Array(nA).fill(-1), bInA = new Int32Array(nB).fill(-1);
  const crossings = new PairTable(a.indices.length + b.indices.length);
  const aFrom = growU32(), aTo = growU32(), bFrom = growU32(), bTo = growU32();
  const aAt = growF64(), bAt = growF64(), sphere = growF64();
  for (let v = 0; v < nA; v++) sphere.push(a.directions[3 * v]!), sphere.push(a.directions[3 * v + 1]!), sphere.push(a.directions[3 * v + 2]!);
  for (let v = 0; v < nB; v++) sphere.push(b.directions[3 * v]!), sphere.push(b.directions[3 * v + 1]!), sphere.push(b.directions[3 * v + 2]!);
  const out = growU32();
  // the chapter's start: A's first vertex, the B face that holds it, and a triangle of A at that vertex
  const tb0 = locate(b, a.directions, 0);
  if (tb0 < 0) degenerate('A\'s first vertex on an arc of B');
  let ta0 = 0;
  while (a.indices[3 * ta0] !== 0 && a.indices[3 * ta0 + 1] !== 0 && a.indices[3 * ta0 + 2] !== 0) ta0++;
  const queueA = growU32(), queueB = growU32();
  const seen = new PairTable(2 * (a.indices.length + b.indices.length));
  queueA.push(ta0); queueB.push(tb0); seen.set(ta0, tb0, 1);
  const ids = new Int32Array(16);
  for (let head = 0; head < queueA.length; head++) {
    const ta = queueA.data[head]!, tb = queueB.data[head]!;
    if (!reached[ta]) { reached[ta] = 1; reachedCount++; }
    if (onProgress && (head & 1023) === 0) onProgress(reachedCount, trianglesA);
    const n = clip(a, ta, b, tb);
    if (n === 0) degenerate('a neighbouring pair that does not overlap');
    const oa = 3 * ta, ob = 3 * tb;
    for (let k = 0; k < n; k++) {
      const code = POLYGON[k]!;
      if (code < 3) {
        const v = a.indices[oa + code]!;
        if (aInB[v]! < 0) aInB[v] = tb;
        ids[k] = v;
      } else if (code < 6) {
        const v = b.indices[ob + code - 3]!;
        if (bInA[v]! < 0) bInA[v] = ta;
        ids[k] = nA + v;
      } else {
        const i = ((code - 6) / 3) | 0, j = (code - 6) % 3;
        const ea = a.adjacency.edge[oa + i]!, eb = b.adjacency.edge[ob + j]!;
        let id = crossings.get(ea, eb);
        if (id < 0) {
          id = nA + nB + crossings.size;
          crossings.set(ea, eb, id);
          const u = a.indices[oa + i]!, w = a.indices[oa + ((i + 1) % 3)]!;
          const p = b.indices[ob + j]!, q = b.indices[ob + ((j + 1) % 3)]!;
          // where the chord (1 - s) u + s w meets B's great circle, det(p, q, x) = 0: s = o_u / (o_u - o_w); likewise t on B
          const ou = orient(b.directions, p, b.directions, q, a.directions, u), ow = orient(b.directions, p, b.directions, q, a.directions, w);
          const op = orient(a.directions, u, a.directions, w, b.directions, p), oq = orient(a.directions, u, a.directions, w, b.directions, q);
          const s = Math.min(1, Math.max(0, ou / (ou - ow))), t = Math.min(1, Math.max(0, op / (op - oq)));
          aFrom.push(u); aTo.push(w); aAt.push(s); bFrom.push(p); bTo.push(q); bAt.push(t);
          const A = a.directions;
          const x = (1 - s) * A[3 * u]! + s * A[3 * w]!, y = (1 - s) * A[3 * u + 1]! + s * A[3 * w + 1]!, z = (1 - s) * A[3 * u + 2]! + s * A[3 * w + 2]!;
          const l = Math.hypot(x, y, z);
          sphere.push(x / l); sphere.push(y / l); sphere.push(z / l);
        }
        ids[k] = id;
      }
      // the face across this polygon edge
      const c = CARRIER[k]!;
      const na = c < 3 ? a.adjacency.neighbour[oa + c]! : ta, nb = c < 3 ? tb : b.adjacency.neighbour[ob + c - 3]!;
      if (seen.get(na, nb) < 0) { seen.set(na, nb, 1); queueA.push(na); queueB.push(nb); }
    }
    for (let k = 1; k + 1 < n; k++) { out.push(ids[0]!); out.push(ids[k]!); out.push(ids[k + 1]!); }
  }
  const vertexCount = nA + nB + crossings.size;
  const indices = out.take();
  onProgress?.(reachedCount, trianglesA);
  // Euler's formula on the sphere, V - E + F = 2 with E = 3F / 2, and every vertex located: a cheap check of the walk
  if (2 * vertexCount - indices.length / 3 !== 4 || aInB.includes(-1) || bInA.includes(-1)) {
    degenerate('a union that is not a sphere');
  }
  return {
    vertexCount, crossingCount: crossings.size, indices, sphere: sphere.take(), aInB, bInA,
    aFrom: aFrom.take(), aTo: aTo.take(), aAt: aAt.take(), bFrom: bFrom.take(), bTo: bTo.take(), bAt: bAt.take(),
  };
}
