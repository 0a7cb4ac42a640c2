/**
 * Bernstein polynomials, the weights of the free-form deformation's trivariate sum:
 *   B_i^d(t) = C(d, i) (1 - t)^(d - i) t^i,  i = 0..d.
 * Evaluated without binomials or powers, by the recurrence the de Casteljau triangle is made
 * of, B_i^r(t) = (1 - t) B_i^(r-1)(t) + t B_(i-1)^(r-1)(t), from B_0^0 = 1: d (d + 1) / 2
 * multiply-adds of numbers in [0, 1] for t in [0, 1], every one a convex combination, so no
 * cancellation and no overflow at any degree (the naive C(d, i) and powers lose nothing at
 * d = 3 but reach 1e29 binomials by d = 100). Degree 3, the common cubic lattice, has the
 * triangle's last row written out (s^3, 3 s^2 t, 3 s t^2, t^3: the same positive products).
 */
import { InvalidInputError } from '../../errors';
import { requireFinite, requireInteger } from '../../validate';

/** The largest degree the lattices accept on an axis (the weights are fine far beyond it). */
export const MAX_DEGREE = 16;

/**
 * B_0^d(t) .. B_d^d(t) into out[offset .. offset + d]; unchecked, for the hot loops.
 * The recurrence in place, right to left so each B_(i-1)^(r-1) is read before it is
 * overwritten. For t in [0, 1] every weight is in [0, 1] and they sum to 1 within d ulp.
 */
export function bernsteinInto(d: number, t: number, out: Float64Array, offset: number): void {
  const s = 1 - t;
  if (d === 3) {
    // the recurrence's last row written out: s^3, 3 s^2 t, 3 s t^2, t^3 (the same products of s and t)
    const ss = s * s, tt = t * t;
    out[offset] = ss * s; out[offset + 1] = 3 * ss * t; out[offset + 2] = 3 * s * tt; out[offset + 3] = tt * t;
    return;
  }
  out[offset] = 1;
  for (let r = 1; r <= d; r++) {
    // row r from row r - 1: B_r^r = t B_(r-1)^(r-1); B_i^r = s B_i^(r-1) + t B_(i-1)^(r-1); B_0^r = s B_0^(r-1)
    out[offset + r] = t * out[offset + r - 1]!;
    for (let i = r - 1; i > 0; i--) out[offset + i] = s * out[offset + i]! + t * out[offset + i - 1]!;
    out[offset] = s * out[offset]!;
  }
}

/**
 * d/dt B_i^d(t) = d (B_(i-1)^(d-1)(t) - B_i^(d-1)(t)) (with B_-1 = B_d^(d-1) = 0) into
 * out[offset .. offset + d]; unchecked. Uses out[offset .. offset + d - 1] for the degree
 * d - 1 weights first.
 */
export function bernsteinDerivativeInto(d: number, t: number, out: Float64Array, offset: number): void {
  if (d === 0) {
    out[offset] = 0;
    return;
  }
  bernsteinInto(d - 1, t, out, offset);
  out[offset + d] = d * out[offset + d - 1]!;
  for (let i = d - 1; i > 0; i--) out[offset + i] = d * (out[offset + i - 1]! - out[offset + i]!);
  out[offset] = -d * out[offset]!;
}

function requireDegreeAndOut(degree: number, out: Float64Array | undefined): Float64Array {
  requireInteger(degree, 0, MAX_DEGREE, 'degree');
  if (out === undefined) return new Float64Array(degree + 1);
  if (!(out instanceof Float64Array) || out.length < degree + 1) {
    throw new InvalidInputError('out', `must be a Float64Array of at least ${degree + 1} numbers`);
  }
  return out;
}

/** The degree + 1 Bernstein weights B_0^d(t) .. B_d^d(t) of any finite t (into out[0 .. d]). */
export function bernsteinWeights(degree: number, t: number, out?: Float64Array): Float64Array {
  const o = requireDegreeAndOut(degree, out);
  bernsteinInto(degree, requireFinite(t, 't'), o, 0);
  return o;
}

/** Their derivatives d/dt B_i^d(t), i = 0..d (into out[0 .. d]). */
export function bernsteinDerivatives(degree: number, t: number, out?: Float64Array): Float64Array {
  const o = requireDegreeAndOut(degree, out);
  bernsteinDerivativeInto(degree, requireFinite(t, 't'), o, 0);
  return o;
}
