/**
 * A triangle mesh being cut finer for recursive sheets (sheets.ts): faces are convex polygons,
 * each a piece of one original triangle (so in its plane, and every point of it on the
 * surface), counter-clockwise outside. Two operations change it: a point inserted on an edge
 * (it joins both faces along the edge, which stay convex, with a straight angle there) and a
 * face split along a chord between two of its vertices (two convex faces). Directed edges map
 * to the face on their left.
 */

import { PairTable } from './pairTable';

/**
 * Sine of the angle from a straight line below which a polygon's vertex counts as on its side
 * (not a corner): far above rounding (a point inserted on an edge is on it to 1e-16), and
 * above the bends of sides made of chords through near-collinear points (1e-10 seen).
 */
const FLAT = 1e-9;
/** Twice a triangle's area over its longest edge squared below which it counts as having none. */
const THIN = 1e-12;

export class PolyMesh {
  readonly positions: number[];
  readonly originalCount: number;
  /** Vertex cycles, counter-clockwise; null once split. */
  readonly faces: Array<number[] | null> = [];
  /** Directed edge (u, w) -> the face on its left; -1 once the edge is gone (split by a point). */
  private readonly left: PairTable;

  constructor(positions: Float64Array, indices: Uint32Array) {
    this.positions = Array.from(positions);
    this.originalCount = positions.length / 3;
    this.left = new PairTable(2 * indices.length);
    for (let t = 0; t < indices.length; t += 3) this.addFace([indices[t]!, indices[t + 1]!, indices[t + 2]!]);
  }

  get vertexCount(): number { return this.positions.length / 3; }

  /** The face left of the directed edge u -> w, or -1. */
  faceLeftOf(u: number, w: number): number {
    return this.left.get(u, w);
  }

  private addFace(cycle: number[]): number {
    const f = this.faces.length;
    this.faces.push(cycle);
    for (let k = 0; k < cycle.length; k++) this.left.set(cycle[k]!, cycle[(k + 1) % cycle.length]!, f);
    return f;
  }

  distance(u: number, w: number): number {
    const p = this.positions;
    const x = p[3 * u]! - p[3 * w]!, y = p[3 * u + 1]! - p[3 * w + 1]!, z = p[3 * u + 2]! - p[3 * w + 2]!;
    return Math.sqrt(x * x + y * y + z * z);
  }

  /**
   * Per-vertex scratch for searches (sheetPaths.ts), valid where mark[v] is the search's stamp:
   * no clearing and no maps between the thousands of searches of one merge.
   */
  readonly scratch = { value: new Float64Array(0), link: new Int32Array(0), mark: new Int32Array(0), stamp: 0 };

  /** A new stamp for a search, the scratch grown to every vertex. */
  stamp(): number {
    const s = this.scratch, n = this.vertexCount;
    if (s.mark.length < n) {
      const size = Math.max(n, 2 * s.mark.length);
      const mark = new Int32Array(size); mark.set(s.mark);
      s.value = new Float64Array(size); s.link = new Int32Array(size); s.mark = mark;
    }
    return ++s.stamp;
  }

  /** A new vertex at (1 - t) p_u + t p_w, put into both faces along the edge u w; its index. */
  insertOnEdge(u: number, w: number, t: number): number {
    const p = this.positions, v = this.vertexCount;
    for (let d = 0; d < 3; d++) p.push(p[3 * u + d]! + t * (p[3 * w + d]! - p[3 * u + d]!));
    for (const [a, b] of [[u, w], [w, u]] as const) {
      const f = this.faceLeftOf(a, b);
      if (f < 0) continue;
      const cycle = this.faces[f]!;
      cycle.splice(cycle.indexOf(a) + 1, 0, v);
      this.left.set(a, b, -1);
      this.left.set(a, v, f); this.left.set(v, b, f);
    }
    return v;
  }

  /** A new vertex at the mean of these vertices (of one convex face with three corners among them: inside it); its index. */
  insertAtCenterOf(cycle: number[]): number {
    const p = this.positions, v = this.vertexCount;
    for (let d = 0; d < 3; d++) {
      let s = 0;
      for (const u of cycle) s += p[3 * u + d]!;
      p.push(s / cycle.length);
    }
    return v;
  }

  /** Face f cut along the chord u w (two of its vertices, not neighbours): the two new faces, [u .. w] and [w .. u]. */
  splitFace(f: number, u: number, w: number): [number, number] {
    const cycle = this.faces[f]!, n = cycle.length, a = cycle.indexOf(u), b = cycle.indexOf(w);
    const first: number[] = [], second: number[] = [];
    for (let k = a; ; k = (k + 1) % n) { first.push(cycle[k]!); if (k === b) break; }
    for (let k = b; ; k = (k + 1) % n) { second.push(cycle[k]!); if (k === a) break; }
    this.faces[f] = null;
    return [this.addFace(first), this.addFace(second)];
  }

  /**
   * Whether a polygon goes straight on at vertex a, from neighbour b to neighbour c: the
   * angle at a is pi to within FLAT (b and c on opposite sides of a, on one line). Depends on
   * the directions of a's two edges only, so a point inserted on an edge changes no other
   * vertex's answer. A spike (angle near 0) is a corner.
   */
  flatAt(a: number, b: number, c: number): boolean {
    const p = this.positions;
    const ux = p[3 * b]! - p[3 * a]!, uy = p[3 * b + 1]! - p[3 * a + 1]!, uz = p[3 * b + 2]! - p[3 * a + 2]!;
    const vx = p[3 * c]! - p[3 * a]!, vy = p[3 * c + 1]! - p[3 * a + 1]!, vz = p[3 * c + 2]! - p[3 * a + 2]!;
    if (ux * vx + uy * vy + uz * vz >= 0) return false;
    const cross = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    return cross <= FLAT * Math.hypot(ux, uy, uz) * Math.hypot(vx, vy, vz);
  }

  /** Whether the triangle a b c has (next to) no area: twice it at most THIN times its longest edge squared. */
  thin(a: number, b: number, c: number): boolean {
    const p = this.positions;
    const ux = p[3 * b]! - p[3 * a]!, uy = p[3 * b + 1]! - p[3 * a + 1]!, uz = p[3 * b + 2]! - p[3 * a + 2]!;
    const vx = p[3 * c]! - p[3 * a]!, vy = p[3 * c + 1]! - p[3 * a + 1]!, vz = p[3 * c + 2]! - p[3 * a + 2]!;
    const cross = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    return cross <= THIN * Math.max(ux * ux + uy * uy + uz * uz, vx * vx + vy * vy + vz * vz, (vx - ux) ** 2 + (vy - uy) ** 2 + (vz - uz) ** 2);
  }

  /** How many vertices of the cycle are corners (where it does not go straight on). */
  corners(cycle: number[]): number {
    const n = cycle.length;
    let count = 0;
    for (let k = 0; k < n; k++) if (!this.flatAt(cycle[k]!, cycle[(k + n - 1) % n]!, cycle[(k + 1) % n]!)) count++;
    return count;
  }

  /** Whether cutting face f along the chord u w leaves two faces of three corners or more (real polygons). */
  canSplit(f: number, u: number, w: number): boolean {
    const cycle = this.faces[f]!, n = cycle.length, a = cycle.indexOf(u), b = cycle.indexOf(w);
    if (a < 0 || b < 0 || a === b || (a + 1) % n === b || (b + 1) % n === a) return false;
    const part = (from: number, to: number): number[] => { const out: number[] = []; for (let k = from; ; k = (k + 1) % n) { out.push(cycle[k]!); if (k === to) break; } return out; };
    return this.corners(part(a, b)) >= 3 && this.corners(part(b, a)) >= 3;
  }

  /**
   * The sides of face f's polygon (runs of vertices on one line between corners), as two side
   * numbers per vertex position: a corner is on the side ending and the side starting there, a
   * vertex on a straight stretch on its one side twice. A chord between two vertices that share
   * a side would run along it; canSplit tells the rest.
   */
  sides(f: number): Int32Array {
    const cycle = this.faces[f]!, n = cycle.length;
    const corner = cycle.map((v, k) => !this.flatAt(v, cycle[(k + n - 1) % n]!, cycle[(k + 1) % n]!));
    const start = corner.indexOf(true);
    const out = new Int32Array(2 * n);
    let side = 0;
    for (let s = 0; s < n; s++) {
      const k = (start + s) % n;
      if (s > 0 && corner[k]) { out[2 * k] = side; side++; out[2 * k + 1] = side; }
      else { out[2 * k] = side === 0 && s === 0 ? -1 : side; out[2 * k + 1] = side; }
    }
    // the first corner also ends the last side
    out[2 * start] = side;
    return out;
  }
}
