/**
 * A path downhill from a point on a surface (the chapter's "Path finding - downhill"): "the
 * cross product of the normal and global up vector defines a vector that lies on the surface
 * perpendicular to the downhill direction. So the cross product of this vector and the normal
 * vector defines the downhill (and uphill) vector": on a face of unit normal n,
 *   downhill = -((n x up) x n) = -(up - (up . n) n)
 * ((n x u) x n = u (n . n) - n (n . u) is the uphill one), up's part along the face, negated.
 * Followed across the face to its edge and on into the next face; where the next face's
 * downhill leads back to the edge (a valley) the path runs down the edge to its lower vertex,
 * and at a vertex it takes the steepest way down, into a face or along an edge. It stops at a
 * local minimum, a level face, or the boundary.
 */
import { InvalidInputError } from '../errors';
import { requireFlatPoints, requireMesh, type TriangleMesh } from '../mesh';
import { requireFinite, requireInteger, type Vec3Like } from '../validate';
import { adjacencyFor, type MeshAdjacency } from './adjacency';
import { GrowingFloats } from './growing';

export interface DownhillOptions {
  /** The global up (default [0, 1, 0]); any length but 0. */
  up?: Vec3Like;
  /** At most this many points (default 10 000): a prefix of the whole path. */
  maxPoints?: number;
  /** createMeshAdjacency(mesh), when it is kept between calls (else built each call). */
  adjacency?: MeshAdjacency;
  /** The face `start` lies on, when known (else the face nearest to `start`, found over all faces). */
  face?: number;
}

/** A face whose downhill is shorter than this (the sine of its slope) is level. */
const LEVEL = 1e-12;
/** A barycentric coordinate below this is 0: the point is on that edge (or at that vertex). */
const ON_EDGE = 1e-12;

/**
 * The downhill path from `start` (a point on `mesh`; taken to the nearest point of its face)
 * along the chapter's -((n x up) x n), 3 numbers a point, first the start. Height along up
 * never increases. Refused: a bad mesh, start or up (fields 'mesh', 'start', 'up'),
 * maxPoints not a whole number >= 1, a face that is not a face index.
 */
export function downhillPath(mesh: TriangleMesh, start: Vec3Like, options: DownhillOptions = {}): Float64Array {
  if (options.adjacency) requireFlatPoints(mesh?.positions, 3, 'mesh.positions'); else requireMesh(mesh);
  const adjacency = adjacencyFor(mesh, options.adjacency);
  if (adjacency.faceCount === 0) throw new InvalidInputError('mesh.indices', 'must hold at least one triangle');
  if (!start || start.length !== 3) throw new InvalidInputError('start', 'must be a point [x, y, z]');
  const s = [requireFinite(start[0]!, 'start'), requireFinite(start[1]!, 'start'), requireFinite(start[2]!, 'start')];
  const up = unitUp(options.up);
  const maxPoints = requireInteger(options.maxPoints ?? 10_000, 1, 2 ** 31 - 1, 'maxPoints');
  const face = options.face === undefined ? undefined : requireInteger(options.face, 0, adjacency.faceCount - 1, 'face');
  return new Descent(mesh, adjacency, up, maxPoints).run(s, face);
}

function unitUp(up: Vec3Like | undefined): [number, number, number] {
  if (up === undefined) return [0, 1, 0];
  if (!up || up.length !== 3) throw new InvalidInputError('up', 'must be a vector [x, y, z]');
  const x = requireFinite(up[0]!, 'up'), y = requireFinite(up[1]!, 'up'), z = requireFinite(up[2]!, 'up');
  const length = Math.hypot(x, y, z);
  if (!(length > 0)) throw new InvalidInputError('up', 'must not be the zero vector', 'zero-length');
  return [x / length, y / length, z / length];
}

class Descent {
  private readonly p: Float64Array;
  private readonly idx: Uint32Array;
  private readonly ux: number; private readonly uy: number; private readonly uz: number;
  private readonly out = new GrowingFloats();
  private last = Infinity;
  /** The barycentric change of the downhill of the last face asked for (see downhillOf). */
  private readonly delta = new Float64Array(3);
  /** Barycentrics of the current point in the current face. */
  private readonly bary = new Float64Array(3);

  constructor(mesh: TriangleMesh, private readonly adjacency: MeshAdjacency, up: [number, number, number], private readonly maxPoints: number) {
    this.p = mesh.positions;
    this.idx = mesh.indices;
    [this.ux, this.uy, this.uz] = up;
  }

  private height(x: number, y: number, z: number): number { return this.ux * x + this.uy * y + this.uz * z; }

  /** Appends a point unless it rises above the last one by more than rounding; false when the path must stop. */
  private append(x: number, y: number, z: number): boolean {
    const h = this.height(x, y, z);
    // a rise of rounding (1e-12 of the point's size): walk on, but keep the path monotone
    if (h > this.last) return h - this.last <= 1e-12 * (Math.abs(x) + Math.abs(y) + Math.abs(z));
    const o = this.out;
    o.push3(x, y, z);
    o.dropRepeat();
    this.last = h;
    return o.length / 3 < this.maxPoints;
  }

  /**
   * Face f's downhill -(up - (up . n) n): in `delta` its barycentric
   * change (dir = b1 (P1 - P0) + b2 (P2 - P0), delta = (-b1 - b2, b1, b2), by the 2 x 2 normal
   * equations of the edges); returns the downhill's length (0 for a level or degenerate face).
   */
  private downhillOf(f: number): number {
    const p = this.p, i0 = 3 * this.idx[3 * f]!, i1 = 3 * this.idx[3 * f + 1]!, i2 = 3 * this.idx[3 * f + 2]!;
    const ax = p[i1]! - p[i0]!, ay = p[i1 + 1]! - p[i0 + 1]!, az = p[i1 + 2]! - p[i0 + 2]!;
    const bx = p[i2]! - p[i0]!, by = p[i2 + 1]! - p[i0 + 1]!, bz = p[i2 + 2]! - p[i0 + 2]!;
    let nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
    const nl = Math.hypot(nx, ny, nz);
    if (!(nl > 0)) return 0;
    nx /= nl; ny /= nl; nz /= nl;
    const un = this.ux * nx + this.uy * ny + this.uz * nz;
    const dx = -(this.ux - un * nx), dy = -(this.uy - un * ny), dz = -(this.uz - un * nz);
    const length = Math.hypot(dx, dy, dz);
    if (!(length > LEVEL)) return 0;
    const aa = ax * ax + ay * ay + az * az, ab = ax * bx + ay * by + az * bz, bb = bx * bx + by * by + bz * bz;
    const ad = ax * dx + ay * dy + az * dz, bd = bx * dx + by * dy + bz * dz;
    const det = aa * bb - ab * ab;
    const b1 = (ad * bb - bd * ab) / det, b2 = (bd * aa - ad * ab) / det;
    this.delta[0] = -b1 - b2; this.delta[1] = b1; this.delta[2] = b2;
    return length;
  }

  run(start: number[], face: number | undefined): Float64Array {
    let f = face ?? this.nearestFace(start);
    if (face !== undefined) this.project(f, start);
    const b = this.bary, p = this.p;
    let vertex = this.cornerAt(f);
    if (vertex >= 0) {
      this.append(p[3 * vertex]!, p[3 * vertex + 1]!, p[3 * vertex + 2]!);
    } else {
      this.appendBary(f);
    }
    const guard = 4 * this.maxPoints + 16;
    for (let steps = 0; steps < guard; steps++) {
      if (vertex >= 0) {
        const next = this.fromVertex(vertex);
        if (next === -1) break;
        if (next >= 0) { vertex = next; continue; }
        // into a face: fromVertex left it in f = faceOut, bary on its far edge
        f = this.faceOut;
        vertex = -1;
        if (!this.appendBary(f)) break;
        const crossed = this.cross(f, this.edgeOut);
        if (crossed === STOP) break;
        if (crossed === AT_VERTEX) { vertex = this.vertexOut; continue; }
        f = crossed;
        continue;
      }
      // across face f from bary along its downhill to the edge it leaves by
      if (this.downhillOf(f) === 0) break;
      const d = this.delta;
      let k = -1, sMin = Infinity;
      for (let c = 0; c < 3; c++) {
        if (d[c]! < 0) {
          const s = b[c]! / -d[c]!;
          if (s < sMin) { sMin = s; k = c; }
        }
      }
      if (k < 0) break;
      for (let c = 0; c < 3; c++) b[c] = Math.max(0, b[c]! + sMin * d[c]!);
      b[k] = 0;
      const sum = b[0]! + b[1]! + b[2]!;
      b[0] = b[0]! / sum; b[1] = b[1]! / sum; b[2] = b[2]! / sum;
      vertex = this.cornerAt(f);
      if (vertex >= 0) {
        if (!this.append(p[3 * vertex]!, p[3 * vertex + 1]!, p[3 * vertex + 2]!)) break;
        continue;
      }
      if (!this.appendBary(f)) break;
      const crossed = this.cross(f, (k + 1) % 3);
      if (crossed === STOP) break;
      if (crossed === AT_VERTEX) { vertex = this.vertexOut; continue; }
      f = crossed;
    }
    return this.out.view().slice();
  }

  private faceOut = -1;
  private edgeOut = -1;
  private vertexOut = -1;

  /** The vertex of face f the current barycentrics are at (two of them 0), or -1. */
  private cornerAt(f: number): number {
    const b = this.bary;
    for (let c = 0; c < 3; c++) if (b[(c + 1) % 3]! <= ON_EDGE && b[(c + 2) % 3]! <= ON_EDGE) return this.idx[3 * f + c]!;
    return -1;
  }

  /** Appends the point of face f at the current barycentrics (see append). */
  private appendBary(f: number): boolean {
    const p = this.p, b = this.bary, i0 = 3 * this.idx[3 * f]!, i1 = 3 * this.idx[3 * f + 1]!, i2 = 3 * this.idx[3 * f + 2]!;
    return this.append(
      b[0]! * p[i0]! + b[1]! * p[i1]! + b[2]! * p[i2]!,
      b[0]! * p[i0 + 1]! + b[1]! * p[i1 + 1]! + b[2]! * p[i2 + 1]!,
      b[0]! * p[i0 + 2]! + b[1]! * p[i1 + 2]! + b[2]! * p[i2 + 2]!,
    );
  }

  /**
   * From the current point on edge e of face f (bary in f), into the face across: that face
   * when its downhill leads away from the edge (bary set in it); else, a valley, down the edge
   * to its lower vertex (AT_VERTEX, vertexOut; the vertex appended). STOP at the boundary, a
   * level face across, a level edge, or the point budget.
   */
  private cross(f: number, e: number): number {
    const across = this.adjacency.across[3 * f + e]!;
    if (across < 0) return STOP;
    const g = (across / 3) | 0, ge = across % 3;
    const a = this.idx[3 * f + e]!, bVertex = this.idx[3 * f + ((e + 1) % 3)]!;
    const la = this.bary[e]!, lb = this.bary[(e + 1) % 3]!;
    if (this.downhillOf(g) === 0) return STOP;
    if (this.delta[(ge + 2) % 3]! > 0) {
      const b = this.bary;
      b[0] = 0; b[1] = 0; b[2] = 0;
      // the shared edge's ends in g: corners ge and ge + 1, in either order
      if (this.idx[3 * g + ge] === a) { b[ge] = la; b[(ge + 1) % 3] = lb; } else { b[ge] = lb; b[(ge + 1) % 3] = la; }
      return g;
    }
    // a valley: down the edge, if it goes down
    const p = this.p;
    const ha = this.height(p[3 * a]!, p[3 * a + 1]!, p[3 * a + 2]!), hb = this.height(p[3 * bVertex]!, p[3 * bVertex + 1]!, p[3 * bVertex + 2]!);
    if (ha === hb) return STOP;
    const lower = ha < hb ? a : bVertex;
    if (!this.append(p[3 * lower]!, p[3 * lower + 1]!, p[3 * lower + 2]!)) return STOP;
    this.vertexOut = lower;
    return AT_VERTEX;
  }

  /**
   * The steepest way down from vertex v: along an edge to a lower neighbour (its drop per unit
   * length) or into a face whose downhill points into its corner at v (drop per unit length
   * = the downhill's length). Returns the neighbour (appended), INTO_FACE (faceOut, edgeOut,
   * bary on the face's far edge), or -1 at a minimum or when the budget is spent.
   */
  private fromVertex(v: number): number {
    const { vertexOffsets, vertexFaces } = this.adjacency;
    const p = this.p, idx = this.idx, hv = this.height(p[3 * v]!, p[3 * v + 1]!, p[3 * v + 2]!);
    let best = 0, bestVertex = -1, bestFace = -1, bestCorner = -1, alpha = 0, beta = 0;
    for (let k = vertexOffsets[v]!; k < vertexOffsets[v + 1]!; k++) {
      const g = vertexFaces[k]!;
      let c = 0;
      while (c < 3 && idx[3 * g + c] !== v) c++;
      for (let j = 1; j <= 2; j++) {
        const w = idx[3 * g + ((c + j) % 3)]!, o = 3 * w;
        const run = Math.hypot(p[o]! - p[3 * v]!, p[o + 1]! - p[3 * v + 1]!, p[o + 2]! - p[3 * v + 2]!);
        const drop = run > 0 ? (hv - this.height(p[o]!, p[o + 1]!, p[o + 2]!)) / run : 0;
        if (drop > best) { best = drop; bestVertex = w; bestFace = -1; }
      }
      const slope = this.downhillOf(g);
      if (slope === 0) continue;
      // at corner c the barycentric change splits the downhill along the corner's two edges
      const toB = this.delta[(c + 1) % 3]!, toC = this.delta[(c + 2) % 3]!;
      if (toB > 0 && toC > 0 && slope > best) {
        best = slope; bestFace = g; bestCorner = c; alpha = toB; beta = toC; bestVertex = -1;
      }
    }
    if (bestFace >= 0) {
      const b = this.bary;
      b[bestCorner] = 0; b[(bestCorner + 1) % 3] = alpha / (alpha + beta); b[(bestCorner + 2) % 3] = beta / (alpha + beta);
      this.faceOut = bestFace;
      this.edgeOut = (bestCorner + 1) % 3;
      return INTO_FACE;
    }
    if (bestVertex < 0) return -1;
    const o = 3 * bestVertex;
    return this.append(p[o]!, p[o + 1]!, p[o + 2]!) ? bestVertex : -1;
  }

  /** The face nearest to `s` over all faces, bary set to the nearest point on it. */
  private nearestFace(s: number[]): number {
    let best = -1, bestDistance = Infinity;
    const keep = new Float64Array(3);
    for (let f = 0; f < this.adjacency.faceCount; f++) {
      const d = this.project(f, s);
      if (d < bestDistance) { bestDistance = d; best = f; keep.set(this.bary); }
    }
    this.bary.set(keep);
    return best;
  }

  /**
   * The nearest point of face f to s, as barycentrics in `bary`; returns the squared distance
   * (the closest point of a triangle by its Voronoi regions, Ericson, Real-Time Collision
   * Detection 5.1.5).
   */
  private project(f: number, s: number[]): number {
    const p = this.p, i0 = 3 * this.idx[3 * f]!, i1 = 3 * this.idx[3 * f + 1]!, i2 = 3 * this.idx[3 * f + 2]!;
    const ax = p[i0]!, ay = p[i0 + 1]!, az = p[i0 + 2]!;
    const abx = p[i1]! - ax, aby = p[i1 + 1]! - ay, abz = p[i1 + 2]! - az;
    const acx = p[i2]! - ax, acy = p[i2 + 1]! - ay, acz = p[i2 + 2]! - az;
    const apx = s[0]! - ax, apy = s[1]! - ay, apz = s[2]! - az;
    const d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
    let v: number, w: number;
    const d3 = d1 - (abx * abx + aby * aby + abz * abz), d4 = d2 - (acx * abx + acy * aby + acz * abz);   // ab . bp, ac . bp
    const d5 = d1 - (abx * acx + aby * acy + abz * acz), d6 = d2 - (acx * acx + acy * acy + acz * acz);   // ab . cp, ac . cp
    const va = d3 * d6 - d5 * d4, vb = d5 * d2 - d1 * d6, vc = d1 * d4 - d3 * d2;
    if (d1 <= 0 && d2 <= 0) { v = 0; w = 0; }
    else if (d3 >= 0 && d4 <= d3) { v = 1; w = 0; }
    else if (vc <= 0 && d1 >= 0 && d3 <= 0) { v = d1 / (d1 - d3); w = 0; }
    else if (d6 >= 0 && d5 <= d6) { v = 0; w = 1; }
    else if (vb <= 0 && d2 >= 0 && d6 <= 0) { v = 0; w = d2 / (d2 - d6); }
    else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) { w = (d4 - d3) / (d4 - d3 + (d5 - d6)); v = 1 - w; }
    else {
      const denom = 1 / (va + vb + vc);
      if (Number.isFinite(denom)) { v = vb * denom; w = vc * denom; } else { v = 0; w = 0; }
    }
    const b = this.bary;
    b[0] = 1 - v - w; b[1] = v; b[2] = w;
    const x = v * abx + w * acx - apx, y = v * aby + w * acy - apy, z = v * abz + w * acz - apz;
    return x * x + y * y + z * z;
  }
}

const STOP = -1, AT_VERTEX = -2, INTO_FACE = -3;
