/**
 * Numeric references for the curve tests: vector comparison with a stated tolerance,
 * central differences that are exact (up to rounding) for the polynomials the curves are
 * made of, and one-sided limits at segment joins.
 */
import { expect } from 'vitest';
import type { Curve } from '../../src/engine/index';

export type Vec = ArrayLike<number>;

export function maxAbs(values: Vec): number {
  let m = 0;
  for (let i = 0; i < values.length; i++) m = Math.max(m, Math.abs(values[i]!));
  return m;
}

/** Largest absolute coordinate of a list of points, at least 1: the size errors are measured against. */
export function scaleOf(points: ReadonlyArray<Vec>): number {
  let m = 1;
  for (const p of points) m = Math.max(m, maxAbs(p));
  return m;
}

export function maxDifference(a: Vec, b: Vec): number {
  if (a.length !== b.length) expect.fail(`comparing vectors of length ${a.length} and ${b.length}`);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
}

/** Asserts |actual - expected| <= tolerance in every coordinate, naming what was compared. */
export function expectVecClose(actual: Vec, expected: Vec, tolerance: number, label = ''): void {
  const worst = maxDifference(actual, expected);
  if (!(worst <= tolerance)) {
    expect.fail(`${label}: got [${Array.from(actual).join(', ')}], expected [${Array.from(expected).join(', ')}]; `
      + `max difference ${worst} > ${tolerance}`);
  }
}

export const add = (a: Vec, b: Vec): number[] => [a[0]! + b[0]!, a[1]! + b[1]!, a[2]! + b[2]!];
export const sub = (a: Vec, b: Vec): number[] => [a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!];
export const scale = (a: Vec, k: number): number[] => [a[0]! * k, a[1]! * k, a[2]! * k];
export const norm = (a: Vec): number => Math.hypot(a[0]!, a[1]!, a[2]!);
export const cross = (a: Vec, b: Vec): number[] => [
  a[1]! * b[2]! - a[2]! * b[1]!,
  a[2]! * b[0]! - a[0]! * b[2]!,
  a[0]! * b[1]! - a[1]! * b[0]!,
];

type VecFn = (u: number) => Vec;

/**
 * Five-point central first difference, (f(u-2h) - 8 f(u-h) + 8 f(u+h) - f(u+2h)) / 12h.
 * Its truncation error is h^4 f^(5) / 30, zero for polynomials of degree <= 4: on a cubic
 * segment only rounding is left.
 */
export function centralFirst(f: VecFn, u: number, h: number): number[] {
  const a = f(u - 2 * h), b = f(u - h), c = f(u + h), d = f(u + 2 * h);
  return [0, 1, 2].map((k) => (a[k]! - 8 * b[k]! + 8 * c[k]! - d[k]!) / (12 * h));
}

/**
 * Five-point central second difference, (-f(u-2h) + 16 f(u-h) - 30 f(u) + 16 f(u+h) - f(u+2h)) / 12h^2.
 * Truncation h^4 f^(6) / 90: zero for polynomials of degree <= 5.
 */
/**
 * One-sided five-point first differences at the ends of the domain, exact for degree <= 4:
 * f'(u) ~ (-25 f(u) + 48 f(u+h) - 36 f(u+2h) + 16 f(u+3h) - 3 f(u+4h)) / 12h, and the mirror
 * image (h -> -h) for the backward one.
 */
export function oneSidedFirst(f: VecFn, u: number, h: number): number[] {
  const w = [-25, 48, -36, 16, -3];
  const samples = w.map((_, k) => f(u + k * h));
  return [0, 1, 2].map((d) => samples.reduce((sum, s, k) => sum + w[k]! * s[d]!, 0) / (12 * h));
}

export function centralSecond(f: VecFn, u: number, h: number): number[] {
  const a = f(u - 2 * h), b = f(u - h), m = f(u), c = f(u + h), d = f(u + 2 * h);
  return [0, 1, 2].map((k) => (-a[k]! + 16 * b[k]! - 30 * m[k]! + 16 * c[k]! - d[k]!) / (12 * h * h));
}

export type CurveMethod = 'point' | 'derivative' | 'secondDerivative';

/**
 * The value of point / derivative / secondDerivative at one end (v = 0 or v = 1) of segment
 * `segment`, computed only from samples strictly inside that segment (v = 0.2, 0.4, 0.6, 0.8)
 * and extrapolated with the cubic through them, which is exact for P (cubic), P' (quadratic)
 * and P'' (linear) of a cubic segment. This gives one-sided limits at a join without asking
 * the curve which side of the join it evaluates on.
 *   f(1) = -f(0.2) + 4 f(0.4) - 6 f(0.6) + 4 f(0.8),  f(0) = 4 f(0.2) - 6 f(0.4) + 4 f(0.6) - f(0.8)
 */
export function segmentEnd(curve: Curve, method: CurveMethod, segment: number, end: 0 | 1): number[] {
  const n = curve.segmentCount;
  const f = (v: number): Float64Array => curve[method]((segment + v) / n);
  const a = f(0.2), b = f(0.4), c = f(0.6), d = f(0.8);
  const w = end === 1 ? [-1, 4, -6, 4] : [4, -6, 4, -1];
  return [0, 1, 2].map((k) => w[0]! * a[k]! + w[1]! * b[k]! + w[2]! * c[k]! + w[3]! * d[k]!);
}

/** Left and right limits of `method` at the join between segment j - 1 and segment j. */
export function joinLimits(curve: Curve, method: CurveMethod, j: number): { left: number[]; right: number[] } {
  return { left: segmentEnd(curve, method, j - 1, 1), right: segmentEnd(curve, method, j, 0) };
}

/** Evenly spaced values from 0 to 1, both ends included. */
export function grid(count: number): number[] {
  return Array.from({ length: count + 1 }, (_, i) => i / count);
}
