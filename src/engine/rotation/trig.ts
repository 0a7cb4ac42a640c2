/**
 * The kernels the Bezier arcs and slerp's wide arcs write out, the wide arcs' asin
 * polynomial (asinTail, slerp.ts arcSlerp), and a sine and cosine of any angle together for
 * the deformers' loops (sinCos, at the end), as inline polynomials instead of calls to
 * Math.sin and Math.cos, which V8 compiles to calls into C (fdlibm's own code): inline they
 * are scheduled with the rest of the slerp, which then makes no call at all. The sine and
 * cosine polynomials and their coefficients are fdlibm's, the library behind V8's Math, so
 * the accuracy is Math's: under one unit in the last place on these ranges
 * (tests/engine/rotation/trig.test.ts); asinTail's are fitted (scripts/fit-asin-tail.py).
 *
 * fdlibm's notice (its files name SunPro or SunSoft as the business):
 * ====================================================
 * Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
 *
 * Developed at SunPro, a Sun Microsystems, Inc. business.
 * Permission to use, copy, modify, and distribute this
 * software is freely granted, provided that this notice
 * is preserved.
 * ====================================================
 *
 * The coefficients are written as literals inside the expressions (not named constants):
 * V8 then folds them into the code, where module constants are loads.
 */

/** pi/4 as a double (0x3FE921FB54442D18, just below it): where fdlibm leaves its kernels. */
export const QUARTER_PI = 0.7853981633974483;
/** pi/2 in two parts: the first 33 bits (PIO2_1) and the rest (PIO2_1T), fdlibm's pio2_1, pio2_1t. */
export const PIO2_1 = 1.57079632673412561417e+00;
export const PIO2_1T = 6.07710050650619224932e-11;

/**
 * H(X) = (asin(sqrt X) / sqrt X - 1) / X for 1/64 <= X <= 1/2 (and a rounding beyond), so
 * that asin(sqrt X) / sqrt X = 1 + X H(X) within one ulp: the wide arcs' angle from X = sin^2
 * of half the 4D angle (slerp.ts arcSlerp). A polynomial of degree 18 in m = X - 1/4 by
 * Estrin's scheme: no square root, division or atan before it, the chain slerp's wide arcs
 * would otherwise wait on. It is the Chebyshev interpolant of H on [1/66, 0.50001] (mpmath
 * chebyfit at 60 digits; scripts/fit-asin-tail.py prints these coefficients), within 1.4e-17 of H (about 0.2) there, so that 1 + X H is off by
 * its rounding: 0.64 ulp at worst over 20001 evenly spaced X (tests/engine/rotation/trig.test.ts).
 * H's nearest singularity, at X = 1 (asin at 1), sets the 19 terms. Summed as 1 + X H
 * rather than as one polynomial with its constant first: each of Estrin's sums would round
 * at the size of 1 (2.5 ulp in all, tried), where X H is at most 0.11.
 */
export function asinTail(X: number): number {
  const m = X - 0.25, m2 = m * m, m4 = m2 * m2, m8 = m4 * m4;
  const q0 = (0.18879020478639097 + m * 0.10486307831566694) + m2 * (0.07967743003166493 + m * 0.0703254260104261);
  const q1 = (0.06774274873088122 + m * 0.06909194184569467) + m2 * (0.07335776745717774 + m * 0.0802409962855919);
  const q2 = (0.08980578133030957 + m * 0.10235814630348292) + m2 * (0.11840810059603118 + m * 0.13856679776692396);
  const q3 = (0.16368957292973488 + m * 0.19768812890366047) + m2 * (0.24227472373768683 + m * 0.2561960112516427);
  const q4 = (0.2679337078595259 + m * 0.6545333553227869) + m2 * 0.9831471273898659;
  return ((q0 + m4 * q1) + m8 * (q2 + m4 * q3)) + (m8 * m8) * q4;
}

/*
 * The two fdlibm kernels, each on |x| <= pi/4 with a tail y of an argument x + y:
 *   sin: k_sin.c, x + v (S1 + z r), or with a tail x - ((z (y/2 - v r) - y) - v S1),
 *        z = x^2, v = z x, r = S2 + z S3 + z^2 S4 + z^3 S5 + z^4 S6 (Horner in k_sin.c,
 *        Estrin's scheme here);
 *   cos: FreeBSD k_cos.c, c + (((1 - c) - z/2) + (z r - x y)), c = 1 - z/2 rounded,
 *        r = z (C1 + z (C2 + z C3)) + z^4 (C4 + z (C5 + z C6)).
 * Each is written out where it is used rather than called: V8 inlines calls up to a budget
 * of bytecode per compiled function, and counts a callee's own inlined callees again, so
 * that nested calls would leave slerp with an out-of-line kernel (and its doubles boxed).
 */

/** 2 / pi, for the quadrant of an argument. */
const TWO_OVER_PI = 0.6366197723675814;
/** 1.5 2^52: adding and subtracting it rounds a double below 2^51 to the nearest whole number. */
const ROUNDER = 6755399441055744;
/** Up to this |x| sinCos reduces by pi/2 in two parts (k PIO2_1 exact for |k| < 2^20); beyond, Math's. */
const SIN_COS_REDUCED = 1e6;
/** cos and sin of q pi/2, q = 0..3: the quadrant turns the kernels' pair without a branch. */
const QUADRANT_COS = Float64Array.of(1, 0, -1, 0);
const QUADRANT_SIN = Float64Array.of(0, 1, 0, -1);

/**
 * sin(x) into out[0], cos(x) into out[1] and 1 - cos(x) into out[2], together: one reduction x = k pi/2 + r,
 * |r| <= pi/4 (Cody and Waite in two parts, fdlibm e_rem_pio2.c's first step; k rounded by
 * adding and subtracting 1.5 2^52: two additions, measured several times faster here than
 * Math.round), then both kernels above on r (k_sin.c's and k_cos.c's polynomials without their
 * tails), turned into place by the quadrant: sin x = sin r cos(k pi/2) + cos r sin(k pi/2),
 * cos x = cos r cos(k pi/2) - sin r sin(k pi/2), products by 0 and +-1 and so exact; in the
 * quadrant of 0 (k = 0 mod 4), 1 - cos x = 1 - cos r is taken from the kernel before its 1
 * is added (no cancellation for small x), elsewhere it is 1 - cos x as it stands. The
 * reduced r is good to about 1e-16 absolute, so the result is too: within an ulp of 1
 * (2.2e-16) of Math.sin and Math.cos for |x| up to 1e6 (tests/engine/rotation/trig.test.ts),
 * though not to an ulp of a sine near 0 at a multiple of pi; beyond 1e6, it calls them. For loops that
 * need both of one angle a vertex (the twist and bend of deform/global.ts). out: 3 numbers.
 */
export function sinCos(x: number, out: Float64Array): void {
  if (!(x <= SIN_COS_REDUCED && x >= -SIN_COS_REDUCED)) {
    const c = Math.cos(x);
    out[0] = Math.sin(x);
    out[1] = c;
    out[2] = 1 - c;
    return;
  }
  const k = (x * TWO_OVER_PI + ROUNDER) - ROUNDER;
  const r = (x - k * PIO2_1) - k * PIO2_1T;
  const z = r * r, w = z * z;
  const rs = (8.33333333332248946124e-03 + z * -1.98412698298579493134e-04)
    + w * ((2.75573137070700676789e-06 + z * -2.50507602534068634195e-08) + w * 1.58969099521155010221e-10);
  const s = r + z * r * (-1.66666666666666324348e-01 + z * rs);
  const rc = z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 + z * 2.48015872894767294178e-05))
    + w * w * (-2.75573143513906633035e-07 + z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
  const hz = 0.5 * z, one = 1 - hz;
  const c = one + (((1 - one) - hz) + z * rc);
  const q = k & 3;
  const qc = QUADRANT_COS[q]!, qs = QUADRANT_SIN[q]!;
  const cx = c * qc - s * qs;
  out[0] = s * qc + c * qs;
  out[1] = cx;
  out[2] = q === 0 ? hz - z * rc : 1 - cx;
}
