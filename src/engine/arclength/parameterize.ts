import type { Curve } from '../curves/curve';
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
 * method on s(u) = s_k + integral_{u_k}^{u} |P'|, started from a cubic Hermite guess of
 * u(s) (du/ds = 1/|P'| at both ends of the leaf) and falling back to bisection when a
 * step leaves the bracket. The default (adaptive Gauss, 1e-12) is accurate to 1e-10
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

  constructor(private readonly leaves: LengthTable, tolerance: number, curve: Curve | null = null) {
    this.method = leaves.method;
    this.length = leaves.s[leaves.leafCount]!;
    this.n = leaves.segmentCount;
    if (leaves.interior === 'quadrature' && !curve) throw new InvalidInputError('curve', 'is needed to measure inside quadrature leaves');
    this.speed = curve ? segmentSpeed(curve) : () => NaN;
    this.speedSlope = curve ? segmentSpeedSlope(curve) : () => NaN;
    const count = leaves.leafCount;
    this.u = new Float64Array(count + 1);
    for (let k = 0; k < count; k++) this.u[k] = (leaves.segment[k]! + leaves.v0[k]!) / this.n;
    this.u[count] = 1;
    this.speedStart = new Float64Array(count);
    this.speedEnd = new Float64Array(count);
    if (leaves.interior === 'quadrature') {
      for (let k = 0; k < count; k++) {
        this.speedStart[k] = this.speed(leaves.segment[k]!, leaves.v0[k]!);
        this.speedEnd[k] = this.speed(leaves.segment[k]!, leaves.v1[k]!);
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
    return (segment + this.solveInLeaf(k, s)) / this.n;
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
    let v = hermiteGuess(s, s0, s1, lo, hi, this.speedStart[k]!, this.speedEnd[k]!);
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
 * The cubic Hermite estimate of v(s) across a leaf, from its end values and slopes
 * dv/ds = 1 / |dP/dv|; linear where a slope is unbounded (zero speed at a cusp).
 */
function hermiteGuess(s: number, s0: number, s1: number, v0: number, v1: number, speed0: number, speed1: number): number {
  const h = s1 - s0;
  const x = (s - s0) / h;
  const linear = v0 + (v1 - v0) * x;
  if (!(speed0 > 0 && speed1 > 0)) return linear;
  const m0 = h / speed0, m1 = h / speed1;
  const x2 = x * x, x3 = x2 * x;
  const guess = (2 * x3 - 3 * x2 + 1) * v0 + (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) * v1 + (x3 - x2) * m1;
  return guess > v0 && guess < v1 ? guess : linear;
}
