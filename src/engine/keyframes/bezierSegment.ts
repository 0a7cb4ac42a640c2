import type { KeyInterpolation } from './keys';

/**
 * A track's segments, one record each in one Float64Array: RECORD numbers, followed where the
 * track may need a time solve (a key with free or aligned handles) by the segment's inverse
 * table (inverseTable.ts; the track's stride: RECORD or RECORD + TABLE_SIZE; a track of
 * auto-clamped keys keeps no tables). Every segment, constant and linear too, is the 2D cubic
 * Bezier from (t_a, v_a) to (t_b, v_b) written in the local s in [0, 1] and in time units of
 * its span, tau = (time - t_a) / span:
 *   X(s) = 3 (1-s)^2 s u1 + 3 (1-s) s^2 u2 + s^3        (time, control points 0, u1, u2, 1)
 *   V(s) = C0 + C1 s + C2 s^2 + C3 s^3                   (value, Bernstein V0..V3 in monomials)
 * TA, TB are t_a and t_b (the track checks the segment found last against its own record,
 * one cache line with everything an evaluation at thirds reads); INV_SPAN is 1 / span (a
 * product on the sample's path instead of a quotient), never 0 in a written record (span is
 * finite), so a record still all zeros is one not yet written (the track writes a segment
 * when first read, and TA = TB = 0 holds no time); SOLVE is 0 when u1 = 1/3 and u2 = 2/3,
 * where X(s) = s and no time solve is needed (constant, linear, and every Bezier between
 * auto, auto-clamped or vector keys), else TABLE_PENDING until the inverse table is written
 * and then its certificate (inverseTable.ts); LO, HI bound the control values
 * (the convex hull); D, E, F are V1 - V0, V2 - V1, V3 - V2, for the slope at an end where
 * dX/ds = 0; P1..P3 are X in monomials.
 */
export const TA = 0, TB = 1, INV_SPAN = 2, SOLVE = 3, C0 = 4, C1 = 5, C2 = 6, C3 = 7, LO = 8, HI = 9;
export const U1 = 10, U2 = 11, D = 12, E = 13, F = 14;
/** X(s) = P1 s + P2 s^2 + P3 s^3, the time in monomials for the solve. */
export const P1 = 15, P2 = 16, P3 = 17;
export const RECORD = 18;
/** SOLVE of a segment that solves for time before its inverse table is written (inverseTable.ts). */
export const TABLE_PENDING = 2 ** 25;

/** Handles whose time lands within this of a third of the span run at s = tau (time error below 1e-15 of the span). */
const THIRD_SNAP = 1e-15;

/**
 * Writes the segment whose record is at offset o (and its table after it: `table` says the
 * record has room for one), from (ta, va) to (tb, vb), starting at a key of `interpolation`, with
 * the first key's out handle (outDt >= 0, outDv) and the second's in handle (inDt <= 0,
 * inDv). Returns false when a number overflows (the caller refuses the keys).
 *
 * An overlong pair (outDt - inDt > span) is scaled, dt and dv together, by
 * span / (outDt - inDt), Blender's BKE_fcurve_correct_bezpart: the handles keep their
 * slopes (so C1 at aligned and auto keys survives) and meet in time, u1 = u2, so X stays
 * monotone. With 0 <= u1 <= u2 <= 1 the Bernstein coefficients of X' are all >= 0 and X'
 * > 0 inside (0, 1): time runs forward, X is a bijection of [0, 1].
 *
 * A control value outside [min(va, vb), max(va, vb)] by rounding only (8 eps of the values'
 * size) is put back on it: auto-clamped and vector handles lie within in exact arithmetic,
 * and the evaluation's clamp to the hull then keeps their segments within to the last bit.
 */
export function writeSegment(
  seg: Float64Array, o: number, table: boolean, interpolation: KeyInterpolation,
  ta: number, tb: number, va: number, vb: number,
  outDt: number, outDv: number, inDt: number, inDv: number,
): boolean {
  const span = tb - ta;
  let u1 = 1 / 3, u2 = 2 / 3, v1: number, v2: number;
  if (interpolation === 'constant') {
    v1 = v2 = vb = va;
  } else if (interpolation === 'linear') {
    v1 = va + (vb - va) / 3;
    v2 = vb - (vb - va) / 3;
  } else {
    const a = outDt, c = -inDt;
    let dvA = outDv, dvC = inDv;
    if (a + c > span) {
      // a + c may overflow for handles near 1e308 long; their ratios to the longer cannot
      const m = Math.max(a, c), ra = a / m, rc = c / m;
      const f = span / m / (ra + rc);
      dvA *= f;
      dvC *= f;
      u1 = u2 = ra / (ra + rc);
    } else {
      u1 = a / span;
      u2 = Math.max(u1, 1 - c / span);
    }
    if (Math.abs(u1 - 1 / 3) <= THIRD_SNAP && Math.abs(u2 - 2 / 3) <= THIRD_SNAP) {
      u1 = 1 / 3;
      u2 = 2 / 3;
    }
    const lo = Math.min(va, vb), hi = Math.max(va, vb), slack = 8 * Number.EPSILON * (Math.abs(va) + Math.abs(vb));
    v1 = ontoRange(va + dvA, lo, hi, slack);
    v2 = ontoRange(vb + dvC, lo, hi, slack);
  }
  seg[o + TA] = ta;
  seg[o + TB] = tb;
  seg[o + INV_SPAN] = 1 / span;
  seg[o + U1] = u1;
  seg[o + U2] = u2;
  const solve = u1 === 1 / 3 && u2 === 2 / 3 ? 0 : TABLE_PENDING;
  // the track makes room for tables wherever a key takes given handles (track.ts); handles it
  // makes itself are a third of their interval long, so this is a mistake in the engine
  if (solve !== 0 && !table) throw new Error('keyframes: a segment with handles off the thirds in a track without room for tables');
  seg[o + SOLVE] = solve;
  // Bernstein to monomial: c1 = 3 (V1 - V0), c2 = 3 (V0 - 2 V1 + V2), c3 = V3 - V0 + 3 (V1 - V2)
  seg[o + C0] = va;
  seg[o + C1] = 3 * (v1 - va);
  seg[o + C2] = 3 * (va - 2 * v1 + v2);
  seg[o + C3] = vb - va + 3 * (v1 - v2);
  seg[o + LO] = Math.min(va, v1, v2, vb);
  seg[o + HI] = Math.max(va, v1, v2, vb);
  seg[o + D] = v1 - va;
  seg[o + E] = v2 - v1;
  seg[o + F] = vb - v2;
  if (interpolation === 'linear') {
    // the line itself, not its Bezier at thirds: V(s) = va + (vb - va) s with one rounding
    seg[o + C1] = vb - va;
    seg[o + C2] = seg[o + C3] = 0;
  }
  seg[o + P1] = 3 * u1;
  seg[o + P2] = 3 * (u2 - 2 * u1);
  seg[o + P3] = 1 + 3 * (u1 - u2);
  for (let i = o; i < o + RECORD; i++) if (!Number.isFinite(seg[i]!)) return false;
  return true;
}

function ontoRange(x: number, lo: number, hi: number, slack: number): number {
  if (x < lo && x >= lo - slack) return lo;
  if (x > hi && x <= hi + slack) return hi;
  return x;
}

const MAX_STEPS = 64;
/**
 * The solve stops once |X(s) - tau| <= S_ROUNDING s X'(s): s is then within its own
 * rounding (half an ulp of s is at most 1.1e-16 s), below which no double does better.
 */
const S_ROUNDING = 2.3e-16;

/**
 * The s in [0, 1] with X(s) = tau (X of the segment's u1, u2; see RECORD), from `start`.
 * Halley's method (cubic convergence: from a start 1e-6 off, one step leaves about
 * 1e-18), safeguarded by bisection: X is increasing, so the sign of
 * X(s) - tau tells which side of s the root is on, and a bracket [lo, hi] kept around it
 * takes the midpoint whenever a step would leave it (or its denominator vanishes). The
 * residual after a step delta comes from the cubic's exact Taylor expansion,
 * r + X' delta + X''/2 delta^2 + p3 delta^3, instead of a new evaluation of X; the solve
 * stops once that residual puts s within its own rounding (S_ROUNDING): the time is then
 * right to about 1e-16 of the span, against the 1e-12 that was asked for, and relative to
 * tau where s ~ sqrt(tau) near a vertical handle; the value is off by |dv/dt| times that.
 * Where X' -> 0 (a handle of dt 0) the root is a square or cube root of tau and the
 * bracket carries the steps there; 64 steps bound the worst case (bisection alone gets
 * below 1e-19 in that many).
 */
export function solveTime(tau: number, u1: number, u2: number, start = tau): number {
  return solveCubic(tau, 3 * u1, 3 * (u2 - 2 * u1), 1 + 3 * (u1 - u2), start);
}

/** solveTime with X(s) = p1 s + p2 s^2 + p3 s^3 given in monomials (as the segments keep them). */
export function solveCubic(tau: number, p1: number, p2: number, p3: number, start: number): number {
  if (!(tau > 0)) return 0;
  if (tau >= 1) return 1;
  let lo = 0, hi = 1, s = start;
  let r = (s * p1 - tau) + s * s * (p2 + s * p3); // Estrin's form, as the inverse table's pieces
  for (let step = 0; step < MAX_STEPS; step++) {
    if (r === 0) return s;
    if (r < 0) lo = s;
    else hi = s;
    const d = p1 + s * (2 * p2 + 3 * p3 * s), h = p2 + 3 * p3 * s; // X' and X''/2
    let next = s - (r * d) / (d * d - r * h);
    if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
    const delta = next - s;
    r += delta * (d + delta * (h + delta * p3));
    s = next;
    if (Math.abs(r) <= S_ROUNDING * s * d || delta === 0) return s;
  }
  return s;
}

/**
 * dX/ds at s, in Bernstein form 3 ((1-s)^2 u1 + 2 s (1-s) (u2 - u1) + s^2 (1 - u2)): a sum of
 * terms >= 0, so it is never negative by rounding and keeps its relative accuracy where it
 * is small (near an end with a handle of dt 0), unlike the monomial form.
 */
export function timeSlope(s: number, u1: number, u2: number): number {
  const r = 1 - s;
  return 3 * (r * r * u1 + 2 * s * r * (u2 - u1) + s * s * (1 - u2));
}

/**
 * dV/dX at an end of a segment where dX/ds = 0 (a handle of dt 0), the limit of
 * V'(s) / X'(s) as s -> 0 (atStart) or 1. With Bernstein differences a, b, c of X
 * (u1, u2 - u1, 1 - u2) and d, e, f of V, X'(s) = 3 ((1-s)^2 a + 2 s (1-s) b + s^2 c) and
 * V' alike; at s = 0 with a = 0 the leading terms give: d != 0, V' -> 3 d while X' -> 0:
 * the curve is vertical, the limit is infinite with the sign of d (a vertical handle of
 * dv != 0; no finite number would be right); d = 0 and b > 0: e / b (a handle of length 0
 * points the curve at the next control point, as L'Hopital's rule gives); b = 0 too
 * (X(s) = s^3): infinite unless e = 0, then f / c. The end s = 1 mirrors this.
 */
export function endSlope(atStart: boolean, u1: number, u2: number, d: number, e: number, f: number): number {
  const b = u2 - u1;
  const near = atStart ? d : f, far = atStart ? f : d, farX = atStart ? 1 - u2 : u1;
  if (near !== 0) return near * Infinity;
  if (b > 0) return e / b;
  if (e !== 0) return e * Infinity;
  return far / farX;
}
