import { keyAt } from './keys';
import { conjugate, exp, log, multiply } from './quaternion';
import { slerpAsGiven, slerpFlat } from './slerp';

const inverse = new Float64Array(4), relative = new Float64Array(4);
const logNext = new Float64Array(3), logPrevious = new Float64Array(3), tangent = new Float64Array(3);
const along = new Float64Array(4), inner = new Float64Array(4);

/**
 * Shoemake's squad (spherical quadrangle, 1987): between keys q_n and q_{n+1},
 * squad = slerp(slerp(q_n, q_{n+1}, v), slerp(s_n, s_{n+1}, v), 2v(1 - v)), with the inner
 * points s_n = q_n exp(-(log(q_n^-1 q_{n+1}) + log(q_n^-1 q_{n-1})) / 4) that make the
 * curve C1; at the ends s = q. The same construction as gl-matrix's sqlerp (which takes
 * the inner points as given), except that the inner and outer slerps keep their ends'
 * signs: each s_n is on q_n's side, so the curve stays continuous where, between widely
 * spaced keys, sqlerp's choice of the shorter arc flips one of them to the other side.
 */
export class Squad {
  readonly segmentCount: number;
  private readonly inner: Float64Array;

  constructor(private readonly keys: Float64Array) {
    const count = keys.length / 4;
    this.segmentCount = count - 1;
    this.inner = new Float64Array(count * 4);
    for (let n = 0; n < count; n++) {
      const s = this.inner.subarray(n * 4, n * 4 + 4);
      const q = keyAt(keys, n);
      if (n === 0 || n === count - 1) {
        s.set(q);
        continue;
      }
      conjugate(inverse, q);
      log(logNext, multiply(relative, inverse, keyAt(keys, n + 1)));
      log(logPrevious, multiply(relative, inverse, keyAt(keys, n - 1)));
      for (let i = 0; i < 3; i++) tangent[i] = -(logNext[i]! + logPrevious[i]!) / 4;
      multiply(s, q, exp(relative, tangent));
    }
  }

  /** The inner point s_n of key n. */
  innerPoint(n: number): Float64Array {
    return this.inner.slice(n * 4, n * 4 + 4);
  }

  at(segment: number, v: number, out: Float64Array): Float64Array {
    slerpFlat(along, 0, this.keys, segment * 4, this.keys, segment * 4 + 4, v, true);
    slerpFlat(inner, 0, this.inner, segment * 4, this.inner, segment * 4 + 4, v, false);
    return slerpAsGiven(out, along, inner, 2 * v * (1 - v));
  }
}
