import { hasPolynomialSegments, type Curve } from '../curves/curve';
import { InvalidInputError } from '../errors';
import { requireFinite } from '../validate';
import { gaussLegendre, type GaussLegendreRule } from './gaussLegendre';
import type { LengthTable } from './lengthTable';
import { buildLengthTable, defaultTolerance, type ArcLengthMethod, type ArcLengthOptions } from './methods';
import { gaussSegmentLength } from './quadrature';
import { segmentSpeed, segmentSpeedSlope, type SegmentSpeed } from './segmentSpeed';

/** The map between curve parameter u and distance s along the curve. */
export interface ArcLengthParameterization {
  readonly method: ArcLengthMethod;
  readonly length: number;
  /** s(u): distance from the start of the curve to P(u). */
  distanceAt(u: number): number;
  /** u(s): the parameter at distance s in [0, length]; the inverse of distanceAt. */
  parameterAt(s: number): number;
  /** The method's table, normalized as the chapter suggests: u and s both run from 0 to 1. */
  table(): { u: Float64Array; s: Float64Array };
}

export type ParameterizeOptions = Omit<ArcLengthOptions, 'from' | 'to'>;

const MAX_NEWTON_STEPS = 60;

/**
 * Reparameterization by arc length, u = U(s) (the chapter's step 2). The table of the
 * chosen method brackets s; inside a leaf, the chord-summing methods interpolate their
 * table linearly (as the chapter does), and the Gauss methods solve s(u) = s by Newton's
 * method on s(u) = s_k + integral_{u_k}^{u} |P'|, started from a quintic Hermite guess of
 * u(s) (du/ds = 1/|P'| and its derivative at both ends of the leaf) and falling back to
 * bisection when a step leaves the bracket. The default (adaptive Gauss, 1e-12) is accurate to 1e-10
 * relative. Lookups in order reuse the last leaf, so playback is O(1) per sample.
 */
export function parameterizeByArcLength(curve: Curve, options: ParameterizeOptions = {}): ArcLengthParameterization {
  const table = buildLengthTable(curve, { ...options, from: 0, to: 1 });
  const length = table.s[table.leafCount]!;
  if (!Number.isFinite(length)) {
    throw new InvalidInputError('curve', 'is too large to measure: its length overflows a double (coordinates near 1e308?)');
  }
  if (!(length > 0)) {
    throw new InvalidInputError('curve', 'has zero length: every point coincides, so distance along it cannot pick a position', 'zero-length');
  }
  return new TableParameterization(table, options.tolerance ?? defaultTolerance(table.method), curve);
}

/**
 * The map between u and distance given by a length table (see parameterizeByArcLength).
 * `curve` is needed only when the table's leaves are measured by quadrature; tables with
 * linear leaves (chord sums, or the angles of a rotation curve) work without one.
 */
export class TableParameterization implements ArcLengthParameterization {
  readonly method: ArcLengthMethod;
  readonly length: number;
  private readonly n: number;
  private readonly speed: SegmentSpeed;
  private readonly speedSlope: SegmentSpeed;
  /** Global u at leaf boundaries (leafCount + 1), and |dP/dv| at each end of every leaf. */
  private readonly u: Float64Array;
  private readonly speedStart: Float64Array;
  private readonly speedEnd: Float64Array;
  /** d|dP/dv|/dv at each end of every leaf (for the quintic first guess of hermiteGuess). */
  private readonly slopeStart: Float64Array;
  private readonly slopeEnd: Float64Array;
  private readonly absoluteTolerance: number;
  /** The Gauss rule of the table's leaves, when distances inside a leaf come from quadrature. */
  private readonly rule: GaussLegendreRule;
  private lastByU = 0;
  private lastByS = 0;
  /**
   * For random lookups by s: bucket b of leafCount equal spans of s starts in leaf
   * bySBucket[b], so a lookup scans a leaf or two from there instead of searching them all.
   */
  private readonly bySBucket: Int32Array;
  /**
   * The curve's monomial coefficients (12 a segment) when it is a piecewise cubic: then the
   * inverse is solved with |dP/dv| written out on them (solveInCubicLeaf), not called.
   */
  private readonly cubic: Float64Array | null;

  constructor(private readonly leaves: LengthTable, tolerance: number, curve: Curve | null = null) {
    this.method = leaves.method;
    this.length = leaves.s[leaves.leafCount]!;
    this.n = leaves.segmentCount;
    if (leaves.interior === 'quadrature' && !curve) throw new InvalidInputError('curve', 'is needed to measure inside quadrature leaves');
    this.speed = curve ? segmentSpeed(curve) : () => NaN;
    this.cubic = curve && hasPolynomialSegments(curve) && curve.degree === 3 ? curve.coefficients : null;
    this.speedSlope = curve ? segmentSpeedSlope(curve) : () => NaN;
    const count = leaves.leafCount;
    this.u = new Float64Array(count + 1);
    for (let k = 0; k < count; k++) this.u[k] = (leaves.segment[k]! + leaves.v0[k]!) / this.n;
    this.u[count] = 1;
    this.speedStart = new Float64Array(count);
    this.speedEnd = new Float64Array(count);
    this.slopeStart = new Float64Array(count);
    this.slopeEnd = new Float64Array(count);
    if (leaves.interior === 'quadrature' && this.cubic) {
      // the same values as the closures give (segmentSpeed, segmentSpeedSlope), from the
      // coefficients in one pass: a table is rebuilt on every edit of the points
      const c = this.cubic;
      for (let k = 0; k < count; k++) {
        const o = leaves.segment[k]! * 12;
        const c1x = c[o + 3]!, c1y = c[o + 4]!, c1z = c[o + 5]!;
        const c2x = 2 * c[o + 6]!, c2y = 2 * c[o + 7]!, c2z = 2 * c[o + 8]!;
        const c3x = c[o + 9]!, c3y = c[o + 10]!, c3z = c[o + 11]!;
        for (let end = 0; end < 2; end++) {
          const v = end === 0 ? leaves.v0[k]! : leaves.v1[k]!;
          const dx = c1x + v * (c2x + 3 * v * c3x), dy = c1y + v * (c2y + 3 * v * c3y), dz = c1z + v * (c2z + 3 * v * c3z);
          const dot = dx * (c2x + 6 * v * c3x) + dy * (c2y + 6 * v * c3y) + dz * (c2z + 6 * v * c3z);
          const squared = dx * dx + dy * dy + dz * dz, speed = Math.sqrt(squared);
          const slope = squared > 0 ? dot / speed : 0;
          if (end === 0) {
            this.speedStart[k] = speed;
            this.slopeStart[k] = slope;
          } else {
            this.speedEnd[k] = speed;
            this.slopeEnd[k] = slope;
          }
        }
      }
    } else if (leaves.interior === 'quadrature') {
      for (let k = 0; k < count; k++) {
        this.speedStart[k] = this.speed(leaves.segment[k]!, leaves.v0[k]!);
        this.speedEnd[k] = this.speed(leaves.segment[k]!, leaves.v1[k]!);
        this.slopeStart[k] = this.speedSlope(leaves.segment[k]!, leaves.v0[k]!);
        this.slopeEnd[k] = this.speedSlope(leaves.segment[k]!, leaves.v1[k]!);
      }
    }
    this.absoluteTolerance = tolerance * this.length;
    this.rule = gaussLegendre(Math.max(1, leaves.order));
    this.bySBucket = new Int32Array(count + 1);
    for (let b = 0, k = 0; b <= count; b++) {
      const sAt = (this.length * b) / count;
      while (k < count - 1 && leaves.s[k + 1]! < sAt) k++;
      this.bySBucket[b] = k;
    }
  }

  distanceAt(u: number): number {
    if (!(u >= 0 && u <= 1)) throw new InvalidInputError('u', `must be a number in [0, 1], got ${String(u)}`);
    const k = this.leafByU(u);
    const t = this.leaves;
    const v = Math.min(t.v1[k]!, Math.max(t.v0[k]!, u * this.n - t.segment[k]!));
    return this.distanceInLeaf(k, v);
  }

  parameterAt(s: number): number {
    requireFinite(s, 's');
    // a distance computed as length * i / n may land an ulp past the end: that much is not a mistake
    const slack = 1e-12 * this.length;
    if (s < -slack || s > this.length + slack) {
      throw new InvalidInputError('s', `must lie in [0, ${this.length}] (the curve's length), got ${s}`);
    }
    s = Math.min(this.length, Math.max(0, s));
    const k = this.leafByS(s);
    const t = this.leaves;
    const segment = t.segment[k]!;
    const s0 = t.s[k]!, s1 = t.s[k + 1]!;
    const v0 = t.v0[k]!, v1 = t.v1[k]!;
    if (s1 <= s0) return (segment + v0) / this.n;
    if (t.interior === 'linear') return (segment + v0 + ((v1 - v0) * (s - s0)) / (s1 - s0)) / this.n;
    return (segment + (this.cubic ? this.solveInCubicLeaf(k, s) : this.solveInLeaf(k, s))) / this.n;
  }

  table(): { u: Float64Array; s: Float64Array } {
    const s = new Float64Array(this.leaves.s.length);
    for (let i = 0; i < s.length; i++) s[i] = this.leaves.s[i]! / this.length;
    return { u: this.u.slice(), s };
  }

  private distanceInLeaf(k: number, v: number): number {
    const t = this.leaves;
    const v0 = t.v0[k]!, v1 = t.v1[k]!;
    if (v <= v0) return t.s[k]!;
    if (t.interior === 'linear') {
      return t.s[k]! + ((t.s[k + 1]! - t.s[k]!) * (v - v0)) / (v1 - v0);
    }
    if (v >= v1) return t.s[k + 1]!;
    return t.s[k]! + gaussSegmentLength(this.speed, t.segment[k]!, v0, v, this.rule);
  }

  /** Newton on f(v) = s(v) - s inside leaf k, with bisection fallback; returns local v. */
  private solveInLeaf(k: number, s: number): number {
    const t = this.leaves;
    const segment = t.segment[k]!;
    let lo = t.v0[k]!, hi = t.v1[k]!;
    const s0 = t.s[k]!, s1 = t.s[k + 1]!;
    let v = hermiteGuess(s, s0, s1, lo, hi, this.speedStart[k]!, this.speedEnd[k]!, this.slopeStart[k]!, this.slopeEnd[k]!);
    const start = lo;
    for (let step = 0; step < MAX_NEWTON_STEPS; step++) {
      const f = s0 + gaussSegmentLength(this.speed, segment, start, v, this.rule) - s;
      if (Math.abs(f) <= this.absoluteTolerance) return v;
      if (f > 0) hi = v;
      else lo = v;
      const speed = this.speed(segment, v);
      const next = speed > 0 ? v - f / speed : NaN;
      if (!(next > lo && next < hi)) {
        v = 0.5 * (lo + hi);
        if (hi - lo <= 4 * Number.EPSILON) return v;
        continue;
      }
      // After a Newton step the residual is about s''(v) dv^2 / 2 in distance: when that is
      // far below the tolerance the step is taken without another quadrature.
      const dv = next - v;
      if (Math.abs(dv) <= 1e-4 && 0.5 * Math.abs(this.speedSlope(segment, v)) * dv * dv <= 0.1 * this.absoluteTolerance) {
        return next;
      }
      v = next;
    }
    return v;
  }

  /**
   * solveInLeaf for a piecewise cubic: the same Newton steps, bisection fallback and stopping
   * rule, with |dP/dv| = |c1 + v (2 c2 + 3 v c3)| and its slope written out on the segment's
   * coefficients (the same expressions as segmentSpeed and segmentSpeedSlope, so the same
   * values). Through the speed closures V8 inlines only some of the calls a lookup makes
   * before its inlining budget runs out, and boxes the doubles passed to the rest; written
   * out, a lookup is arithmetic with no calls, about half the time.
   */
  private solveInCubicLeaf(k: number, s: number): number {
    const t = this.leaves, c = this.cubic!;
    const o = t.segment[k]! * 12;
    const c1x = c[o + 3]!, c1y = c[o + 4]!, c1z = c[o + 5]!;
    const c2x = 2 * c[o + 6]!, c2y = 2 * c[o + 7]!, c2z = 2 * c[o + 8]!;
    const c3x = c[o + 9]!, c3y = c[o + 10]!, c3z = c[o + 11]!;
    const { nodes, weights } = this.rule;
    const order = nodes.length, tolerance = this.absoluteTolerance;
    let lo = t.v0[k]!, hi = t.v1[k]!;
    const start = lo, s0 = t.s[k]!;
    let v = hermiteGuess(s, s0, t.s[k + 1]!, lo, hi, this.speedStart[k]!, this.speedEnd[k]!, this.slopeStart[k]!, this.slopeEnd[k]!);
    for (let step = 0; step < MAX_NEWTON_STEPS; step++) {
      // s(v) - s, the Gauss rule over [start, v] (gaussSegmentLength)
      const half = (v - start) / 2, mid = (start + v) / 2;
      let sum = 0;
      for (let i = 0; i < order; i++) {
        const x = mid + half * nodes[i]!;
        const dx = c1x + x * (c2x + 3 * x * c3x), dy = c1y + x * (c2y + 3 * x * c3y), dz = c1z + x * (c2z + 3 * x * c3z);
        sum += weights[i]! * Math.sqrt(dx * dx + dy * dy + dz * dz);
      }
      const f = s0 + sum * half - s;
      if (Math.abs(f) <= tolerance) return v;
      if (f > 0) hi = v;
      else lo = v;
      const dx = c1x + v * (c2x + 3 * v * c3x), dy = c1y + v * (c2y + 3 * v * c3y), dz = c1z + v * (c2z + 3 * v * c3z);
      const squared = dx * dx + dy * dy + dz * dz;
      const speed = Math.sqrt(squared);
      const next = speed > 0 ? v - f / speed : NaN;
      if (!(next > lo && next < hi)) {
        v = 0.5 * (lo + hi);
        if (hi - lo <= 4 * Number.EPSILON) return v;
        continue;
      }
      // the residual after the step, about s''(v) dv^2 / 2 (solveInLeaf), with
      // s'' = dP/dv . d2P/dv2 / |dP/dv| and d2P/dv2 = 2 c2 + 6 v c3
      const dv = next - v;
      if (Math.abs(dv) <= 1e-4) {
        const dot = dx * (c2x + 6 * v * c3x) + dy * (c2y + 6 * v * c3y) + dz * (c2z + 6 * v * c3z);
        if (0.5 * Math.abs(dot / speed) * dv * dv <= 0.1 * tolerance) return next;
      }
      v = next;
    }
    return v;
  }

  private leafByU(u: number): number {
    return (this.lastByU = findLeaf(this.u, u, this.leaves.leafCount - 1, this.lastByU));
  }

  private leafByS(s: number): number {
    const x = this.leaves.s, last = this.leaves.leafCount - 1, hint = this.lastByS;
    if (x[hint]! <= s && s <= x[hint + 1]!) return hint;
    if (hint < last && x[hint + 1]! <= s && s <= x[hint + 2]!) return (this.lastByS = hint + 1);
    // from the leaf where s's bucket starts, the last leaf k with x[k] <= s, as upperBound
    // finds it (past any leaves of zero length at a stop); back a leaf if rounding put the
    // bucket a hair past s
    let k = this.bySBucket[Math.min(last + 1, Math.floor((s / this.length) * (last + 1)))]!;
    while (k > 0 && x[k]! > s) k--;
    while (k < last && x[k + 1]! <= s) k++;
    return (this.lastByS = k);
  }
}

/**
 * The leaf k in [0, last] with x[k] <= value <= x[k + 1]: the hinted leaf or the next one
 * when lookups come in order (playback), else by binary search.
 */
function findLeaf(x: Float64Array, value: number, last: number, hint: number): number {
  if (x[hint]! <= value && value <= x[hint + 1]!) return hint;
  if (hint < last && x[hint + 1]! <= value && value <= x[hint + 2]!) return hint + 1;
  return upperBound(x, value, last);
}

/** The leaf k in [0, last] with x[k] <= value <= x[k + 1], by binary search. */
function upperBound(x: Float64Array, value: number, last: number): number {
  let lo = 0, hi = last;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (x[mid]! <= value) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/**
 * The quintic Hermite estimate of v(s) across a leaf, from its end values, slopes
 * dv/ds = 1 / |dP/dv| and second derivatives d2v/ds2 = -(d|dP/dv|/dv) / |dP/dv|^3 (the
 * inverse function's derivatives): error O(h^6) against the cubic's O(h^4), so that the
 * Newton step after it is nearly always the last. Linear where a slope is unbounded (zero
 * speed at a cusp), and linear too if the quintic leaves the leaf.
 */
function hermiteGuess(
  s: number, s0: number, s1: number, v0: number, v1: number, speed0: number, speed1: number, slope0: number, slope1: number,
): number {
  const h = s1 - s0;
  const x = (s - s0) / h;
  const linear = v0 + (v1 - v0) * x;
  if (!(speed0 > 0 && speed1 > 0)) return linear;
  // derivatives in x: h dv/ds and h^2 d2v/ds2 at both ends
  const m0 = h / speed0, m1 = h / speed1;
  const a0 = (-h * h * slope0) / (speed0 * speed0 * speed0), a1 = (-h * h * slope1) / (speed1 * speed1 * speed1);
  const x2 = x * x, x3 = x2 * x, y = 1 - x, y2 = y * y, y3 = y2 * y;
  // the quintic Hermite basis, written from both ends: H0 = y^3 (1 + 3x + 6x^2),
  // H1 = x y^3 (1 + 3x), H2 = x^2 y^3 / 2, and their mirror images in 1 - x
  const guess = y3 * ((1 + 3 * x + 6 * x2) * v0 + x * (1 + 3 * x) * m0 + 0.5 * x2 * a0)
    + x3 * ((1 + 3 * y + 6 * y2) * v1 - y * (1 + 3 * y) * m1 + 0.5 * y2 * a1);
  return guess > v0 && guess < v1 ? guess : linear;
}
