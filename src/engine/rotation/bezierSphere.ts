import { bisect, double } from './operators';
import { dot, sphereAngle } from './quaternion';
import { doubleArray } from '../curves/curve';
import { keyAt } from './keys';
import { slerp, slerpUnit } from './slerp';
import { PIO2_1, PIO2_1T, QUARTER_PI } from './trig';

const scratch = new Float64Array(4);
const phantom = new Float64Array(4);
// de Casteljau's levels, as views made once (a sample makes no array)
const level1 = new Float64Array(12);
const level2 = new Float64Array(8);
const p01 = level1.subarray(0, 4), p12 = level1.subarray(4, 8), p23 = level1.subarray(8, 12);
const p012 = level2.subarray(0, 4), p123 = level2.subarray(4, 8);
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
 * (slerp rearranged about the unit tangent t) and costs one sine and one cosine, by the
 * inline polynomials of trig.ts (w <= pi/2: each arc is the shorter one).
 */
export class BezierSphere {
  readonly segmentCount: number;
  /**
   * Per segment, for the arcs q_n -> a_n, a_n -> b_{n+1}, b_{n+1} -> q_{n+1}: start p (4),
   * tangent t (4), angle w (1); the arc's point at v is p cos(v w) + t sin(v w), v w in [0, pi/2].
   */
  private readonly arcs: number[];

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
    const arcs = new Float64Array(this.segmentCount * 27);
    for (let n = 0; n < this.segmentCount; n++) {
      const points = [keyAt(keys, n), outgoing.subarray(n * 4, n * 4 + 4), incoming.subarray(n * 4 + 4, n * 4 + 8), keyAt(keys, n + 1)];
      for (let k = 0; k < 3; k++) writeArc(arcs, n * 27 + k * 9, points[k]!, points[k + 1]!);
    }
    // read by every sample, as a plain array of doubles (see doubleArray)
    this.arcs = doubleArray(arcs);
  }

  /** The four control points of segment n: q_n, a_n, b_{n+1}, q_{n+1} (for drawing the construction). */
  controlPoints(n: number): Float64Array[] {
    // the three arcs start at q_n, a_n and b_{n+1}
    const o = n * 27;
    return [keyAt(this.keys, n).slice(), Float64Array.from(this.arcs.slice(o + 9, o + 13)), Float64Array.from(this.arcs.slice(o + 18, o + 22)), keyAt(this.keys, n + 1).slice()];
  }

  at(segment: number, v: number, out: Float64Array): Float64Array {
    // de Casteljau's construction starts and ends at the keys: return them exactly
    if (v === 0) return copy(out, this.keys, segment * 4);
    if (v === 1) return copy(out, this.keys, segment * 4 + 4);
    // the first level: on each arc p cos(v w) + t sin(v w), v w in [0, pi/2]. The sine and
    // cosine are trig.ts's (fdlibm's kernels on [0, pi/4], on pi/2 - v w in two parts above
    // it), written out here: called, V8 would inline them into at() and at() into the spline's
    // sampler, past its inlining budget, and leave the kernels out of line with boxed doubles
    const arcs = this.arcs;
    for (let k = 0, o = segment * 27; k < 12; k += 4, o += 9) {
      const w = arcs[o + 8]! * v;
      // sin and cos of x + y: x + y = w, or pi/2 - w with the two swapped
      const upper = w > QUARTER_PI;
      let x = w, y = 0;
      if (upper) {
        const t = PIO2_1 - w;
        x = t + PIO2_1T;
        y = (t - x) + PIO2_1T;
      }
      const z = x * x, z3 = z * x, z4 = z * z;
      const rs = (8.33333333332248946124e-03 + z * -1.98412698298579493134e-04)
        + z4 * ((2.75573137070700676789e-06 + z * -2.50507602534068634195e-08) + z4 * 1.58969099521155010221e-10);
      const sin = x - ((z * (0.5 * y - z3 * rs) - y) - z3 * -1.66666666666666324348e-01);
      const rc = z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 + z * 2.48015872894767294178e-05))
        + z4 * z4 * (-2.75573143513906633035e-07 + z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
      const hz = 0.5 * z, h = 1 - hz;
      const cos = h + (((1 - h) - hz) + (z * rc - x * y));
      const c = upper ? sin : cos, s = upper ? cos : sin;
      level1[k] = c * arcs[o]! + s * arcs[o + 4]!;
      level1[k + 1] = c * arcs[o + 1]! + s * arcs[o + 5]!;
      level1[k + 2] = c * arcs[o + 2]! + s * arcs[o + 6]!;
      level1[k + 3] = c * arcs[o + 3]! + s * arcs[o + 7]!;
    }
    // slerpUnit, not slerp: at() is past V8's budget for inlining slerp, whose near-arc test
    // would then only be done a second time, out of line (measured: 3.9 slerps a sample with
    // slerp, 3.6 with slerpArc, in the bench's section 8); and not slerpArc, whose unit checks
    // these points (the first level's, unit to rounding) need not pass again
    slerpUnit(p012, p01, p12, v);
    slerpUnit(p123, p12, p23, v);
    return slerpUnit(out, p012, p123, v);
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

function copy(out: Float64Array, q: Float64Array, o: number): Float64Array {
  out[0] = q[o]!; out[1] = q[o + 1]!; out[2] = q[o + 2]!; out[3] = q[o + 3]!;
  return out;
}
