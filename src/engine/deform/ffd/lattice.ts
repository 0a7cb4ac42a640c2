/**
 * The lattice of a free-form deformation (Sederberg and Parry 1986; the chapter's "Free-Form
 * Deformations"): a local frame of three not necessarily orthogonal axes S, T, U from an
 * origin P0, divided into l, m, n steps, its (l+1)(m+1)(n+1) control points at rest
 *   P_ijk = P0 + (i / l) S + (j / m) T + (k / n) U,
 * stored 3 numbers a point at index (i (m+1) + j)(n+1) + k; and the registration of a point
 * P in that frame by the chapter's cross products
 *   s = (T x U).(P - P0) / ((T x U).S),  t = (U x S).(P - P0) / ((U x S).T),
 *   u = (S x T).(P - P0) / ((S x T).U),
 * which inverts P = P0 + s S + t T + u U (each cross product is orthogonal to the other two
 * axes, so its dot product sees only its own one).
 */
import { InvalidInputError } from '../../errors';
import { requireFlatPoints } from '../../mesh';
import { requireInteger, type Vec3Like } from '../../validate';
import { MAX_DEGREE } from './bernstein';

/** Divisions an axis: 1 (trilinear on that axis) to 16 (a Bernstein degree of 16). */
export const MIN_DIVISIONS = 1;
export const MAX_DIVISIONS = MAX_DEGREE;
/**
 * Axes whose box is flatter than this, |S.(T x U)| <= 1e-9 |S| |T| |U| (the sine of the
 * angle between one axis and the plane of the other two, times the sine between those two),
 * are refused as coplanar: registering in them would lose 9 of the 16 digits.
 */
export const COPLANAR = 1e-9;
/**
 * How far outside [0, 1] (in units of an axis) a point still counts as inside: a point
 * computed as P0 + S registers an ulp past 1 as often as not, and belongs to the lattice.
 */
export const INSIDE_SLACK = 1e-12;

export interface Lattice {
  readonly origin: Float64Array;
  /** S, T, U. */
  readonly axes: readonly [Float64Array, Float64Array, Float64Array];
  readonly divisions: readonly [l: number, m: number, n: number];
  /** P_ijk = P0 + i/l S + j/m T + k/n U, 3 per point, index (i (m+1) + j)(n+1) + k. */
  readonly restPoints: Float64Array;
  /** Starts equal to restPoints; move these. */
  readonly controlPoints: Float64Array;
}

export interface LatticeOptions {
  origin: Vec3Like;
  axes: [Vec3Like, Vec3Like, Vec3Like];
  divisions: [number, number, number];
}

const AXIS_NAMES = ['S', 'T', 'U'] as const;

/** Throws unless `value` is 3 finite numbers; a copy. */
export function requireVec3(value: unknown, field: string): Float64Array {
  const v = value as ArrayLike<number> | undefined;
  if (!v || typeof v !== 'object' || v.length !== 3) throw new InvalidInputError(field, 'must be 3 numbers [x, y, z]');
  const out = new Float64Array(3);
  for (let d = 0; d < 3; d++) {
    const x = v[d] as number;
    if (typeof x !== 'number' || !Number.isFinite(x)) {
      throw new InvalidInputError(field, `coordinate ${'xyz'[d]} must be a finite number, got ${String(x)}`, 'not-finite', { value: String(x) });
    }
    out[d] = x;
  }
  return out;
}

export function cross3(a: ArrayLike<number>, b: ArrayLike<number>): [number, number, number] {
  return [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
}

export function dot3(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
}

/**
 * A lattice on `origin` and `axes` S, T, U (any three non-coplanar vectors; they need not be
 * orthogonal or of equal length), `divisions` [l, m, n] whole numbers from 1 to 16. Refused:
 * a coordinate that is not finite (the field named: `origin`, `axes[1]`), a zero axis
 * (`axes[k]`, code 'zero-length'), coplanar axes (`axes`, see COPLANAR), divisions out of
 * range or not whole (`divisions[k]`).
 */
export function createLattice(options: LatticeOptions): Lattice {
  if (!options || typeof options !== 'object') throw new InvalidInputError('options', 'must be { origin, axes, divisions }');
  const origin = requireVec3(options.origin, 'origin');
  if (!Array.isArray(options.axes) || options.axes.length !== 3) throw new InvalidInputError('axes', 'must be 3 vectors [S, T, U]');
  const axes = options.axes.map((a, k) => requireVec3(a, `axes[${k}]`)) as [Float64Array, Float64Array, Float64Array];
  axes.forEach((a, k) => {
    if (Math.hypot(a[0]!, a[1]!, a[2]!) === 0) {
      throw new InvalidInputError(`axes[${k}]`, `(${AXIS_NAMES[k]}) must not be the zero vector`, 'zero-length');
    }
  });
  const [S, T, U] = axes;
  const volume = dot3(S, cross3(T, U));
  const scale = Math.hypot(S[0]!, S[1]!, S[2]!) * Math.hypot(T[0]!, T[1]!, T[2]!) * Math.hypot(U[0]!, U[1]!, U[2]!);
  if (!(Math.abs(volume) > COPLANAR * scale)) {
    throw new InvalidInputError('axes', `S, T and U must not be coplanar: S.(T x U) = ${volume}, |S| |T| |U| = ${scale}`,
      'invalid', { volume, scale });
  }
  if (!Array.isArray(options.divisions) || options.divisions.length !== 3) {
    throw new InvalidInputError('divisions', 'must be 3 whole numbers [l, m, n]');
  }
  const divisions = options.divisions.map((d, k) => requireInteger(d, MIN_DIVISIONS, MAX_DIVISIONS, `divisions[${k}]`)) as [number, number, number];
  const [l, m, n] = divisions;
  const restPoints = new Float64Array((l + 1) * (m + 1) * (n + 1) * 3);
  for (let i = 0, o = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++, o += 3) {
        // i / l exactly 1 at i = l, so the far corner is P0 + S + T + U as written
        const a = i / l, b = j / m, c = k / n;
        for (let d = 0; d < 3; d++) restPoints[o + d] = origin[d]! + a * S[d]! + b * T[d]! + c * U[d]!;
      }
    }
  }
  return { origin, axes, divisions, restPoints, controlPoints: restPoints.slice() };
}

/**
 * The registration rows: (T x U) / ((T x U).S), (U x S) / ((U x S).T), (S x T) / ((S x T).U),
 * 9 numbers, so that s, t, u are three dot products with P - P0.
 */
export function registrationRows(lattice: Lattice): Float64Array {
  const [S, T, U] = lattice.axes;
  const rows = new Float64Array(9);
  const pairs: Array<[Float64Array, Float64Array, Float64Array]> = [[T, U, S], [U, S, T], [S, T, U]];
  pairs.forEach(([a, b, own], r) => {
    const c = cross3(a, b), denominator = dot3(c, own);
    for (let d = 0; d < 3; d++) rows[3 * r + d] = c[d]! / denominator;
  });
  return rows;
}

/**
 * Throws unless `lattice` is one createLattice made (divisions, rest points and control
 * points of the right lengths), and, when `points` is set, unless its control points are
 * all finite (that field named `${field}.controlPoints`).
 */
export function requireLattice(lattice: Lattice, field = 'lattice', points = true): void {
  if (!lattice || typeof lattice !== 'object' || !Array.isArray(lattice.divisions) || !(lattice.restPoints instanceof Float64Array)
    || !(lattice.origin instanceof Float64Array) || !Array.isArray(lattice.axes)) {
    throw new InvalidInputError(field, 'must be a lattice made by createLattice');
  }
  const [l, m, n] = lattice.divisions;
  const count = (l + 1) * (m + 1) * (n + 1);
  if (lattice.restPoints.length !== 3 * count) throw new InvalidInputError(field, 'must be a lattice made by createLattice');
  if (!points) return;
  const got = requireFlatPoints(lattice.controlPoints, 3, `${field}.controlPoints`);
  if (got !== count) {
    throw new InvalidInputError(`${field}.controlPoints`, `must hold the lattice's ${count} points, got ${got}`, 'invalid', { needed: count, got });
  }
}

/** (s, t, u) of `count` points of `positions` (3 a point) into out, by the rows above. */
export function registerInto(lattice: Lattice, positions: Float64Array, out: Float64Array): Float64Array {
  const r = registrationRows(lattice);
  const ox = lattice.origin[0]!, oy = lattice.origin[1]!, oz = lattice.origin[2]!;
  const a0 = r[0]!, a1 = r[1]!, a2 = r[2]!, b0 = r[3]!, b1 = r[4]!, b2 = r[5]!, c0 = r[6]!, c1 = r[7]!, c2 = r[8]!;
  for (let o = 0; o < positions.length; o += 3) {
    const x = positions[o]! - ox, y = positions[o + 1]! - oy, z = positions[o + 2]! - oz;
    out[o] = a0 * x + a1 * y + a2 * z;
    out[o + 1] = b0 * x + b1 * y + b2 * z;
    out[o + 2] = c0 * x + c1 * y + c2 * z;
  }
  return out;
}

/**
 * (s, t, u) of every point of `positions` (3 numbers a point), 3 a point in a new array:
 * the chapter's registration, s = (T x U).(P - P0) / ((T x U).S) and likewise t, u. Points
 * inside the lattice get s, t, u in [0, 1]; the others are registered all the same.
 */
export function registerPoints(lattice: Lattice, positions: Float64Array): Float64Array {
  requireLattice(lattice, 'lattice', false);
  requireFlatPoints(positions, 3, 'positions');
  return registerInto(lattice, positions, new Float64Array(positions.length));
}

/** Whether registered s, t, u lie in the lattice (within INSIDE_SLACK). */
export function isInside(s: number, t: number, u: number): boolean {
  return s >= -INSIDE_SLACK && s <= 1 + INSIDE_SLACK && t >= -INSIDE_SLACK && t <= 1 + INSIDE_SLACK
    && u >= -INSIDE_SLACK && u <= 1 + INSIDE_SLACK;
}

/** t clamped into [0, 1] (the slack above taken back in). */
export function clamp01(t: number): number {
  return t < 0 ? 0 : t > 1 ? 1 : t;
}
