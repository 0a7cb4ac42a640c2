import { InvalidInputError } from '../errors';
import { requireUnitQuat, type QuatLike } from './quaternion';

/**
 * Shoemake's bisect(p, q) = (p + q) / |p + q|: the point halfway along the arc from p to q
 * on the 4D sphere, the quaternion analogue of the midpoint (p + q) / 2.
 */
export function bisect(out: Float64Array, p: QuatLike, q: QuatLike): Float64Array {
  // (p + q) / |p + q| is the midpoint only for unit p and q; NaN is refused here too
  requireUnitQuat(p, 'p');
  requireUnitQuat(q, 'q');
  let n = 0;
  for (let i = 0; i < 4; i++) {
    out[i] = p[i]! + q[i]!;
    n += out[i]! * out[i]!;
  }
  n = Math.sqrt(n);
  if (!(n > 0)) {
    throw new InvalidInputError('q', 'is opposite to p: the arc between them has no one midpoint');
  }
  for (let i = 0; i < 4; i++) out[i] = out[i]! / n;
  return out;
}

/**
 * Shoemake's double(p, q) = 2 (p . q) q - p: p reflected through q, i.e. the rotation from
 * p to q applied once more to q; the quaternion analogue of q + (q - p).
 */
export function double(out: Float64Array, p: QuatLike, q: QuatLike): Float64Array {
  // a reflection through q, and a unit result, only for unit p and q; NaN is refused here too
  requireUnitQuat(p, 'p');
  requireUnitQuat(q, 'q');
  const k = 2 * (p[0]! * q[0]! + p[1]! * q[1]! + p[2]! * q[2]! + p[3]! * q[3]!);
  for (let i = 0; i < 4; i++) out[i] = k * q[i]! - p[i]!;
  return out;
}
