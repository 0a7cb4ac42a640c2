import { InvalidInputError } from '../errors';

export type CurveKind =
  | 'polyline'
  | 'lagrange'
  | 'hermite'
  | 'catmull-rom'
  | 'blended-parabolas'
  | 'bezier'
  | 'b-spline'
  | 'kochanek-bartels'
  | 'four-point';

/**
 * A space curve P(u). `u` in [0, 1] spans the whole curve; with n segments, segment i
 * covers [i/n, (i+1)/n]. Derivatives are analytic and taken with respect to that global u.
 */
export interface Curve {
  readonly kind: CurveKind;
  readonly segmentCount: number;
  /** True when the curve passes through every point it was built from. */
  readonly interpolating: boolean;
  point(u: number, out?: Float64Array): Float64Array;
  /** dP/du at global u. */
  derivative(u: number, out?: Float64Array): Float64Array;
  /** d2P/du2 at global u. */
  secondDerivative(u: number, out?: Float64Array): Float64Array;
  /** Evaluates P at every u of `us`, writing x, y, z of sample i at out[3i..3i+2]. */
  pointsInto(us: ArrayLike<number>, out: Float64Array): Float64Array;
}

/**
 * What the arc-length code needs beyond the public interface: each segment as a
 * polynomial in its local v in [0, 1], P_i(v) = sum_k c_k v^k, coefficients stored
 * [c0x c0y c0z c1x c1y c1z ...], (degree + 1) * 3 numbers per segment.
 */
export interface PolynomialSegments {
  readonly degree: number;
  readonly coefficients: Float64Array;
}

/** Whether `curve` exposes its segments as polynomials (every curve createCurve makes does). */
export function hasPolynomialSegments(curve: Curve): curve is Curve & PolynomialSegments {
  const c = curve as Partial<PolynomialSegments>;
  return typeof c.degree === 'number' && c.coefficients instanceof Float64Array;
}

/** Throws unless `u` is a number in [0, 1]; `field` names it in the caller's terms (`u`, `us[3]`). */
export function requireParameter(u: number, field = 'u'): void {
  if (!(u >= 0 && u <= 1)) {
    throw new InvalidInputError(field, `must be a number in [0, 1], got ${String(u)}`);
  }
}

function requireOut(out: Float64Array, needed: number): Float64Array {
  if (!(out instanceof Float64Array) || out.length < needed) {
    throw new InvalidInputError('out', `must be a Float64Array of at least ${needed} numbers`);
  }
  return out;
}

/**
 * Finite points can still make infinite coefficients (differences of coordinates near
 * 1e308 overflow); such a curve would put Infinity and NaN into everything measured on it.
 */
export function requireFiniteCoefficients(coefficients: Float64Array): void {
  for (let i = 0; i < coefficients.length; i++) {
    if (!Number.isFinite(coefficients[i])) {
      throw new InvalidInputError('points', 'are too far apart: the curve through them overflows a double (keep coordinates well below 1e150)');
    }
  }
}

/** Throws unless `out` can hold one vector of 3 numbers. */
export function requireVectorOut(out: Float64Array): Float64Array {
  return requireOut(out, 3);
}

/** Throws unless `out` can hold 3 numbers for every u of `us`. */
export function requireBatchOut(us: ArrayLike<number>, out: Float64Array): Float64Array {
  return requireOut(out, us.length * 3);
}

/** Scratch of PiecewiseCubicCurve.locate: the local v of the segment it found. */
const located = { v: 0 };

/**
 * `values` as a plain array of numbers that V8 keeps as unboxed doubles (started from a
 * double, so that whole numbers pushed later are stored as doubles too, not as small
 * integers). V8 reads an element of such an array with one bounds check; an element of a
 * Float64Array also with its buffer's detached bit and its base and external pointers, read
 * again after every store into another typed array (the batch's `out`): about half the
 * instructions a coefficient.
 */
export function doubleArray(values: Float64Array): number[] {
  const list = [0.5];
  list.pop();
  for (let i = 0; i < values.length; i++) list.push(values[i]!);
  return list;
}

/**
 * A curve of n cubic segments in monomial form. Every piecewise formulation of the
 * chapter (Hermite, Catmull-Rom, blended parabolas, Bezier, B-spline, Kochanek-Bartels,
 * 4-point form, and the polyline as cubics with c2 = c3 = 0) reduces to this once its
 * coefficients are computed, so evaluation is one Horner step per coordinate.
 */
export class PiecewiseCubicCurve implements Curve, PolynomialSegments {
  readonly degree = 3;
  readonly segmentCount: number;
  /** The coefficients as doubleArray's plain array, read by point() and pointsInto (the same numbers). */
  private readonly values: number[];

  constructor(
    readonly kind: CurveKind,
    readonly interpolating: boolean,
    /** 12 numbers per segment: c0, c1, c2, c3, each x y z; not to be changed once the curve is made (point and pointsInto read a copy). */
    readonly coefficients: Float64Array,
  ) {
    this.segmentCount = coefficients.length / 12;
    requireFiniteCoefficients(coefficients);
    this.values = doubleArray(coefficients);
  }

  point(u: number, out: Float64Array = new Float64Array(3)): Float64Array {
    const o = this.locate(u, out);
    const c = this.values, v = located.v;
    for (let d = 0; d < 3; d++) {
      out[d] = c[o + d]! + v * (c[o + 3 + d]! + v * (c[o + 6 + d]! + v * c[o + 9 + d]!));
    }
    return out;
  }

  derivative(u: number, out: Float64Array = new Float64Array(3)): Float64Array {
    const o = this.locate(u, out);
    const c = this.coefficients, v = located.v, n = this.segmentCount;
    // dP/du = n * dP/dv, since v = n u - i
    for (let d = 0; d < 3; d++) {
      out[d] = n * (c[o + 3 + d]! + v * (2 * c[o + 6 + d]! + v * 3 * c[o + 9 + d]!));
    }
    return out;
  }

  secondDerivative(u: number, out: Float64Array = new Float64Array(3)): Float64Array {
    const o = this.locate(u, out);
    const c = this.coefficients, v = located.v, n2 = this.segmentCount * this.segmentCount;
    for (let d = 0; d < 3; d++) {
      out[d] = n2 * (2 * c[o + 6 + d]! + 6 * v * c[o + 9 + d]!);
    }
    return out;
  }

  /**
   * Checks u and out, and finds u's segment: returns the offset of its coefficients and
   * leaves its local v in `located.v`. u = 1 belongs to the last segment, at v = 1.
   */
  private locate(u: number, out: Float64Array): number {
    requireParameter(u);
    requireVectorOut(out);
    const n = this.segmentCount;
    const x = u * n;
    const i = Math.min(n - 1, x | 0); // floor, as in pointsInto
    located.v = x - i;
    return i * 12;
  }

  pointsInto(us: ArrayLike<number>, out: Float64Array): Float64Array {
    requireBatchOut(us, out);
    const n = this.segmentCount, last = n - 1;
    const c = this.values;
    for (let k = 0, j = 0; k < us.length; k++, j += 3) {
      const u = us[k]!;
      if (!(u >= 0 && u <= 1)) requireParameter(u, `us[${k}]`);
      // the segment floor(u n), u = 1 in the last one. x | 0 is that floor for 0 <= x < 2^31
      // (2^31 segments would not fit in memory) and stays an integer for V8, where
      // Math.floor gives a double that each index below would convert and check again
      const x = u * n;
      const i = Math.min(last, x | 0);
      const v = x - i;
      // | 0: the indices as 32-bit integer sums, which V8 then does not check for overflow
      // (a check and branch each of the 15 here; they cannot overflow: 12 numbers a segment,
      // 3 a point): 8-12% less time a point, measured
      const o = (i * 12) | 0;
      out[j] = c[o]! + v * (c[(o + 3) | 0]! + v * (c[(o + 6) | 0]! + v * c[(o + 9) | 0]!));
      out[(j + 1) | 0] = c[(o + 1) | 0]! + v * (c[(o + 4) | 0]! + v * (c[(o + 7) | 0]! + v * c[(o + 10) | 0]!));
      out[(j + 2) | 0] = c[(o + 2) | 0]! + v * (c[(o + 5) | 0]! + v * (c[(o + 8) | 0]! + v * c[(o + 11) | 0]!));
    }
    return out;
  }
}

/**
 * Writes the cubic Hermite segment from p0 to p1 with tangents m0, m1 (with respect to
 * the segment's own v in [0, 1]) into segment `segment` of `coefficients`.
 * P(v) = p0 + m0 v + (-3p0 + 3p1 - 2m0 - m1) v^2 + (2p0 - 2p1 + m0 + m1) v^3.
 */
export function writeHermiteSegment(
  coefficients: Float64Array, segment: number,
  p0: ArrayLike<number>, o0: number, p1: ArrayLike<number>, o1: number,
  m0: ArrayLike<number>, om0: number, m1: ArrayLike<number>, om1: number,
): void {
  const o = segment * 12;
  for (let d = 0; d < 3; d++) {
    const a = p0[o0 + d]!, b = p1[o1 + d]!, ta = m0[om0 + d]!, tb = m1[om1 + d]!;
    coefficients[o + d] = a;
    coefficients[o + 3 + d] = ta;
    coefficients[o + 6 + d] = -3 * a + 3 * b - 2 * ta - tb;
    coefficients[o + 9 + d] = 2 * a - 2 * b + ta + tb;
  }
}
