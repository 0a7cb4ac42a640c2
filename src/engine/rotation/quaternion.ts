import { quat, vec3, type ReadonlyQuat, type ReadonlyVec3 } from 'gl-matrix';
import { InvalidInputError } from '../errors';

/**
 * A quaternion as 4 numbers [x, y, z, w] (gl-matrix's layout): the rotation by angle phi
 * about unit axis n is [n sin(phi/2), cos(phi/2)]. q and -q are the same rotation.
 */
export type QuatLike = ArrayLike<number>;

/** How far from unit length a quaternion may be and still count as a rotation. */
export const UNIT_TOLERANCE = 1e-6;

/** gl-matrix's functions read any indexed collection; this only tells TypeScript so. */
export function gl(q: QuatLike): ReadonlyQuat {
  return q as unknown as ReadonlyQuat;
}

/** Throws unless `q` has 4 finite numbers and unit length (within UNIT_TOLERANCE). */
export function requireUnitQuat(q: QuatLike, field: string): void {
  if (!q || q.length !== 4) throw new InvalidInputError(field, 'must be a quaternion [x, y, z, w]');
  const n = q[0]! * q[0]! + q[1]! * q[1]! + q[2]! * q[2]! + q[3]! * q[3]!;
  if (!(Math.abs(n - 1) <= 2 * UNIT_TOLERANCE)) {
    throw new InvalidInputError(field, Number.isFinite(n)
      ? `must be a unit quaternion (length 1), got length ${Math.sqrt(n)}; normalize it first`
      : `must have 4 finite numbers, got [${Array.from(q).join(', ')}]`);
  }
}

/** Copies q into out scaled to unit length; refuses NaN and zero. */
export function normalizeQuat(out: Float64Array, q: QuatLike, field = 'q'): Float64Array {
  if (!q || q.length !== 4) throw new InvalidInputError(field, 'must be a quaternion [x, y, z, w]');
  const n = Math.sqrt(q[0]! * q[0]! + q[1]! * q[1]! + q[2]! * q[2]! + q[3]! * q[3]!);
  if (!(n > 0 && Number.isFinite(n))) {
    throw new InvalidInputError(field, `must be a non-zero quaternion of finite numbers, got [${Array.from(q).join(', ')}]`);
  }
  for (let i = 0; i < 4; i++) out[i] = q[i]! / n;
  return out;
}

export function dot(a: QuatLike, b: QuatLike): number {
  return a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!;
}

/** out = a b: the rotation b, then a (gl-matrix's Hamilton product). */
export function multiply(out: Float64Array, a: QuatLike, b: QuatLike): Float64Array {
  return quat.multiply(out, gl(a), gl(b)) as Float64Array;
}

/** out = conjugate of q, the inverse rotation of a unit quaternion. */
export function conjugate(out: Float64Array, q: QuatLike): Float64Array {
  return quat.conjugate(out, gl(q)) as Float64Array;
}

/**
 * The angle on the unit sphere in 4D between a and b (between 0 and pi), as
 * 2 atan2(|a - b|, |a + b|): accurate at every angle, where acos(a . b) loses half the
 * digits near 0 and near pi.
 */
export function sphereAngle(a: QuatLike, b: QuatLike): number {
  let d = 0, s = 0, na = 0, nb = 0;
  for (let i = 0; i < 4; i++) {
    const x = a[i]!, y = b[i]!;
    d += (x - y) * (x - y);
    s += (x + y) * (x + y);
    na += x * x;
    nb += y * y;
  }
  // the formula is the angle only between unit quaternions (NaN fails here too)
  if (!(Math.abs(na - 1) <= 2 * UNIT_TOLERANCE)) requireUnitQuat(a, 'a');
  if (!(Math.abs(nb - 1) <= 2 * UNIT_TOLERANCE)) requireUnitQuat(b, 'b');
  return 2 * Math.atan2(Math.sqrt(d), Math.sqrt(s));
}

/**
 * The rotation angle (0 to pi) that takes a to b, whichever of the two signs each has:
 * twice the sphere angle along the shorter arc.
 */
export function rotationAngle(a: QuatLike, b: QuatLike): number {
  const angle = sphereAngle(a, b);
  return 2 * Math.min(angle, Math.PI - angle);
}

/**
 * log of a unit quaternion as the rotation vector n phi / 2 (3 numbers): the half-angle
 * times the axis. atan2 keeps it accurate for tiny rotations.
 */
export function log(out: Float64Array, q: QuatLike): Float64Array {
  const x = q[0]!, y = q[1]!, z = q[2]!, w = q[3]!;
  const s = Math.sqrt(x * x + y * y + z * z);
  if (!(Math.abs(s * s + w * w - 1) <= 2 * UNIT_TOLERANCE)) requireUnitQuat(q, 'q');
  const half = Math.atan2(s, w);
  // half / sin(half) -> 1 as the rotation vanishes; s = sin(half) for unit q
  const k = s > 1e-300 ? half / s : 1;
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  return out;
}

/** exp of the pure quaternion v (3 numbers, n phi / 2): the unit quaternion [n sin(phi/2), cos(phi/2)]. */
export function exp(out: Float64Array, v: ArrayLike<number>): Float64Array {
  const x = v[0]!, y = v[1]!, z = v[2]!;
  const half = Math.sqrt(x * x + y * y + z * z);
  if (!Number.isFinite(half)) throw new InvalidInputError('v', `must have 3 finite numbers, got [${Array.from(v).join(', ')}]`);
  // sin(h)/h by its series below 1e-4, where the quotient loses digits
  const k = half > 1e-4 ? Math.sin(half) / half : 1 - (half * half) / 6;
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  out[3] = Math.cos(half);
  return out;
}

/** out = v turned by the unit quaternion q (q v q^-1), as gl-matrix's vec3.transformQuat. */
export function rotateVector(out: Float64Array, q: QuatLike, v: ArrayLike<number>): Float64Array {
  return vec3.transformQuat(out, v as unknown as ReadonlyVec3, gl(q)) as Float64Array;
}
