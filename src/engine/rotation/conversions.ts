import { mat3, quat } from 'gl-matrix';
import { InvalidInputError } from '../errors';
import { requireFinite, type Vec3Like } from '../validate';
import { gl, requireUnitQuat, type QuatLike } from './quaternion';

/** The six Tait-Bryan orders; 'XYZ' is R = Rx(x) Ry(y) Rz(z), as three.js's Euler orders. */
export type EulerOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';
export const EULER_ORDERS: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];

const AXIS: Record<string, number> = { X: 0, Y: 1, Z: 2 };
const factor = new Float64Array(4), partial = new Float64Array(4);
const m = new Float64Array(9), turned = new Float64Array(9);

function requireOrder(order: string): EulerOrder {
  if (!(EULER_ORDERS as readonly string[]).includes(order)) {
    throw new InvalidInputError('order', `must be one of ${EULER_ORDERS.join(', ')}, got ${String(order)}`);
  }
  return order as EulerOrder;
}

/**
 * The quaternion of Euler angles (radians) `angles` = [x, y, z] in `order`: the product of
 * the three axis rotations in that order, e.g. 'XYZ' gives q = qx(x) qy(y) qz(z).
 */
export function quatFromEuler(out: Float64Array, angles: Vec3Like, order: EulerOrder = 'XYZ'): Float64Array {
  requireOrder(order);
  for (let d = 0; d < 3; d++) requireFinite(angles[d]!, `angles[${d}]`);
  out[0] = 0; out[1] = 0; out[2] = 0; out[3] = 1;
  for (const letter of order) {
    const axis = AXIS[letter]!;
    const half = angles[axis]! / 2;
    factor.fill(0);
    factor[axis] = Math.sin(half);
    factor[3] = Math.cos(half);
    partial.set(out);
    quat.multiply(out, partial, factor);
  }
  return out;
}

/** Row-major 3x3 rotation matrix of a unit quaternion into `out` (9 numbers). */
function rowMatrix(out: Float64Array, q: QuatLike): Float64Array {
  const x = q[0]!, y = q[1]!, z = q[2]!, w = q[3]!;
  out[0] = 1 - 2 * (y * y + z * z); out[1] = 2 * (x * y - z * w); out[2] = 2 * (x * z + y * w);
  out[3] = 2 * (x * y + z * w); out[4] = 1 - 2 * (x * x + z * z); out[5] = 2 * (y * z - x * w);
  out[6] = 2 * (x * z - y * w); out[7] = 2 * (y * z + x * w); out[8] = 1 - 2 * (x * x + y * y);
  return out;
}

/**
 * Euler angles (radians) of a unit quaternion in `order`, [x, y, z] by axis. For order
 * A B C with R = R_A(a) R_B(b) R_C(c), a comes from the last column, then R_A(-a) R =
 * R_B(b) R_C(c) gives b and c exactly (Mike Day's gimbal-safe extraction): at gimbal lock
 * (b = +-pi/2) a is taken as 0 and c carries the whole turn, and near it the three angles
 * still rebuild the rotation to rounding, where the usual fixed threshold (three.js
 * switches at |sin b| > 0.9999999) loses accuracy just inside it.
 */
export function eulerFromQuat(out: Float64Array, q: QuatLike, order: EulerOrder = 'XYZ'): Float64Array {
  requireOrder(order);
  requireUnitQuat(q, 'q');
  const i = AXIS[order[0]!]!, j = AXIS[order[1]!]!, k = AXIS[order[2]!]!;
  // +1 for the cyclic orders (XYZ, YZX, ZXY), -1 for the others
  const s = (j - i + 3) % 3 === 1 ? 1 : -1;
  rowMatrix(m, q);
  const at = (r: number, c: number, matrix: Float64Array = m) => matrix[r * 3 + c]!;
  const cosB = Math.hypot(at(i, i), at(i, j));
  // at the lock only a + c (or a - c) is defined: a = 0 there. cos(b) > 1e-14 still gives a
  // from the matrix (any a works, b and c absorb it); below it, the entries a would come
  // from are rounding noise (about 1e-15 at b = +-pi/2 exactly), and a = 0 leaves the
  // rebuilt rotation off by at most cos(b) < 1e-14 rad (a 1e-12 cut-off left 1e-12 rad)
  const a = cosB > 1e-14 ? Math.atan2(-s * at(j, k), at(k, k)) : 0;
  // R_A(-a) R: rows j and k turn by -a about axis i
  const ca = Math.cos(a), sa = Math.sin(a);
  for (let c = 0; c < 3; c++) {
    turned[i * 3 + c] = at(i, c);
    turned[j * 3 + c] = ca * at(j, c) + s * sa * at(k, c);
    turned[k * 3 + c] = -s * sa * at(j, c) + ca * at(k, c);
  }
  // the turned (k, k) entry is cos b >= 0 up to rounding, which can dip below 0 at the lock:
  // clamped, b stays in [-pi/2, pi/2]
  const b = Math.atan2(s * at(i, k, turned), Math.max(0, at(k, k, turned)));
  const c = Math.atan2(s * at(j, i, turned), at(j, j, turned));
  out[i] = a;
  out[j] = b;
  out[k] = c;
  return out;
}

/** The rotation by `angle` radians about `axis` (any non-zero length). */
export function quatFromAxisAngle(out: Float64Array, axis: Vec3Like, angle: number): Float64Array {
  requireFinite(angle, 'angle');
  for (let d = 0; d < 3; d++) requireFinite(axis[d]!, `axis[${d}]`);
  const n = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
  if (!(n > 0)) {
    if (angle === 0) return quat.identity(out) as Float64Array;
    throw new InvalidInputError('axis', 'must not be zero for a non-zero angle');
  }
  const k = Math.sin(angle / 2) / n;
  out[0] = axis[0]! * k; out[1] = axis[1]! * k; out[2] = axis[2]! * k; out[3] = Math.cos(angle / 2);
  return out;
}

/**
 * Axis (unit, into `axis`) and angle in [0, pi] of a unit quaternion: by atan2, accurate
 * for tiny angles (gl-matrix's getAxisAngle uses acos, which loses half the digits there).
 * The identity has angle 0 and axis x.
 */
export function axisAngleFromQuat(axis: Float64Array, q: QuatLike): number {
  requireUnitQuat(q, 'q');
  const sign = q[3]! < 0 ? -1 : 1;
  const x = sign * q[0]!, y = sign * q[1]!, z = sign * q[2]!, w = sign * q[3]!;
  const s = Math.hypot(x, y, z);
  if (s === 0) {
    axis[0] = 1; axis[1] = 0; axis[2] = 0;
    return 0;
  }
  axis[0] = x / s; axis[1] = y / s; axis[2] = z / s;
  return 2 * Math.atan2(s, w);
}

/** The rotation matrix of a unit quaternion, as a gl-matrix mat3 (column-major, 9 numbers). */
export function mat3FromQuat(out: Float64Array, q: QuatLike): Float64Array {
  requireUnitQuat(q, 'q');
  return mat3.fromQuat(out, gl(q)) as Float64Array;
}

/**
 * The unit quaternion of a rotation matrix (gl-matrix mat3, column-major) by Shepperd's
 * method (gl-matrix's fromMat3); refuses a matrix that is not a rotation (not orthonormal
 * to 1e-6, or a reflection).
 */
export function quatFromMat3(out: Float64Array, matrix: ArrayLike<number>): Float64Array {
  if (!matrix || matrix.length !== 9) throw new InvalidInputError('matrix', 'must have 9 numbers (a column-major 3x3)');
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) {
      let d = 0;
      for (let k = 0; k < 3; k++) d += matrix[r * 3 + k]! * matrix[c * 3 + k]!;
      if (!(Math.abs(d - (r === c ? 1 : 0)) <= 1e-6)) {
        throw new InvalidInputError('matrix', 'must be a rotation: its columns are not orthonormal');
      }
    }
  }
  const det = mat3.determinant(matrix as unknown as mat3);
  if (!(det > 0)) throw new InvalidInputError('matrix', 'must be a rotation, not a reflection (its determinant is negative)');
  quat.fromMat3(out, matrix as unknown as mat3);
  return quat.normalize(out, out) as Float64Array;
}

const basis = new Float64Array(9);

/**
 * The rotation that turns local +z to `forward` and local +y as near `up` as it can go
 * (the part of up perpendicular to forward): how an object or a camera is aimed, as
 * gluLookAt builds its frame. Refuses a zero forward and an up parallel to it.
 */
export function quatFromForwardUp(out: Float64Array, forward: Vec3Like, up: Vec3Like): Float64Array {
  for (let d = 0; d < 3; d++) {
    requireFinite(forward[d]!, `forward[${d}]`);
    requireFinite(up[d]!, `up[${d}]`);
  }
  const fn = Math.hypot(forward[0]!, forward[1]!, forward[2]!);
  if (!(fn > 0)) throw new InvalidInputError('forward', 'must not be zero');
  const zx = forward[0]! / fn, zy = forward[1]! / fn, zz = forward[2]! / fn;
  // x = up x z, then y = z x x
  let xx = up[1]! * zz - up[2]! * zy, xy = up[2]! * zx - up[0]! * zz, xz = up[0]! * zy - up[1]! * zx;
  const xn = Math.hypot(xx, xy, xz);
  if (!(xn > 1e-12 * Math.max(1, Math.hypot(up[0]!, up[1]!, up[2]!)))) {
    throw new InvalidInputError('up', 'must not be parallel to forward: the roll about forward would be undefined');
  }
  xx /= xn; xy /= xn; xz /= xn;
  const yx = zy * xz - zz * xy, yy = zz * xx - zx * xz, yz = zx * xy - zy * xx;
  // columns x, y, z of the rotation matrix (column-major, as gl-matrix)
  basis[0] = xx; basis[1] = xy; basis[2] = xz;
  basis[3] = yx; basis[4] = yy; basis[5] = yz;
  basis[6] = zx; basis[7] = zy; basis[8] = zz;
  quat.fromMat3(out, basis as unknown as mat3);
  return quat.normalize(out, out) as Float64Array;
}
