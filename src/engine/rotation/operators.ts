import { InvalidInputError } from '../errors';
import type { QuatLike } from './quaternion';

/**
 * Shoemake's bisect(p, q) = (p + q) / |p + q|: the point halfway along the arc from p to q
 * on the 4D sphere, the quaternion analogue of the midpoint (p + q) / 2.
 */
export function bisect(out: Float64Array, p: QuatLike, q: QuatLike): Float64Array {
  let n = 0;
  for (let i = 0; i < 4; i++) {
    out[i] = p[i]! + q[i]!;
    n += out[i]! * out[i]!;
  }
  n = Math.sqrt(n);
  if (!(n > 0 && Number.isFinite(n))) {
    throw new InvalidInputError('q', 'is opposite to p (or not a number): the arc between them has no one midpoint');
  }
  for (let i = 0; i < 4; i++) out[i] = out[i]! / n;
  return out;
}

/**
 * Shoemake's double(p, q) = 2 (p . q) q - p: p reflected through q, i.e. the rotation from
 * p to q applied once more to q; the quaternion analogue of q + (q - p).
 */
export function double(out: Float64Array, p: QuatLike, q: QuatLike): Float64Array {
  const k = 2 * (p[0]! * q[0]! + p[1]! * q[1]! + p[2]! * q[2]! + p[3]! * q[3]!);
  if (!Number.isFinite(k)) throw new InvalidInputError('p', 'must have 4 finite numbers');
  for (let i = 0; i < 4; i++) out[i] = k * q[i]! - p[i]!;
  return out;
}
