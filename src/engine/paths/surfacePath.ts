/**
 * A path across a surface between two of its vertices (the chapter's "Path finding"): the
 * plane that contains both points and is "generally perpendicular to the surface", its normal
 * (P_to - P_from) x (n_from + n_to) with n the vertex normals (the chapter's "average of the
 * two vertex normals"), cut with the mesh's faces. Not the shortest path, "a reasonable path"
 * (on a sphere: a great circle).
 *
 * The cut is walked face to face, as marching triangles walks a contour: every vertex is on
 * the negative side of the plane or not (on it or positive; a vertex within rounding of the
 * plane, and the two end vertices, count as on it), an edge whose ends differ is crossed at the
 * point where the plane meets it, and a face has no crossed edge or two, so the crossed edges
 * form chains through the faces. Each chain through `from` is walked once both ways (a loop on
 * a closed mesh, boundary to boundary on an open one); the parts between `from` and `to` are
 * the candidate paths, and the shortest is returned (on a closed mesh, the shorter way round).
 * A vertex on the plane is met as the crossing point of its edges to the negative side, so a
 * path that runs along edges (a meridian of a symmetric sphere) passes through their vertices.
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints, requireMesh, vertexNormals, type TriangleMesh } from '../mesh';
import { requireInteger } from '../validate';
import { adjacencyFor, type MeshAdjacency } from './adjacency';
import { GrowingFloats, GrowingInts } from './growing';

export interface SurfacePathOptions {
  /** createMeshAdjacency(mesh), when it is kept between calls (else built each call). */
  adjacency?: MeshAdjacency;
  /** vertexNormals(mesh), when they are kept between calls (else computed each call). */
  normals?: Float64Array;
}

/** Tags of a crossed edge: incident to `from`, to `to`, or neither. */
const OTHER = 0, FROM = 1, TO = 2;

/**
 * The path across `mesh` from vertex `from` to vertex `to` along the chapter's plane (see the
 * file's comment): 3 numbers a point, first P_from, last P_to, every point on the plane and on
 * an edge of the mesh. Refused, field 'to', where from = to, the plane is undefined (the two
 * normals cancel or lie along the chord) or no walk along the plane joins them; 'from' / 'to'
 * that are not vertex indices are refused under their own names.
 */
export function surfacePath(mesh: TriangleMesh, from: number, to: number, options: SurfacePathOptions = {}): Float64Array {
  const count = options.adjacency ? requireFlatPoints(mesh?.positions, 3, 'mesh.positions') : requireMesh(mesh);
  const adjacency = adjacencyFor(mesh, options.adjacency);
  requireInteger(from, 0, count - 1, 'from');
  requireInteger(to, 0, count - 1, 'to');
  if (from === to) throw new InvalidInputError('to', `must differ from 'from' (both are vertex ${from})`);
  const normals = options.normals ?? vertexNormals(mesh);
  if (!(normals instanceof Float64Array) || normals.length !== 3 * count) {
    throw new InvalidInputError('normals', `must be a Float64Array of 3 numbers a vertex (${3 * count}), as vertexNormals(mesh) gives`);
  }
  const walk = new PlaneWalk(mesh, adjacency, normals, from, to);
  return walk.path();
}

class PlaneWalk {
  private readonly p: Float64Array;
  private readonly idx: Uint32Array;
  private readonly nx: number; private readonly ny: number; private readonly nz: number;
  private readonly eps: number;
  /** Half-edges (3 face + edge) of the crossings of the chain being walked, in order, and their tags. */
  private readonly chain = new GrowingInts();
  private readonly back = new GrowingInts();
  private readonly points = new GrowingFloats();

  constructor(mesh: TriangleMesh, private readonly adjacency: MeshAdjacency, normals: Float64Array,
    private readonly from: number, private readonly to: number) {
    const p = (this.p = mesh.positions);
    this.idx = mesh.indices;
    const a = 3 * from, b = 3 * to;
    const cx = p[b]! - p[a]!, cy = p[b + 1]! - p[a + 1]!, cz = p[b + 2]! - p[a + 2]!;
    const sx = normals[a]! + normals[b]!, sy = normals[a + 1]! + normals[b + 1]!, sz = normals[a + 2]! + normals[b + 2]!;
    const nx = cy * sz - cz * sy, ny = cz * sx - cx * sz, nz = cx * sy - cy * sx;
    const chord = Math.hypot(cx, cy, cz), length = Math.hypot(nx, ny, nz);
    const sum = Math.hypot(sx, sy, sz);
    if (!(sum > 1e-9) || !(length > 1e-9 * chord * sum)) {
      throw new InvalidInputError('to', `the plane through vertices ${from} and ${to} is undefined: the sum of their normals is zero or lies along the chord between them`);
    }
    this.nx = nx / length; this.ny = ny / length; this.nz = nz / length;
    this.eps = 1e-12 * (chord + Math.max(Math.hypot(p[a]!, p[a + 1]!, p[a + 2]!), Math.hypot(p[b]!, p[b + 1]!, p[b + 2]!)));
  }

  /** Signed distance of vertex v from the plane, 0 for the ends and within rounding of it. */
  private side(v: number): number {
    if (v === this.from || v === this.to) return 0;
    const p = this.p, o = 3 * v, f = 3 * this.from;
    const d = this.nx * (p[o]! - p[f]!) + this.ny * (p[o + 1]! - p[f + 1]!) + this.nz * (p[o + 2]! - p[f + 2]!);
    return Math.abs(d) <= this.eps ? 0 : d;
  }

  private crossed(half: number): boolean {
    const f = half - (half % 3), e = half % 3;
    return (this.side(this.idx[half]!) < 0) !== (this.side(this.idx[f + ((e + 1) % 3)]!) < 0);
  }

  private tag(half: number): number {
    const f = half - (half % 3), a = this.idx[half]!, b = this.idx[f + ((half % 3) + 1) % 3]!;
    return a === this.from || b === this.from ? FROM : a === this.to || b === this.to ? TO : OTHER;
  }

  /** The point where the plane crosses half-edge `half`, appended to `points`. */
  private crossing(half: number): void {
    const f = half - (half % 3);
    let a = this.idx[half]!, b = this.idx[f + ((half % 3) + 1) % 3]!;
    let da = this.side(a), db = this.side(b);
    if (da >= 0) { const t = a; a = b; b = t; const s = da; da = db; db = s; }
    const p = this.p, oa = 3 * a, ob = 3 * b;
    if (db === 0) { this.points.push3(p[ob]!, p[ob + 1]!, p[ob + 2]!); return; }
    const t = da / (da - db);
    this.points.push3(p[oa]! + t * (p[ob]! - p[oa]!), p[oa + 1]! + t * (p[ob + 1]! - p[oa + 1]!), p[oa + 2]! + t * (p[ob + 2]! - p[oa + 2]!));
  }

  /** From half-edge `entry` into its face, the crossings on to the boundary or back to `stop`; true when it came back (a loop). */
  private walk(entry: number, stop: number, into: GrowingInts): boolean {
    const across = this.adjacency.across;
    for (let steps = 0; steps <= across.length; steps++) {
      const f = entry - (entry % 3);
      let exit = -1;
      for (let e = 0; e < 3; e++) if (f + e !== entry && this.crossed(f + e)) { exit = f + e; break; }
      if (exit < 0) return false;
      if (exit === stop) return true;
      into.push(exit);
      entry = across[exit]!;
      if (entry < 0) return false;
    }
    return false;
  }

  path(): Float64Array {
    const { vertexOffsets, vertexFaces, across } = this.adjacency;
    const seen: number[] = [];
    let best: Float64Array | null = null, bestLength = Infinity;
    for (let k = vertexOffsets[this.from]!; k < vertexOffsets[this.from + 1]!; k++) {
      const f = 3 * vertexFaces[k]!;
      for (let e = 0; e < 3; e++) {
        const seed = f + e;
        if (this.tag(seed) !== FROM || !this.crossed(seed)) continue;
        const twin = across[seed]!, id = twin >= 0 ? Math.min(seed, twin) : seed;
        if (seen.includes(id)) continue;
        this.chain.clear(); this.back.clear();
        this.chain.push(seed);
        const closed = this.walk(seed, twin, this.chain);
        if (!closed && twin >= 0) this.walk(twin, seed, this.back);
        const halves = this.linear();
        for (let i = 0; i < halves.length; i++) {
          if (this.tag(halves[i]!) === FROM) { const t = across[halves[i]!]!; seen.push(t >= 0 ? Math.min(halves[i]!, t) : halves[i]!); }
        }
        const found = this.shortest(halves, closed);
        if (found && found.length < bestLength) { best = found.path; bestLength = found.length; }
      }
    }
    if (!best) throw new InvalidInputError('to', `no walk along the plane through vertices ${this.from} and ${this.to} joins them`);
    return best;
  }

  /** The chain as one sequence of half-edges: the backward part reversed, then the forward part. */
  private linear(): Int32Array {
    const b = this.back.view(), c = this.chain.view();
    const out = new Int32Array(b.length + c.length);
    for (let i = 0; i < b.length; i++) out[i] = b[b.length - 1 - i]!;
    out.set(c, b.length);
    return out;
  }

  /**
   * Of the stretches of the chain that run from a crossing at `from` to one at `to` with
   * neither in between (either way along it; round the end of a loop too), the shortest
   * as a path, P_from first and P_to last.
   */
  private shortest(halves: Int32Array, closed: boolean): { path: Float64Array; length: number } | null {
    const n = halves.length;
    const tags = new Uint8Array(n);
    for (let i = 0; i < n; i++) tags[i] = this.tag(halves[i]!);
    let best: { path: Float64Array; length: number } | null = null;
    for (let i = 0; i < n; i++) {
      const here = tags[i]!, next = closed ? tags[(i + 1) % n]! : i + 1 < n ? tags[i + 1]! : OTHER;
      // a stretch starts where a FROM or TO run ends
      if (here === OTHER || next === here) continue;
      const end = here === FROM ? TO : FROM;
      let j = i + 1, steps = 0;
      while (steps < n && (closed || j < n) && tags[j % n] === OTHER) { j++; steps++; }
      if (!(closed || j < n) || tags[j % n] !== end) continue;
      const candidate = this.stretch(halves, i + 1, j, here === TO);
      if (!best || candidate.length < best.length) best = candidate;
    }
    return best;
  }

  /** The path over the crossings halves[start .. end) (indices mod n), reversed when it runs from `to`. */
  private stretch(halves: Int32Array, start: number, end: number, reversed: boolean): { path: Float64Array; length: number } {
    const n = halves.length, p = this.p, pts = this.points;
    pts.clear();
    const a = 3 * (reversed ? this.to : this.from), z = 3 * (reversed ? this.from : this.to);
    pts.push3(p[a]!, p[a + 1]!, p[a + 2]!);
    for (let i = start; i < end; i++) {
      this.crossing(halves[i % n]!);
      pts.dropRepeat();
    }
    pts.push3(p[z]!, p[z + 1]!, p[z + 2]!);
    pts.dropRepeat();
    const v = pts.view();
    const path = new Float64Array(v.length);
    if (reversed) {
      for (let o = 0; o < v.length; o += 3) path.set(v.subarray(o, o + 3), v.length - 3 - o);
    } else {
      path.set(v);
    }
    let length = 0;
    for (let o = 3; o < path.length; o += 3) length += Math.hypot(path[o]! - path[o - 3]!, path[o + 1]! - path[o - 2]!, path[o + 2]! - path[o - 1]!);
    return { path, length };
  }
}
