import { bisect, double } from './operators';
import { dot, sphereAngle } from './quaternion';
import { keyAt } from './keys';
import { slerp, slerpFlat } from './slerp';

const scratch = new Float64Array(4);
const phantom = new Float64Array(4);
const level1 = new Float64Array(12);
const level2 = new Float64Array(8);
const flipped = new Float64Array(4);
const tangentPoint = new Float64Array(4);

/**
 * Shoemake's Bezier curve on the sphere through the keys (Shoemake 1985; the chapter's
 * "Bezier interpolation" with quaternion operators). Interior control points, as for
 * Catmull-Rom: a_n = slerp(q_n, bisect(double(q_{n-1}, q_n), q_{n+1}), 1/3) and
 * b_n = double(a_n, q_n); the end keys use reflected phantom keys q_{-1} = double(q_1, q_0)
 * and q_N = double(q_{N-2}, q_{N-1}). Segment n is the cubic q_n, a_n, b_{n+1}, q_{n+1},
 * evaluated by de Casteljau's construction with slerp at every step. The first level's
 * three arcs have fixed ends per segment, so each is kept as p cos(v w) + t sin(v w)
 * (slerp rearranged about the unit tangent t) and costs one sine and one cosine.
 */
export class BezierSphere {
  readonly segmentCount: number;
  /** Per segment, for the arcs q_n -> a_n, a_n -> b_{n+1}, b_{n+1} -> q_{n+1}: start (4), tangent (4), angle (1). */
  private readonly arcs: Float64Array;

  /**
   * `spacing`: per key the scales of its outgoing and incoming tangents (see
   * createQuaternionSpline's keyTimesSec), or null for evenly spaced keys.
   */
  constructor(private readonly keys: Float64Array, spacing: Float64Array | null = null) {
    const count = keys.length / 4;
    this.segmentCount = count - 1;
    const outgoing = new Float64Array(count * 4);
    const incoming = new Float64Array(count * 4);
    for (let n = 0; n < count; n++) {
      const q = keyAt(keys, n);
      const before = n > 0 ? keyAt(keys, n - 1) : double(phantom, keyAt(keys, 1), q);
      const after = n < count - 1 ? keyAt(keys, n + 1) : double(new Float64Array(4), keyAt(keys, count - 2), q);
      // the tangent point, then a_n a third of the way to it and b_n as far the other way
      // (b_n = double(a_n, q_n) when both tangents have the same length)
      bisect(tangentPoint, double(scratch, before, q), after);
      slerp(outgoing.subarray(n * 4, n * 4 + 4), q, tangentPoint, (spacing ? spacing[n * 2]! : 1) / 3);
      slerp(incoming.subarray(n * 4, n * 4 + 4), q, double(scratch, tangentPoint, q), (spacing ? spacing[n * 2 + 1]! : 1) / 3);
    }
    this.arcs = new Float64Array(this.segmentCount * 27);
    for (let n = 0; n < this.segmentCount; n++) {
      const points = [keyAt(keys, n), outgoing.subarray(n * 4, n * 4 + 4), incoming.subarray(n * 4 + 4, n * 4 + 8), keyAt(keys, n + 1)];
      for (let k = 0; k < 3; k++) writeArc(this.arcs, n * 27 + k * 9, points[k]!, points[k + 1]!);
    }
  }

  /** The four control points of segment n: q_n, a_n, b_{n+1}, q_{n+1} (for drawing the construction). */
  controlPoints(n: number): Float64Array[] {
    // the three arcs start at q_n, a_n and b_{n+1}
    const o = n * 27;
    return [keyAt(this.keys, n).slice(), this.arcs.slice(o + 9, o + 13), this.arcs.slice(o + 18, o + 22), keyAt(this.keys, n + 1).slice()];
  }

  at(segment: number, v: number, out: Float64Array): Float64Array {
    // de Casteljau's construction starts and ends at the keys: return them exactly
    if (v === 0) return copy(out, this.keys, segment * 4);
    if (v === 1) return copy(out, this.keys, segment * 4 + 4);
    const o = segment * 27;
    arcPoint(level1, 0, this.arcs, o, v);
    arcPoint(level1, 4, this.arcs, o + 9, v);
    arcPoint(level1, 8, this.arcs, o + 18, v);
    slerpFlat(level2, 0, level1, 0, level1, 4, v, true);
    slerpFlat(level2, 4, level1, 4, level1, 8, v, true);
    return slerpFlat(out, 0, level2, 0, level2, 4, v, true);
  }
}

/**
 * Stores the arc p -> q as p, the unit tangent t (orthogonal to p, towards q) and the angle
 * w, taking -q where it is nearer, as slerp does.
 */
function writeArc(arcs: Float64Array, o: number, p: Float64Array, q: Float64Array): void {
  const sign = dot(p, q) < 0 ? -1 : 1;
  for (let i = 0; i < 4; i++) flipped[i] = sign * q[i]!;
  const w = sphereAngle(p, flipped);
  const c = Math.cos(w), s = Math.sin(w);
  for (let i = 0; i < 4; i++) {
    arcs[o + i] = p[i]!;
    arcs[o + 4 + i] = s > 1e-300 ? (flipped[i]! - c * p[i]!) / s : 0;
  }
  arcs[o + 8] = w;
}

function arcPoint(out: Float64Array, at: number, arcs: Float64Array, o: number, v: number): void {
  const w = arcs[o + 8]! * v;
  const c = Math.cos(w), s = Math.sin(w);
  for (let i = 0; i < 4; i++) out[at + i] = c * arcs[o + i]! + s * arcs[o + 4 + i]!;
}

function copy(out: Float64Array, q: Float64Array, o: number): Float64Array {
  out[0] = q[o]!; out[1] = q[o + 1]!; out[2] = q[o + 2]!; out[3] = q[o + 3]!;
  return out;
}
