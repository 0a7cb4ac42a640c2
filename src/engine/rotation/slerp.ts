import { InvalidInputError } from '../errors';
import { UNIT_TOLERANCE, type QuatLike } from './quaternion';

/** How far |q|^2 may be from 1 (|q| within UNIT_TOLERANCE of 1), as requireUnitQuat. */
const UNIT_SQUARED = 2 * UNIT_TOLERANCE;

/**
 * Spherical linear interpolation along the shorter arc (Shoemake 1985):
 * slerp(a, b, u) = (sin((1 - u) w) a + sin(u w) b) / sin w, with w the angle between a and
 * b on the 4D sphere, b negated first when a . b < 0 (the dual representation: q and -q are
 * the same rotation). w = 2 atan2(|a - b|, |a + b|) and sin w = |a - b| |a + b| / 2 are
 * accurate at every angle, so no small-angle cut-off is needed: three.js switches to
 * linear interpolation below its cut-off (1e-6 rad of error there) and gl-matrix does not
 * renormalize its linear fallback (2e-7 off unit length). a and b must be unit quaternions.
 */
export function slerp(out: Float64Array, a: QuatLike, b: QuatLike, u: number): Float64Array {
  return slerpFlat(out, 0, a, 0, b, 0, u, true);
}

/**
 * slerp without choosing the shorter arc: from a towards b as given. Squad needs it for its
 * outer blend, whose ends may lie on opposite hemispheres; flipping there would jump.
 */
export function slerpAsGiven(out: Float64Array, a: QuatLike, b: QuatLike, u: number): Float64Array {
  return slerpFlat(out, 0, a, 0, b, 0, u, false);
}

/**
 * slerp on quaternions stored at offsets in flat arrays (as three.js's slerpFlat): what the
 * splines call, so a sample makes no array views. `shortest` chooses the shorter arc.
 */
export function slerpFlat(
  out: Float64Array, o: number, a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, u: number, shortest: boolean,
): Float64Array {
  const ax = a[ao]!, ay = a[ao + 1]!, az = a[ao + 2]!, aw = a[ao + 3]!;
  let bx = b[bo]!, by = b[bo + 1]!, bz = b[bo + 2]!, bw = b[bo + 3]!;
  // each of a and b unit (a check on |a|^2 + |b|^2 alone would pass a long a with a short b); NaN fails too
  const na = ax * ax + ay * ay + az * az + aw * aw, nb = bx * bx + by * by + bz * bz + bw * bw;
  if (!(Math.abs(na - 1) <= UNIT_SQUARED && Math.abs(nb - 1) <= UNIT_SQUARED) || !(u >= 0 && u <= 1)) {
    throwBadSlerp(Array.prototype.slice.call(a, ao, ao + 4), Array.prototype.slice.call(b, bo, bo + 4), u);
  }
  let d2 = (ax - bx) * (ax - bx) + (ay - by) * (ay - by) + (az - bz) * (az - bz) + (aw - bw) * (aw - bw);
  let s2 = (ax + bx) * (ax + bx) + (ay + by) * (ay + by) + (az + bz) * (az + bz) + (aw + bw) * (aw + bw);
  if (shortest && s2 < d2) {
    bx = -bx; by = -by; bz = -bz; bw = -bw;
    const t = d2; d2 = s2; s2 = t;
  }
  // the ends exactly: at u = 0 the first key, at u = 1 the second (with the sign it took)
  if (u === 1) {
    out[o] = bx; out[o + 1] = by; out[o + 2] = bz; out[o + 3] = bw;
    return out;
  }
  const d = Math.sqrt(d2), s = Math.sqrt(s2);
  const sinW = (d * s) / 2;
  if (d2 === 0 || u === 0 || !(sinW > 0)) {
    out[o] = ax; out[o + 1] = ay; out[o + 2] = az; out[o + 3] = aw;
    return out;
  }
  // atan(d / s) is atan2(d, s) for s >= 0 (s = 0 gives atan(Infinity) = pi/2), and cheaper
  const w = 2 * Math.atan(d / s);
  const ka = Math.sin((1 - u) * w) / sinW;
  const kb = Math.sin(u * w) / sinW;
  out[o] = ka * ax + kb * bx;
  out[o + 1] = ka * ay + kb * by;
  out[o + 2] = ka * az + kb * bz;
  out[o + 3] = ka * aw + kb * bw;
  return out;
}

/** Names the first of a, b, u that is wrong (a first, as the message reads). */
function throwBadSlerp(a: QuatLike, b: QuatLike, u: number): never {
  for (const [q, field] of [[a, 'a'], [b, 'b']] as const) {
    if (!q || q.length !== 4) throw new InvalidInputError(field, 'must be a quaternion [x, y, z, w]');
    const n2 = q[0]! * q[0]! + q[1]! * q[1]! + q[2]! * q[2]! + q[3]! * q[3]!;
    if (!(Math.abs(n2 - 1) <= UNIT_SQUARED)) {
      throw new InvalidInputError(field, Number.isFinite(n2)
        ? `must be a unit quaternion (length 1), got length ${Math.sqrt(n2)}`
        : `must have 4 finite numbers, got [${Array.from(q).join(', ')}]`);
    }
  }
  throw new InvalidInputError('u', `must be a number in [0, 1], got ${String(u)}`);
}

/**
 * Linear interpolation of the quaternions, then normalization, along the shorter arc:
 * the same path as slerp but not at an even pace (the chapter's "not equally spaced"): equal
 * steps along the chord subtend the largest angles mid-arc, where the chord is nearest the
 * centre, so the inbetweens spread out in the middle of a wide arc and bunch up near the keys.
 */
export function nlerp(out: Float64Array, a: QuatLike, b: QuatLike, u: number): Float64Array {
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!, bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  // the same unit check as slerp's (it also catches NaN), so that a bad key is named, not normalized away
  const na = ax * ax + ay * ay + az * az + aw * aw, nb = bx * bx + by * by + bz * bz + bw * bw;
  if (!(Math.abs(na - 1) <= UNIT_SQUARED && Math.abs(nb - 1) <= UNIT_SQUARED) || !(u >= 0 && u <= 1)) throwBadSlerp(a, b, u);
  const sign = ax * bx + ay * by + az * bz + aw * bw < 0 ? -1 : 1;
  // the ends exactly, as slerp
  if (u === 0 || u === 1) {
    const k = u === 0 ? 1 : sign;
    const q = u === 0 ? a : b;
    for (let i = 0; i < 4; i++) out[i] = k * q[i]!;
    return out;
  }
  let n = 0;
  for (let i = 0; i < 4; i++) {
    out[i] = (1 - u) * a[i]! + sign * u * b[i]!;
    n += out[i]! * out[i]!;
  }
  n = Math.sqrt(n);
  if (!(n > 0)) throw new InvalidInputError('b', 'a and b must be unit quaternions of finite numbers');
  for (let i = 0; i < 4; i++) out[i] = out[i]! / n;
  return out;
}
