import { InvalidInputError } from '../errors';
import { flattenPoints, requireFinite, type Vec3Like } from '../validate';
import { requireBatchOut, requireFiniteCoefficients, requireParameter, requireVectorOut, type Curve, type PolynomialSegments } from './curve';

export interface LagrangeSpec {
  kind: 'lagrange';
  points: ReadonlyArray<Vec3Like>;
  /** The u at which the curve passes through each point: increasing from 0 to 1; default i / (N - 1). */
  knots?: ReadonlyArray<number>;
}

/**
 * The Lagrange polynomial: the one polynomial of degree N - 1 through all N points,
 * P(u) = sum_i P_i prod_{j != i} (u - u_j) / (u_i - u_j). Global control and, for many
 * points, the wiggles of Runge's phenomenon: the chapter's reason for piecewise cubics.
 * Evaluated in Newton's divided-difference form, whose nested product also gives the
 * first and second derivative exactly.
 */
export class LagrangeCurve implements Curve, PolynomialSegments {
  readonly kind = 'lagrange' as const;
  readonly segmentCount = 1;
  readonly interpolating = true;
  readonly degree: number;
  /** Monomial coefficients in u, (degree + 1) * 3 numbers. */
  readonly coefficients: Float64Array;
  private readonly knots: Float64Array;
  /** Newton coefficients f[u_0..u_k], 3 per k. */
  private readonly newton: Float64Array;

  constructor(spec: LagrangeSpec) {
    const p = flattenPoints(spec.points, 2, 'points');
    const count = p.length / 3;
    this.degree = count - 1;
    this.knots = lagrangeKnots(spec.knots, count);
    this.newton = dividedDifferences(p, this.knots);
    this.coefficients = monomialCoefficients(this.newton, this.knots);
    requireFiniteCoefficients(this.newton);
    requireFiniteCoefficients(this.coefficients);
  }

  point(u: number, out: Float64Array = new Float64Array(3)): Float64Array {
    requireParameter(u);
    requireVectorOut(out);
    const x = this.knots, a = this.newton, last = this.degree;
    for (let d = 0; d < 3; d++) {
      let value = a[last * 3 + d]!;
      for (let k = last - 1; k >= 0; k--) value = value * (u - x[k]!) + a[k * 3 + d]!;
      out[d] = value;
    }
    return out;
  }

  derivative(u: number, out: Float64Array = new Float64Array(3)): Float64Array {
    requireParameter(u);
    requireVectorOut(out);
    const x = this.knots, a = this.newton, last = this.degree;
    for (let d = 0; d < 3; d++) {
      let value = a[last * 3 + d]!, slope = 0;
      for (let k = last - 1; k >= 0; k--) {
        slope = slope * (u - x[k]!) + value;
        value = value * (u - x[k]!) + a[k * 3 + d]!;
      }
      out[d] = slope;
    }
    return out;
  }

  secondDerivative(u: number, out: Float64Array = new Float64Array(3)): Float64Array {
    requireParameter(u);
    requireVectorOut(out);
    const x = this.knots, a = this.newton, last = this.degree;
    for (let d = 0; d < 3; d++) {
      let value = a[last * 3 + d]!, slope = 0, bend = 0;
      for (let k = last - 1; k >= 0; k--) {
        bend = bend * (u - x[k]!) + 2 * slope;
        slope = slope * (u - x[k]!) + value;
        value = value * (u - x[k]!) + a[k * 3 + d]!;
      }
      out[d] = bend;
    }
    return out;
  }

  pointsInto(us: ArrayLike<number>, out: Float64Array): Float64Array {
    requireBatchOut(us, out);
    const x = this.knots, a = this.newton, last = this.degree;
    for (let i = 0; i < us.length; i++) {
      const u = us[i]!;
      if (!(u >= 0 && u <= 1)) requireParameter(u, `us[${i}]`);
      let px = a[last * 3]!, py = a[last * 3 + 1]!, pz = a[last * 3 + 2]!;
      for (let k = last - 1; k >= 0; k--) {
        const w = u - x[k]!;
        px = px * w + a[k * 3]!;
        py = py * w + a[k * 3 + 1]!;
        pz = pz * w + a[k * 3 + 2]!;
      }
      out[i * 3] = px;
      out[i * 3 + 1] = py;
      out[i * 3 + 2] = pz;
    }
    return out;
  }
}

/** The Lagrange polynomial through `spec.points` (see LagrangeCurve). */
export function createLagrange(spec: LagrangeSpec): LagrangeCurve {
  return new LagrangeCurve(spec);
}

function lagrangeKnots(knots: ReadonlyArray<number> | undefined, count: number): Float64Array {
  const out = new Float64Array(count);
  if (!knots) {
    for (let i = 0; i < count; i++) out[i] = i / (count - 1);
    return out;
  }
  if (knots.length !== count) {
    throw new InvalidInputError('knots', `needs one knot per point (${count}), got ${knots.length}`);
  }
  for (let i = 0; i < count; i++) {
    out[i] = requireFinite(knots[i]!, `knots[${i}]`);
    if (i > 0 && !(out[i]! > out[i - 1]!)) {
      throw new InvalidInputError(`knots[${i}]`, `must be greater than knots[${i - 1}] (${out[i - 1]}), got ${out[i]}`);
    }
  }
  if (out[0] !== 0 || out[count - 1] !== 1) {
    throw new InvalidInputError('knots', `must run from 0 to 1, got ${out[0]} .. ${out[count - 1]}`);
  }
  return out;
}

/** Newton's divided differences f[x_0..x_k] for each coordinate, in place on a copy. */
function dividedDifferences(p: Float64Array, x: Float64Array): Float64Array {
  const count = x.length;
  const table = Float64Array.from(p);
  for (let level = 1; level < count; level++) {
    for (let i = count - 1; i >= level; i--) {
      const h = x[i]! - x[i - level]!;
      for (let d = 0; d < 3; d++) table[i * 3 + d] = (table[i * 3 + d]! - table[(i - 1) * 3 + d]!) / h;
    }
  }
  return table;
}

/** Expands the Newton form into monomials: poly = (...(a_n (u - x_{n-1}) + a_{n-1}) ...) + a_0. */
function monomialCoefficients(newton: Float64Array, x: Float64Array): Float64Array {
  const count = x.length;
  const poly = new Float64Array(count * 3);
  for (let d = 0; d < 3; d++) poly[d] = newton[(count - 1) * 3 + d]!;
  for (let k = count - 2, size = 1; k >= 0; k--, size++) {
    // multiply the current polynomial (degree size - 1) by (u - x_k), then add a_k
    for (let j = size; j >= 0; j--) {
      for (let d = 0; d < 3; d++) {
        const shifted = j > 0 ? poly[(j - 1) * 3 + d]! : 0;
        const kept = j < size ? poly[j * 3 + d]! : 0;
        poly[j * 3 + d] = shifted - x[k]! * kept;
      }
    }
    for (let d = 0; d < 3; d++) poly[d] = poly[d]! + newton[k * 3 + d]!;
  }
  return poly;
}
