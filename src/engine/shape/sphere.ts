/**
 * What the sphere-based correspondences share: the orientation of three directions
 * (det[a; b; c] = a . (b x c), positive when a, b, c turn counter-clockwise seen from outside
 * the unit sphere), a mesh's triangle neighbours and edge numbers, and the test that unit
 * directions given a closed mesh's vertices embed it on the sphere (every triangle turned
 * counter-clockwise, the whole sphere covered once).
 */
import { InvalidInputError } from '../errors';
import { PairTable } from './pairTable';

/**
 * Below this |det| (of unit vectors) an orientation counts as degenerate: three directions
 * on one great circle to 1e-12, e.g. a vertex on the other mesh's arc, or two meshes sharing
 * a direction. The merge then perturbs (spherical.ts); well above rounding (about 1e-16), so
 * every sign it does take is certain and two evaluations of one sign agree.
 */
export const NEAR_ZERO = 1e-12;

/** Thrown by a merge step that met a degenerate sign; the caller perturbs and starts again. */
export class DegenerateOnSphere extends Error {
  constructor(what: string) {
    super(what);
    this.name = 'DegenerateOnSphere';
  }
}

/** det[p_i; q_j; r_k] for directions stored 3 a point (i, j, k are point indices). */
export function orient(p: Float64Array, i: number, q: Float64Array, j: number, r: Float64Array, k: number): number {
  const a = 3 * i, b = 3 * j, c = 3 * k;
  const ax = p[a]!, ay = p[a + 1]!, az = p[a + 2]!;
  const bx = q[b]!, by = q[b + 1]!, bz = q[b + 2]!;
  const cx = r[c]!, cy = r[c + 1]!, cz = r[c + 2]!;
  return ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
}

/** The sign of orient, +1 or -1; throws DegenerateOnSphere when |det| <= NEAR_ZERO. */
export function orientSign(p: Float64Array, i: number, q: Float64Array, j: number, r: Float64Array, k: number): number {
  const d = orient(p, i, q, j, r, k);
  if (d > NEAR_ZERO) return 1;
  if (d < -NEAR_ZERO) return -1;
  throw new DegenerateOnSphere('three directions on one great circle');
}

/** A closed, consistently oriented triangle mesh's connectivity (edge k of triangle t runs from corner k to k + 1). */
export interface Adjacency {
  /** Per triangle edge 3t + k: the triangle on its other side. */
  readonly neighbour: Int32Array;
  /** Per triangle edge 3t + k: its edge number (both sides share it), 0 .. edgeCount - 1. */
  readonly edge: Int32Array;
  readonly edgeCount: number;
}

/**
 * Neighbours and edge numbers; refused (field `field`) unless every directed edge is in
 * exactly one triangle and its reverse in exactly one other (closed, manifold, one
 * orientation), and no triangle repeats a vertex.
 */
export function meshAdjacency(indices: Uint32Array, field: string): Adjacency {
  const count = indices.length / 3;
  const neighbour = new Int32Array(3 * count).fill(-1), edge = new Int32Array(3 * count).fill(-1);
  const directed = new PairTable(indices.length);
  for (let t = 0; t < count; t++) {
    for (let k = 0; k < 3; k++) {
      const u = indices[3 * t + k]!, w = indices[3 * t + ((k + 1) % 3)]!;
      if (u === w) throw new InvalidInputError(field, `triangle ${t} repeats vertex ${u}`, 'invalid', { triangle: t });
      const before = directed.get(u, w);
      if (before >= 0) {
        throw new InvalidInputError(field, `the edge from vertex ${u} to ${w} is in two triangles the same way round (${(before / 3) | 0} and ${t}): not one closed, consistently oriented surface`, 'invalid', { triangle: t });
      }
      directed.set(u, w, 3 * t + k);
    }
  }
  let edges = 0;
  for (let t = 0; t < count; t++) {
    for (let k = 0; k < 3; k++) {
      const o = 3 * t + k;
      if (neighbour[o]! >= 0) continue;
      const u = indices[o]!, w = indices[3 * t + ((k + 1) % 3)]!;
      const other = directed.get(w, u);
      if (other < 0) {
        throw new InvalidInputError(field, `the edge from vertex ${u} to ${w} has a triangle on one side only (${t}): the surface is not closed`, 'invalid', { triangle: t });
      }
      neighbour[o] = (other / 3) | 0; neighbour[other] = t;
      edge[o] = edges; edge[other] = edges;
      edges++;
    }
  }
  return { neighbour, edge, edgeCount: edges };
}

/**
 * Unit direction per vertex into a new array: (p - center) / |p - center|, and |p - center|
 * into `radii`. Refused (field `field`) where a vertex is at the center.
 */
export function centralDirections(positions: Float64Array, center: ArrayLike<number>, radii: Float64Array, field: string): Float64Array {
  const n = positions.length / 3;
  const out = new Float64Array(3 * n);
  const cx = center[0]!, cy = center[1]!, cz = center[2]!;
  for (let v = 0; v < n; v++) {
    const x = positions[3 * v]! - cx, y = positions[3 * v + 1]! - cy, z = positions[3 * v + 2]! - cz;
    const r = Math.hypot(x, y, z);
    if (!(r > 0)) throw new InvalidInputError(field, `vertex ${v} is at the center (${cx}, ${cy}, ${cz}): it has no direction`, 'invalid', { vertex: v });
    out[3 * v] = x / r; out[3 * v + 1] = y / r; out[3 * v + 2] = z / r;
    radii[v] = r;
  }
  return out;
}

/**
 * The area of the spherical triangle a, b, c (unit vectors, point indices): Van Oosterom and
 * Strackee (1983), tan(E / 2) = det / (1 + a.b + b.c + c.a), signed like det.
 */
export function sphericalArea(p: Float64Array, i: number, j: number, k: number): number {
  const a = 3 * i, b = 3 * j, c = 3 * k;
  const ab = p[a]! * p[b]! + p[a + 1]! * p[b + 1]! + p[a + 2]! * p[b + 2]!;
  const bc = p[b]! * p[c]! + p[b + 1]! * p[c + 1]! + p[b + 2]! * p[c + 2]!;
  const ca = p[c]! * p[a]! + p[c + 1]! * p[a + 1]! + p[c + 2]! * p[a + 2]!;
  return 2 * Math.atan2(orient(p, i, p, j, p, k), 1 + ab + bc + ca);
}

/** How many triangles of `indices` are not counter-clockwise on the sphere by more than NEAR_ZERO. */
export function flipCount(directions: Float64Array, indices: Uint32Array): number {
  let flipped = 0;
  for (let t = 0; t < indices.length; t += 3) {
    if (!(orient(directions, indices[t]!, directions, indices[t + 1]!, directions, indices[t + 2]!) > NEAR_ZERO)) flipped++;
  }
  return flipped;
}

/**
 * How many triangles of `indices` are not turned counter-clockwise on the sphere by more
 * than NEAR_ZERO (flipped, or edge-on), and the total signed spherical area.
 */
export function sphereFlips(directions: Float64Array, indices: Uint32Array): { flipped: number; first: number; area: number } {
  let flipped = 0, first = -1, area = 0;
  for (let t = 0; t < indices.length; t += 3) {
    const a = indices[t]!, b = indices[t + 1]!, c = indices[t + 2]!;
    if (!(orient(directions, a, directions, b, directions, c) > NEAR_ZERO)) {
      if (first < 0) first = t / 3;
      flipped++;
    }
    area += sphericalArea(directions, a, b, c);
  }
  return { flipped, first, area };
}

/**
 * Throws (field `field`) unless the directions embed the closed mesh on the sphere: every
 * triangle counter-clockwise (det > NEAR_ZERO) and the areas summing to 4 pi (then the map
 * is a covering of degree 1, one-to-one). `why` says what the directions are, for the message.
 */
export function requireSphereEmbedding(directions: Float64Array, indices: Uint32Array, field: string, why: string): void {
  const { flipped, first, area } = sphereFlips(directions, indices);
  if (flipped > 0) {
    throw new InvalidInputError(field, `${why}: ${flipped} of ${indices.length / 3} triangles are turned over or edge-on on the sphere (the first is triangle ${first})`,
      'invalid', { flipped, triangle: first });
  }
  const turns = area / (4 * Math.PI);
  if (Math.abs(turns - 1) > 1e-6) {
    throw new InvalidInputError(field, `${why}: its triangles cover the sphere ${Number(turns.toPrecision(4))} times, not once`, 'invalid', { turns });
  }
}
