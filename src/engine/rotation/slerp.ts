import { InvalidInputError } from '../errors';
import { UNIT_TOLERANCE, type QuatLike } from './quaternion';
import { asinTail } from './trig';

/** How far |q|^2 may be from 1 (|q| within UNIT_TOLERANCE of 1), as requireUnitQuat. */
const UNIT_SQUARED = 2 * UNIT_TOLERANCE;

/*
 * Near arcs. Where a and b are close, sin(t w) / sin w is a polynomial in x = |a - b|^2 and t
 * (w the 4D angle, x = 4 sin^2(w / 2) = 2 (1 - cos w); b with the sign nearer a). With
 * f(t) = sin(t w) / (t sin w) (D. Eberly, "A Fast and Accurate Algorithm for Computing SLERP",
 * 2011: his series in 1 - cos w = x / 2, the same one),
 *   f(t) = sum_k c_k(t) x^k,  c_0 = 1,  c_k = c_{k-1} (k^2 - t^2) / (2k (2k + 1)),
 * analytic in x around x = 0 (cos w = 1): no trig and no division near a = b. Bound on what
 * is left after K terms: for |t| <= 1, c_k(t) <= c_k(0) = prod_j j / (2 (2j + 1)): 1/6,
 * 1/30, 1/140, 1/630, 1/2772 for k = 1..5, and each term is the one before times at most
 * (k + 1) x / (2 (2k + 3)) < x / 4, so the tail after K terms is at most
 * c_{K+1}(0) x^{K+1} / (1 - x / 4), of f (which is 1 + O(x / 6)):
 *   - slerp's near arcs, x <= 2^-17 (a rotation of 5.5e-3 rad), K = 2: at most
 *     2^-51 / 140 = 3.2e-18, a 35th of a double's rounding (1.1e-16);
 *   - slerpArc's series past them (below), K = 6 and 9.
 * The near arc's x is |a|^2 + |b|^2 - 2 |a . b|, from the squared lengths the unit check
 * needs anyway and the dot product, fewer operations than |a -+ b|^2 (slerpArc's). Its
 * absolute rounding error of a few 1e-16 moves f by at most (1 - t^2) / 6 times that: under
 * 1e-16. The direction of the result comes from a and b themselves, not from x.
 *
 * The near arc is written in slerp itself; every other arc, the ends and a = +-b are
 * arcSlerp's, called after slerp's own checks (no second one), with u and n = |a|^2 + |b|^2
 * through the module scratch ARC_U; bad input goes to slerpArc, which names the field. V8
 * (node 20) inlines a function of at most 460 bytes of bytecode into its caller, and at most
 * 920 bytes in all into one compiled function, counting what a callee's own optimized code
 * has inlined: slerp (419 bytes; unitGap and nearRatio inline into it) is inlined, arcSlerp
 * (past 460) never is, and slerpArc, small now, only from a call that never gets hot (a
 * slerpArc inlined into slerp, as it was while the ends went there, left slerp too big to
 * inline into the bench's loop: 60 ns at 1e-3 rad). Tried, on wide arcs (bench section 7's
 * loop, three's slerpQuaternions at 46-48 ns): through slerpArc (re-checked, u boxed into a
 * heap number for the call, one atan and two sines) 58-62 ns; through arcSlerp with the same
 * atan and sines, or with one sine and cosine from the arc's midpoint (below), or with one
 * square root and one division in place of two and three: as fast; with the cosine as
 * sqrt(1 - sin^2): slower. What the time waited on was the chain of square root, division,
 * atan polynomial and sine polynomial, one after the other: the angle's polynomial in X (trig.ts
 * asinTail) needs neither a square root nor a division before it, and 1 / |a + b| is taken
 * beside the chain: 55 ns.
 */

/** |q|^2 - 1, summed in pairs (a shorter chain than left to right). */
function unitGap(x: number, y: number, z: number, w: number): number {
  return ((x * x + y * y) + (z * z + w * w)) - 1;
}

/** sin(t w) / sin w for |t| <= 1 and x = |a - b|^2 <= 2^-17: t f(t), f's series to 2 terms (see above). */
function nearRatio(t: number, x: number): number {
  // c_1 = (1 - t^2) / 6, c_2 = c_1 (4 - t^2) / 20
  return t * (1 + (1 - t * t) * x * 0.16666666666666666 * (1 + (4 - t * t) * x * 0.05));
}

/**
 * Spherical linear interpolation along the shorter arc (Shoemake 1985):
 * slerp(a, b, u) = (sin((1 - u) w) a + sin(u w) b) / sin w, with w the angle between a and
 * b on the 4D sphere, b negated first when a . b < 0 (the dual representation: q and -q are
 * the same rotation). a and b must be unit quaternions.
 *
 * Near arcs (rotations up to 5.5e-3 rad) take the series of nearRatio, here; the other arcs,
 * the ends and a = +-b are arcSlerp's, bad input slerpArc's. There is no linear cut-off,
 * where three.js interpolates linearly (4e-12 rad of error at a rotation of 1e-3 rad) and
 * gl-matrix does not renormalize (2e-7 off unit length).
 */
export function slerp(out: Float64Array, a: QuatLike, b: QuatLike, u: number): Float64Array {
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!;
  const bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  // c = |a . b|, and b's weight takes the sign of a . b (both ratios are odd in it)
  let c = (ax * bx + ay * by) + (az * bz + aw * bw), v = u, k = 1;
  if (c < 0) {
    c = -c;
    v = -u;
    k = -1;
  }
  // x = |a -+ b|^2 from the unit gaps and c; i = u (1 - u) is > 0 strictly inside [0, 1], 0 at
  // the ends, and < 0 or NaN outside
  const ea = unitGap(ax, ay, az, aw), eb = unitGap(bx, by, bz, bw), n = 2 + (ea + eb), x = n - 2 * c, t = 1 - u, i = u * t;
  // each of a and b unit (|q|^2 - 1 within UNIT_SQUARED, squared: NaN fails too) and u in
  // [0, 1]; else slerpArc, whose check names the field (a call that never gets hot, so V8
  // does not inline slerpArc here, which would leave slerp too big to inline into its callers)
  if (!(ea * ea <= 4e-12 && eb * eb <= 4e-12 && i >= 0)) return slerpArc(out, a, b, u);
  // past the near arcs (0.00000762939453125 = 2^-17), and the ends and x <= 0 (a = +-b, or
  // arcs below rounding: arcSlerp's d^2 from the components sees them)
  if (x > 0.00000762939453125 || !(x > 0 && i > 0)) {
    ARC_U[0] = u;
    ARC_U[1] = n;
    return arcSlerp(out, a, b, k);
  }
  const ka = nearRatio(t, x), kb = nearRatio(v, x);
  out[0] = ka * ax + kb * bx;
  out[1] = ka * ay + kb * by;
  out[2] = ka * az + kb * bz;
  out[3] = ka * aw + kb * bw;
  return out;
}

/**
 * Below SERIES_LIMIT in |a - b|^2 (a 4D angle of 0.25 rad, a rotation of 0.5 rad) arcSlerp
 * takes the series too, nine terms (2.6e-7 x^10 < 3e-19 left at the limit); six
 * (1.9e-5 x^7 < 4e-20) below 2^-7.
 */
const SERIES_LIMIT = 2 ** -4;
const SERIES_LIMIT_6 = 2 ** -7;

/** u for arcSlerp: a double passed to a call V8 does not inline is boxed (a heap number a call); through here it is not. */
const ARC_U = new Float64Array(2);

/**
 * slerp's checks, then arcSlerp on every arc: for slerp's bad input (named here), and for
 * callers that V8 would not inline slerp into anyway (the Bezier's at(), too large), where
 * slerp's own near-arc test would only be done twice. Not exported from the engine: callers
 * outside use slerp. The shorter arc by the sign of a . b and n = |a|^2 + |b|^2, each summed
 * as slerp sums it: past the near arcs the two give the same bits.
 */
export function slerpArc(out: Float64Array, a: QuatLike, b: QuatLike, u: number): Float64Array {
  // each of a and b unit (a check on |a|^2 + |b|^2 alone would pass a long a with a short
  // b), and u in [0, 1] (u (1 - u) >= 0 exactly there); NaN fails both. One test, then the
  // throw names the field.
  const ea = unitGap(a[0]!, a[1]!, a[2]!, a[3]!), eb = unitGap(b[0]!, b[1]!, b[2]!, b[3]!);
  if (!(Math.max(Math.abs(ea), Math.abs(eb)) <= UNIT_SQUARED && u * (1 - u) >= 0)) throwBadSlerp(a, b, u);
  return slerpUnit(out, a, b, u);
}

/**
 * slerpArc without its checks (slerpArc's after them), for a and b known unit (to rounding)
 * and u in [0, 1]: the Bezier's de Casteljau steps between points that are its own slerps' results.
 */
export function slerpUnit(out: Float64Array, a: QuatLike, b: QuatLike, u: number): Float64Array {
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!;
  const bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  ARC_U[0] = u;
  ARC_U[1] = 2 + (unitGap(ax, ay, az, aw) + unitGap(bx, by, bz, bw));
  return arcSlerp(out, a, b, (ax * bx + ay * by) + (az * bz + aw * bw) < 0 ? -1 : 1);
}

/**
 * slerp(a, k b, u) for u = ARC_U[0] in [0, 1], a and b unit, n = ARC_U[1] = |a|^2 + |b|^2 and
 * k = +-1 the sign of a . b, with no checks (slerp and slerpArc make them): the ends exactly,
 * a = k b, and the arcs past slerp's near ones. d^2 = |a - k b|^2 from the components (the
 * near arcs' n - 2 |a . b| is a few 1e-16 off: too much for the angle).
 *
 * Below SERIES_LIMIT the two ratios are nearRatio's series to more terms, with x = d^2 (each
 * term is the one before times (k^2 - v^2) x / (2k (2k + 1)) < x / 4; the sum is
 * 1 + O(x / 6), so its rounding stays in its last place): cheaper than the angle and its sines,
 * so that shorter arcs (such as a Bezier's inner de Casteljau steps) cost less.
 *
 * Above it, from the midpoint of the arc: with W half the 4D angle, a and k b at -W and +W
 * from m = (a + k b) / s, s = |a + k b|, and n = (k b - a) / d orthogonal to m (|a| = |b|),
 *   slerp = cos(phi) m + sin(phi) n,  phi = (2u - 1) W,  |phi| <= W <= pi / 4,
 * so ka = cos(phi) / s - sin(phi) / d and kb = cos(phi) / s + sin(phi) / d: one sine and one
 * cosine of one argument within fdlibm's kernels' range, no reduction and no branch. W =
 * asin(sqrt X), X = sin^2 W = d^2 / (d^2 + s^2) = d^2 / (2 n) (exact for |a| = |b|), written
 * d^2 (1/2 - n / 8) (first order in n - 2, as 1 / sqrt(2 n) is 3/4 - n / 8: no division), so
 * that with f = phi / d = (2u - 1) (1 + X H(X)) / sqrt(2 n) (trig.ts asinTail's H),
 * sin(phi) / d = f + f y (S1 + y r) and y = phi^2 = f^2 d^2: d itself is never needed, and
 * 1 / s (s^2 = 2 n - d^2; its square root and division) is beside the chain to the result.
 * Over d^2 in (2^-4, 2], 5.3e-16 rad at worst against the reference in 3000 seeded pairs
 * (the sines before: 4.7e-16).
 */
function arcSlerp(out: Float64Array, a: QuatLike, b: QuatLike, k: number): Float64Array {
  const u = ARC_U[0]!;
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!;
  const bx = k * b[0]!, by = k * b[1]!, bz = k * b[2]!, bw = k * b[3]!;
  // |a - b|^2 summed in pairs (a shorter chain than left to right)
  const e2 = ((ax - bx) * (ax - bx) + (ay - by) * (ay - by)) + ((az - bz) * (az - bz) + (aw - bw) * (aw - bw));
  // the ends exactly: at u = 0 the first key, at u = 1 the second (with the sign it took);
  // a = k b exactly (d^2 = 0) is a at every u
  if (u === 1) {
    out[0] = bx; out[1] = by; out[2] = bz; out[3] = bw;
    return out;
  }
  if (u === 0 || e2 === 0) {
    out[0] = ax; out[1] = ay; out[2] = az; out[3] = aw;
    return out;
  }
  let ka: number, kb: number;
  if (e2 <= SERIES_LIMIT) {
    // the series, nested, to as many terms as x needs. xk = x / (2k (2k + 1)) is term k over
    // term k - 1, but for its (k^2 - v^2).
    const v = 1 - u, v2 = v * v, u2 = u * u, x = e2;
    const x1 = x * (1 / 6), x2 = x * (1 / 20), x3 = x * (1 / 42), x4 = x * (1 / 72), x5 = x * (1 / 110), x6 = x * (1 / 156);
    if (x <= SERIES_LIMIT_6) {
      ka = v * (1 + (1 - v2) * x1 * (1 + (4 - v2) * x2 * (1 + (9 - v2) * x3 * (1 + (16 - v2) * x4
        * (1 + (25 - v2) * x5 * (1 + (36 - v2) * x6))))));
      kb = u * (1 + (1 - u2) * x1 * (1 + (4 - u2) * x2 * (1 + (9 - u2) * x3 * (1 + (16 - u2) * x4
        * (1 + (25 - u2) * x5 * (1 + (36 - u2) * x6))))));
    } else {
      // nine terms: the k-th is the product a1 ... ak of ak = (k^2 - v^2) xk (bk for u),
      // from prefix products (about half the nested form's chain of dependent operations)
      // and summed small terms first, so that 1 + (the rest) is the one rounding that counts
      const x7 = x * (1 / 210), x8 = x * (1 / 272), x9 = x * (1 / 342);
      const a1 = (1 - v2) * x1, a2 = (4 - v2) * x2, a3 = (9 - v2) * x3, a4 = (16 - v2) * x4, a5 = (25 - v2) * x5;
      const a6 = (36 - v2) * x6, a7 = (49 - v2) * x7, a8 = (64 - v2) * x8, a9 = (81 - v2) * x9;
      const a12 = a1 * a2, a14 = a12 * (a3 * a4), a56 = a5 * a6, a16 = a14 * a56, a18 = a14 * (a56 * (a7 * a8));
      ka = v * (1 + ((a1 + a12 + a12 * a3) + ((a14 + a14 * a5) + (a16 + a16 * a7) + (a18 + a18 * a9))));
      const b1 = (1 - u2) * x1, b2 = (4 - u2) * x2, b3 = (9 - u2) * x3, b4 = (16 - u2) * x4, b5 = (25 - u2) * x5;
      const b6 = (36 - u2) * x6, b7 = (49 - u2) * x7, b8 = (64 - u2) * x8, b9 = (81 - u2) * x9;
      const b12 = b1 * b2, b14 = b12 * (b3 * b4), b56 = b5 * b6, b16 = b14 * b56, b18 = b14 * (b56 * (b7 * b8));
      kb = u * (1 + ((b1 + b12 + b12 * b3) + ((b14 + b14 * b5) + (b16 + b16 * b7) + (b18 + b18 * b9))));
    }
  } else {
    // X = e2 / (2 n) to first order in n - 2, and 1 / sqrt(2 n) = 3/4 - n / 8 (n = |a|^2 + |b|^2)
    const n = ARC_U[1]!, X = e2 * (0.5 - 0.125 * n), g = (2 * u - 1) * (0.75 - 0.125 * n);
    // 1 / s, s^2 = |a + k b|^2 = 2 n - d^2: its square root and division beside the chain
    const is = 1 / Math.sqrt(2 * n - e2);
    // f = phi / d = g (1 + X H(X)), written g + g X H (the sum's rounding at the size of g X H);
    // y = phi^2 = f^2 d^2
    const f = g + (g * X) * asinTail(X);
    const y = (f * f) * e2, y2 = y * y, fy = f * y;
    // k_sin.c's x + x z (S1 + z r) over d, its terms after S1 in pairs (a shorter chain)
    const sine = f + (fy * -1.66666666666666324348e-01 + (fy * y) * ((8.33333333332248946124e-03 + y * -1.98412698298579493134e-04)
      + y2 * ((2.75573137070700676789e-06 + y * -2.50507602534068634195e-08) + y2 * 1.58969099521155010221e-10)));
    // FreeBSD k_cos.c's c + (((1 - c) - z/2) + z r), r's terms in pairs
    const r = y * ((4.16666666666666019037e-02 + y * -1.38888888888741095749e-03) + y2 * (2.48015872894767294178e-05 + y * -2.75573143513906633035e-07))
      + (y * y2 * y2) * (2.08757232129817482790e-09 + y * -1.13596475577881948265e-11);
    const hy = 0.5 * y, c = 1 - hy;
    const cosine = (c + (((1 - c) - hy) + y * r)) * is;
    ka = cosine - sine;
    kb = cosine + sine;
  }
  out[0] = ka * ax + kb * bx;
  out[1] = ka * ay + kb * by;
  out[2] = ka * az + kb * bz;
  out[3] = ka * aw + kb * bw;
  return out;
}

/**
 * slerp without choosing the shorter arc: from a towards b as given. Squad needs it for its
 * inner and outer blends, whose ends may lie on opposite hemispheres; flipping there would jump.
 * Where the given arc is the shorter one this is slerp (the same test, a . b < 0 summed as slerp
 * sums it, so slerp keeps b); the longer arc (w in (pi/2, pi)) is past slerp's polynomials, and takes
 * Math's atan2 and sin: w = 2 atan2(|a - b|, |a + b|), sin w = |a - b| |a + b| / 2.
 */
export function slerpAsGiven(out: Float64Array, a: QuatLike, b: QuatLike, u: number): Float64Array {
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!;
  const bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  // slerp's own a . b, bit for bit, so that the two agree on which arc is shorter
  if (!((ax * bx + ay * by) + (az * bz + aw * bw) < 0)) return slerp(out, a, b, u);
  const e2 = ((ax - bx) * (ax - bx) + (ay - by) * (ay - by)) + ((az - bz) * (az - bz) + (aw - bw) * (aw - bw));
  const f2 = ((ax + bx) * (ax + bx) + (ay + by) * (ay + by)) + ((az + bz) * (az + bz) + (aw + bw) * (aw + bw));
  if (!(Math.abs(unitGap(ax, ay, az, aw)) <= UNIT_SQUARED && Math.abs(unitGap(bx, by, bz, bw)) <= UNIT_SQUARED) || !(u >= 0 && u <= 1)) throwBadSlerp(a, b, u);
  const d = Math.sqrt(e2), s = Math.sqrt(f2);
  const sinW = (d * s) / 2;
  // the ends exactly; and b = -a exactly, where no one arc joins them: a
  if (u === 1) {
    for (let i = 0; i < 4; i++) out[i] = b[i]!;
    return out;
  }
  if (u === 0 || !(sinW > 0)) {
    for (let i = 0; i < 4; i++) out[i] = a[i]!;
    return out;
  }
  const w = 2 * Math.atan2(d, s);
  const ka = Math.sin((1 - u) * w) / sinW;
  const kb = Math.sin(u * w) / sinW;
  for (let i = 0; i < 4; i++) out[i] = ka * a[i]! + kb * b[i]!;
  return out;
}

/** Names the first of a, b, u that is wrong (a first, as the message reads). */
function throwBadSlerp(a: QuatLike, b: QuatLike, u: number): never {
  for (const [q, field] of [[a, 'a'], [b, 'b']] as const) {
    if (!q || q.length !== 4) throw new InvalidInputError(field, 'must be a quaternion [x, y, z, w]');
    const gap = unitGap(q[0]!, q[1]!, q[2]!, q[3]!), n2 = 1 + gap;
    if (!(Math.abs(gap) <= UNIT_SQUARED)) {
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
  if (!(Math.abs(unitGap(ax, ay, az, aw)) <= UNIT_SQUARED && Math.abs(unitGap(bx, by, bz, bw)) <= UNIT_SQUARED) || !(u >= 0 && u <= 1)) throwBadSlerp(a, b, u);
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
