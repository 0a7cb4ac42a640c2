/**
 * An independent reference for the rotation tests. Nothing here imports src/engine.
 *
 *  - Double-double arithmetic (Dekker 1971, Knuth's two-sum): about 32 significant
 *    digits, so that a reference computed with it is ~1e-30 from the true value and every
 *    error measured against it belongs to the code under test.
 *  - referenceSlerp: slerp computed a different way from the engine: the relative
 *    rotation r = conj(a) b, its axis and half-angle by atan2, then a (n sin(u phi/2),
 *    cos(u phi/2)), all in double-double, on the inputs normalized in double-double.
 *  - rotationAngleDD: the rotation angle between two quaternions as the axis-angle of
 *    conj(x) y, in double-double: 2 atan2(|vec(conj(x) y)|, |w(conj(x) y)|).
 *  - Plain double quaternion helpers (Hamilton product, conjugate, axis-angle, rotation
 *    vector) written from the definitions, and numerical derivatives of a rotation curve
 *    (one-sided stencils on the rotation vector relative to a base orientation), and the
 *    turned angle of a curve by fine subdivision.
 */

// ---------------------------------------------------------------------------------------
// double-double

/** hi + lo with |lo| <= ulp(hi) / 2. */
export type DD = readonly [hi: number, lo: number];

const SPLITTER = 134217729; // 2^27 + 1

function twoSum(a: number, b: number): DD {
  const s = a + b;
  const bb = s - a;
  return [s, (a - (s - bb)) + (b - bb)];
}

function quickTwoSum(a: number, b: number): DD {
  const s = a + b;
  return [s, b - (s - a)];
}

function split(a: number): DD {
  const t = SPLITTER * a;
  const hi = t - (t - a);
  return [hi, a - hi];
}

/** a * b exactly, as hi + lo (Dekker's product). */
function twoProd(a: number, b: number): DD {
  const p = a * b;
  const [ah, al] = split(a);
  const [bh, bl] = split(b);
  return [p, ((ah * bh - p) + ah * bl + al * bh) + al * bl];
}

export const dd = (x: number): DD => [x, 0];

export function ddAdd(a: DD, b: DD): DD {
  const [s, e] = twoSum(a[0], b[0]);
  const [t, f] = twoSum(a[1], b[1]);
  const [s2, e2] = quickTwoSum(s, e + t);
  return quickTwoSum(s2, e2 + f);
}

export const ddNeg = (a: DD): DD => [-a[0], -a[1]];
export const ddSub = (a: DD, b: DD): DD => ddAdd(a, ddNeg(b));

export function ddMul(a: DD, b: DD): DD {
  const [p, e] = twoProd(a[0], b[0]);
  return quickTwoSum(p, e + (a[0] * b[1] + a[1] * b[0]));
}

export function ddDiv(a: DD, b: DD): DD {
  const q1 = a[0] / b[0];
  const r1 = ddSub(a, ddMul(b, dd(q1)));
  const q2 = r1[0] / b[0];
  const r2 = ddSub(r1, ddMul(b, dd(q2)));
  const q3 = r2[0] / b[0];
  return ddAdd(quickTwoSum(q1, q2), dd(q3));
}

export function ddSqrt(a: DD): DD {
  if (a[0] <= 0) return dd(0);
  const s = Math.sqrt(a[0]);
  // one Newton step from the double root: s + (a - s^2) / 2s
  const r = ddSub(a, twoProd(s, s));
  return ddAdd(dd(s), dd(r[0] / (2 * s)));
}

export const toNumber = (a: DD): number => a[0] + a[1];

/** sin and cos by their Taylor series (for |x| <= 4, the range the tests need; 1e-31 there). */
export function ddSinCos(x: DD): { sin: DD; cos: DD } {
  if (!(Math.abs(x[0]) <= 4)) throw new Error(`ddSinCos: |x| = ${x[0]} outside the series' range`);
  const x2 = ddMul(x, x);
  let sin: DD = x, cos: DD = dd(1);
  let term: DD = x; // x^(2k+1) / (2k+1)!
  let cosTerm: DD = dd(1); // x^(2k) / (2k)!
  for (let k = 1; k < 40; k++) {
    cosTerm = ddDiv(ddMul(cosTerm, x2), dd((2 * k - 1) * (2 * k)));
    term = ddDiv(ddMul(term, x2), dd(2 * k * (2 * k + 1)));
    const sign = k % 2 === 1 ? -1 : 1;
    cos = ddAdd(cos, sign > 0 ? cosTerm : ddNeg(cosTerm));
    sin = ddAdd(sin, sign > 0 ? term : ddNeg(term));
    if (Math.abs(cosTerm[0]) < 1e-40 && Math.abs(term[0]) < 1e-40) break;
  }
  return { sin, cos };
}

/**
 * atan2(y, x) in double-double: the double atan2 t0 and one Newton-like correction,
 * t = t0 + atan(d), d = (y cos t0 - x sin t0) / (x cos t0 + y sin t0) (exactly tan(t - t0)),
 * with atan(d) = d - d^3/3 for the |d| ~ 1e-16 left.
 */
export function ddAtan2(y: DD, x: DD): DD {
  const t0 = Math.atan2(toNumber(y), toNumber(x));
  const { sin, cos } = ddSinCos(dd(t0));
  const num = ddSub(ddMul(y, cos), ddMul(x, sin));
  const den = ddAdd(ddMul(x, cos), ddMul(y, sin));
  const d = ddDiv(num, den);
  const d3 = ddMul(ddMul(d, d), d);
  return ddAdd(dd(t0), ddSub(d, ddDiv(d3, dd(3))));
}

// ---------------------------------------------------------------------------------------
// quaternions in double-double, [x, y, z, w]

export type QuatDD = readonly [DD, DD, DD, DD];
export type Quat = readonly [number, number, number, number];

export const quatDD = (q: ArrayLike<number>): QuatDD => [dd(q[0]!), dd(q[1]!), dd(q[2]!), dd(q[3]!)];
export const quatToNumbers = (q: QuatDD): [number, number, number, number] => [toNumber(q[0]), toNumber(q[1]), toNumber(q[2]), toNumber(q[3])];

function ddDot4(a: QuatDD, b: QuatDD): DD {
  let s = dd(0);
  for (let i = 0; i < 4; i++) s = ddAdd(s, ddMul(a[i]!, b[i]!));
  return s;
}

function ddScale4(a: QuatDD, k: DD): QuatDD {
  return [ddMul(a[0], k), ddMul(a[1], k), ddMul(a[2], k), ddMul(a[3], k)];
}

export function ddNormalize(a: QuatDD): QuatDD {
  return ddScale4(a, ddDiv(dd(1), ddSqrt(ddDot4(a, a))));
}

/** The Hamilton product a b (the rotation b, then a). */
export function ddMultiply(a: QuatDD, b: QuatDD): QuatDD {
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  const sum = (...terms: DD[]) => terms.reduce((s, t) => ddAdd(s, t), dd(0));
  return [
    sum(ddMul(aw, bx), ddMul(ax, bw), ddMul(ay, bz), ddNeg(ddMul(az, by))),
    sum(ddMul(aw, by), ddNeg(ddMul(ax, bz)), ddMul(ay, bw), ddMul(az, bx)),
    sum(ddMul(aw, bz), ddMul(ax, by), ddNeg(ddMul(ay, bx)), ddMul(az, bw)),
    sum(ddMul(aw, bw), ddNeg(ddMul(ax, bx)), ddNeg(ddMul(ay, by)), ddNeg(ddMul(az, bz))),
  ];
}

export const ddConjugate = (a: QuatDD): QuatDD => [ddNeg(a[0]), ddNeg(a[1]), ddNeg(a[2]), a[3]];

/**
 * The exact slerp of the rotations a and b (any non-zero length: both are normalized
 * first) along the shorter arc, at u: r = conj(a) b (b negated when a . b < 0), its
 * half-angle h = atan2(|vec r|, w_r) and axis n = vec r / |vec r|, then
 * a (n sin(u h), cos(u h)).
 */
export function referenceSlerp(a: ArrayLike<number>, b: ArrayLike<number>, u: number): QuatDD {
  const A = ddNormalize(quatDD(a));
  let B = ddNormalize(quatDD(b));
  if (ddDot4(A, B)[0] < 0) B = ddScale4(B, dd(-1));
  const r = ddMultiply(ddConjugate(A), B);
  const s = ddSqrt(ddAdd(ddAdd(ddMul(r[0], r[0]), ddMul(r[1], r[1])), ddMul(r[2], r[2])));
  if (s[0] === 0) return A;
  const half = ddAtan2(s, r[3]);
  const { sin, cos } = ddSinCos(ddMul(dd(u), half));
  const k = ddDiv(sin, s);
  return ddMultiply(A, [ddMul(r[0], k), ddMul(r[1], k), ddMul(r[2], k), cos]);
}

/**
 * The rotation angle (0..pi) between two rotations given as quaternions of any length
 * and either sign, in double-double: r = conj(x) y on the normalized inputs, then
 * 2 atan2(|vec r|, |w_r|).
 */
export function rotationAngleDD(x: ArrayLike<number> | QuatDD, y: ArrayLike<number> | QuatDD): number {
  const X = ddNormalize(isDD(x) ? x : quatDD(x));
  const Y = ddNormalize(isDD(y) ? y : quatDD(y));
  const r = ddMultiply(ddConjugate(X), Y);
  const s = ddSqrt(ddAdd(ddAdd(ddMul(r[0], r[0]), ddMul(r[1], r[1])), ddMul(r[2], r[2])));
  const w = r[3][0] < 0 ? ddNeg(r[3]) : r[3];
  return 2 * toNumber(ddAtan2(s, w));
}

/** | |q| - 1 |, with |q|^2 summed in double-double. */
export function unitError(q: ArrayLike<number>): number {
  const n2 = ddDot4(quatDD(q), quatDD(q));
  // |q| - 1 = (|q|^2 - 1) / (|q| + 1)
  return Math.abs(toNumber(ddSub(n2, dd(1)))) / (Math.sqrt(toNumber(n2)) + 1);
}

function isDD(q: ArrayLike<number> | QuatDD): q is QuatDD {
  return Array.isArray(q[0]);
}

// ---------------------------------------------------------------------------------------
// plain double helpers, from the definitions

export function qmul(a: ArrayLike<number>, b: ArrayLike<number>): Quat {
  const ax = a[0]!, ay = a[1]!, az = a[2]!, aw = a[3]!, bx = b[0]!, by = b[1]!, bz = b[2]!, bw = b[3]!;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

export const qconj = (q: ArrayLike<number>): Quat => [-q[0]!, -q[1]!, -q[2]!, q[3]!];
export const qneg = (q: ArrayLike<number>): Quat => [-q[0]!, -q[1]!, -q[2]!, -q[3]!];
export const qdot = (a: ArrayLike<number>, b: ArrayLike<number>): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!;
export const qnorm = (q: ArrayLike<number>): number => Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);

export function qnormalize(q: ArrayLike<number>): Quat {
  const n = qnorm(q);
  return [q[0]! / n, q[1]! / n, q[2]! / n, q[3]! / n];
}

/** [n sin(angle/2), cos(angle/2)] for the axis normalized. */
export function axisAngle(axis: ArrayLike<number>, angle: number): Quat {
  const n = Math.hypot(axis[0]!, axis[1]!, axis[2]!);
  const s = Math.sin(angle / 2) / n;
  return [axis[0]! * s, axis[1]! * s, axis[2]! * s, Math.cos(angle / 2)];
}

/**
 * The rotation vector (axis times angle, angle in [0, pi]) of the rotation q, by atan2;
 * the sign of q does not matter.
 */
export function rotationVector(q: ArrayLike<number>): [number, number, number] {
  const sign = q[3]! < 0 ? -1 : 1;
  const x = sign * q[0]!, y = sign * q[1]!, z = sign * q[2]!, w = sign * q[3]!;
  const s = Math.hypot(x, y, z);
  if (s === 0) return [0, 0, 0];
  const k = (2 * Math.atan2(s, w)) / s;
  return [x * k, y * k, z * k];
}

/** The rotation angle between two rotations in double: |rotationVector(conj(a) b)|. */
export function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const v = rotationVector(qmul(qconj(a), b));
  return Math.hypot(v[0], v[1], v[2]);
}

// ---------------------------------------------------------------------------------------
// derivatives of rotation curves

export type Vec3 = [number, number, number];
export type RotationCurve = (u: number) => ArrayLike<number>;

/**
 * The rotation vector of q(u) relative to the base orientation q0, expressed in the world
 * frame: rotationVector(q(u) conj(q0)). Near u0 (where q(u0) = q0) its first derivative is
 * the angular velocity vector (world frame) and, for a curve that is C2 on that side, its
 * second derivative is continuous across u0 exactly when the curve's is.
 */
function relative(f: RotationCurve, q0: ArrayLike<number>, u: number): Vec3 {
  return rotationVector(qmul(f(u), qconj(q0)));
}

/**
 * One-sided derivatives at u0 of the relative rotation vector, from samples at
 * u0 + side k h, k = 0..4 only (never across u0):
 *   f'(0)  = side (-25 f0 + 48 f1 - 36 f2 + 16 f3 - 3 f4) / 12h          (error h^4 f^(5) / 5)
 *   f''(0) = (35 f0 - 104 f1 + 114 f2 - 56 f3 + 11 f4) / 12h^2           (error 5 h^3 f^(5) / 6)
 * The base q0 is f(u0), so that f0 = 0.
 */
export function oneSidedRotationDerivatives(f: RotationCurve, u0: number, h: number, side: 1 | -1): { first: Vec3; second: Vec3 } {
  const q0 = Array.from(f(u0));
  const samples = [0, 1, 2, 3, 4].map((k) => relative(f, q0, u0 + side * k * h));
  const w1 = [-25, 48, -36, 16, -3], w2 = [35, -104, 114, -56, 11];
  const first: Vec3 = [0, 0, 0], second: Vec3 = [0, 0, 0];
  for (let d = 0; d < 3; d++) {
    let a = 0, b = 0;
    for (let k = 0; k < 5; k++) {
      a += w1[k]! * samples[k]![d]!;
      b += w2[k]! * samples[k]![d]!;
    }
    first[d] = (side * a) / (12 * h);
    second[d] = b / (12 * h * h);
  }
  return { first, second };
}

export const vecDistance = (a: ArrayLike<number>, b: ArrayLike<number>): number => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
export const vecNorm = (a: ArrayLike<number>): number => Math.hypot(a[0]!, a[1]!, a[2]!);

/**
 * The angle a rotation curve turns through between u0 and u1 (the rotation analogue of
 * arc length), by fine subdivision: the sum of `pieces` chord angles (each the rotation
 * angle between neighbouring samples, angleBetween: ~2e-16 each), Richardson-extrapolated
 * from `pieces`, 2 `pieces` and 4 `pieces` (a chord sum errs by c2 h^2 + c4 h^4 + O(h^6)
 * on a smooth stretch, since a chord is s - k^2 s^3 / 24 + O(s^5) of its arc s: the
 * Romberg combination (64 A4 - 20 A2 + A1) / 45 leaves O(h^6)). `breaks` (keys, where the
 * curve is only C0 or C1) become piece ends so that every piece is smooth.
 */
export function turnedAngle(f: RotationCurve, u0: number, u1: number, options: { pieces?: number; breaks?: readonly number[] } = {}): number {
  const pieces = options.pieces ?? 64;
  const cuts = [u0, ...(options.breaks ?? []).filter((b) => b > u0 && b < u1), u1];
  const chordSum = (n: number): number => {
    let sum = 0;
    for (let c = 0; c + 1 < cuts.length; c++) {
      const a = cuts[c]!, b = cuts[c + 1]!;
      let previous = Array.from(f(a));
      for (let k = 1; k <= n; k++) {
        const next = Array.from(f(k === n ? b : a + ((b - a) * k) / n));
        sum += angleBetween(previous, next);
        previous = next;
      }
    }
    return sum;
  };
  const a1 = chordSum(pieces), a2 = chordSum(2 * pieces), a4 = chordSum(4 * pieces);
  return (64 * a4 - 20 * a2 + a1) / 45;
}
