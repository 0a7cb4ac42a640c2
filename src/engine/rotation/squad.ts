import { keyAt } from './keys';
import { conjugate, exp, log, multiply } from './quaternion';
import { slerp, slerpAsGiven } from './slerp';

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
  /** Per key the inner point of its outgoing segment, then of its incoming one (8 numbers). */
  private readonly inner: Float64Array;
  /** Views made once, so that a sample makes none: the keys, and per segment its two inner points. */
  private readonly keyViews: Float64Array[];
  private readonly innerViews: Float64Array[];

  /**
   * `spacing`: per key the scales of its outgoing and incoming tangents (see
   * createQuaternionSpline's keyTimesSec), or null for evenly spaced keys. Squad's tangent
   * at q_n leaving is L+ + 2 log(q_n^-1 s_n) and arriving -L- - 2 log(q_n^-1 s_n), with
   * L+- = log(q_n^-1 q_{n+-1}); for the tangents f_out T and f_in T, T = (L+ - L-) / 2:
   * s_n(out) = q_n exp((f_out T - L+) / 2), s_n(in) = q_n exp(-(L- + f_in T) / 2), both
   * Shoemake's s_n when f = 1.
   */
  constructor(keys: Float64Array, spacing: Float64Array | null = null) {
    const count = keys.length / 4;
    this.segmentCount = count - 1;
    this.inner = new Float64Array(count * 8);
    for (let n = 0; n < count; n++) {
      const q = keyAt(keys, n);
      const out = this.inner.subarray(n * 8, n * 8 + 4), into = this.inner.subarray(n * 8 + 4, n * 8 + 8);
      if (n === 0 || n === count - 1) {
        out.set(q);
        into.set(q);
        continue;
      }
      conjugate(inverse, q);
      log(logNext, multiply(relative, inverse, keyAt(keys, n + 1)));
      log(logPrevious, multiply(relative, inverse, keyAt(keys, n - 1)));
      const fOut = spacing ? spacing[n * 2]! : 1, fIn = spacing ? spacing[n * 2 + 1]! : 1;
      for (let i = 0; i < 3; i++) tangent[i] = (fOut * (logNext[i]! - logPrevious[i]!) / 2 - logNext[i]!) / 2;
      multiply(out, q, exp(relative, tangent));
      for (let i = 0; i < 3; i++) tangent[i] = -(logPrevious[i]! + fIn * (logNext[i]! - logPrevious[i]!) / 2) / 2;
      multiply(into, q, exp(relative, tangent));
    }
    this.keyViews = Array.from({ length: count }, (_, n) => keyAt(keys, n));
    // segment n: s_n on its outgoing side, s_{n+1} on its incoming side
    this.innerViews = Array.from({ length: this.segmentCount * 2 }, (_, i) =>
      this.inner.subarray((i >> 1) * 8 + (i & 1) * 12, (i >> 1) * 8 + (i & 1) * 12 + 4));
  }

  /** The inner point s_n of key n, on its outgoing side (the only one for evenly spaced keys). */
  innerPoint(n: number): Float64Array {
    return this.inner.slice(n * 8, n * 8 + 4);
  }

  at(segment: number, v: number, out: Float64Array): Float64Array {
    slerp(along, this.keyViews[segment]!, this.keyViews[segment + 1]!, v);
    slerpAsGiven(inner, this.innerViews[segment * 2]!, this.innerViews[segment * 2 + 1]!, v);
    return slerpAsGiven(out, along, inner, 2 * v * (1 - v));
  }
}
