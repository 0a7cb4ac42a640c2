import { InvalidInputError } from '../errors';
import type { QuatLike } from './quaternion';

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
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!;
  let bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  let d2 = (ax - bx) ** 2 + (ay - by) ** 2 + (az - bz) ** 2 + (aw - bw) ** 2;
  let s2 = (ax + bx) ** 2 + (ay + by) ** 2 + (az + bz) ** 2 + (aw + bw) ** 2;
  // |a - b|^2 + |a + b|^2 = 2 (|a|^2 + |b|^2) = 4 for unit inputs: a free check that also catches NaN
  if (!(Math.abs(d2 + s2 - 4) <= 1e-5) || !(u >= 0 && u <= 1)) throwBadSlerp(a, b, u);
  if (s2 < d2) {
    bx = -bx; by = -by; bz = -bz; bw = -bw;
    const t = d2; d2 = s2; s2 = t;
  }
  // the ends exactly: at u = 0 the first key, at u = 1 the second (with the sign it took)
  if (d2 === 0 || u === 0) {
    out[0] = ax; out[1] = ay; out[2] = az; out[3] = aw;
    return out;
  }
  if (u === 1) {
    out[0] = bx; out[1] = by; out[2] = bz; out[3] = bw;
    return out;
  }
  const d = Math.sqrt(d2), s = Math.sqrt(s2);
  const w = 2 * Math.atan2(d, s);
  const sinW = (d * s) / 2;
  const ka = Math.sin((1 - u) * w) / sinW;
  const kb = Math.sin(u * w) / sinW;
  out[0] = ka * ax + kb * bx;
  out[1] = ka * ay + kb * by;
  out[2] = ka * az + kb * bz;
  out[3] = ka * aw + kb * bw;
  return out;
}

/**
 * slerp without choosing the shorter arc: from a towards b as given. Squad needs it for its
 * outer blend, whose ends may lie on opposite hemispheres; flipping there would jump.
 */
export function slerpAsGiven(out: Float64Array, a: QuatLike, b: QuatLike, u: number): Float64Array {
  const d2 = (a[0]! - b[0]!) ** 2 + (a[1]! - b[1]!) ** 2 + (a[2]! - b[2]!) ** 2 + (a[3]! - b[3]!) ** 2;
  const s2 = (a[0]! + b[0]!) ** 2 + (a[1]! + b[1]!) ** 2 + (a[2]! + b[2]!) ** 2 + (a[3]! + b[3]!) ** 2;
  if (!(Math.abs(d2 + s2 - 4) <= 1e-5) || !(u >= 0 && u <= 1)) throwBadSlerp(a, b, u);
  const d = Math.sqrt(d2), s = Math.sqrt(s2);
  const w = 2 * Math.atan2(d, s);
  const sinW = (d * s) / 2;
  if (d2 === 0 || !(sinW > 0)) {
    for (let i = 0; i < 4; i++) out[i] = a[i]!;
    return out;
  }
  const ka = Math.sin((1 - u) * w) / sinW, kb = Math.sin(u * w) / sinW;
  for (let i = 0; i < 4; i++) out[i] = ka * a[i]! + kb * b[i]!;
  return out;
}

function throwBadSlerp(a: QuatLike, b: QuatLike, u: number): never {
  if (!(u >= 0 && u <= 1)) throw new InvalidInputError('u', `must be a number in [0, 1], got ${String(u)}`);
  const na = Math.hypot(a[0]!, a[1]!, a[2]!, a[3]!);
  if (!(Math.abs(na - 1) <= 1e-5)) throw new InvalidInputError('a', `must be a unit quaternion, got length ${na}`);
  throw new InvalidInputError('b', `must be a unit quaternion, got length ${Math.hypot(b[0]!, b[1]!, b[2]!, b[3]!)}`);
}

/**
 * Linear interpolation of the quaternions, then normalization, along the shorter arc:
 * the same path as slerp but not at an even pace (the chapter's "not equally spaced"), the
 * inbetweens bunch up in the middle of a wide arc.
 */
export function nlerp(out: Float64Array, a: QuatLike, b: QuatLike, u: number): Float64Array {
  if (!(u >= 0 && u <= 1)) throw new InvalidInputError('u', `must be a number in [0, 1], got ${String(u)}`);
  const sign = a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]! < 0 ? -1 : 1;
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
