/**
 * An exact slerp reference that shares no code with the engine: quaternions in binary fixed
 * point on BigInt, 240 fraction bits (about 72 decimal digits), with sqrt by integer Newton,
 * sin and cos by Taylor series, atan by Taylor series after two half-angle reductions and pi
 * by Machin's formula. Doubles enter exactly (their bits are decoded, not multiplied); every
 * operation after that is off by at most a few units of 2^-240 = 5.7e-73, so against errors
 * of 1e-17 and up the reference is exact. `referenceSelfCheck` validates it (pi against its
 * published digits, the functions against Math's, the slerp two independent ways).
 *
 * slerp(a, b, u) is defined on rotations: with A = a/|a| and B = b/|b| (exactly), the
 * relative rotation r = A^-1 B, negated if its w < 0 (the shorter arc, q and -q being the
 * same rotation), r = [n sin(phi), cos(phi)], and slerp = A [n sin(u phi), cos(u phi)].
 */

/** A real number x as the integer round(x * 2^FRAC). */
type Fx = bigint;
type FxQuat = [Fx, Fx, Fx, Fx];

const FRAC = 240n;
const ONE: Fx = 1n << FRAC;
const SCALE = 2 ** Number(FRAC);

const bits = new DataView(new ArrayBuffer(8));

/** A double exactly as fixed point (bits below 2^-240 are dropped; none of ours has any). */
export function fx(x: number): Fx {
  if (!Number.isFinite(x)) throw new Error(`reference: not a finite number: ${x}`);
  if (x === 0) return 0n;
  bits.setFloat64(0, x);
  const raw = bits.getBigUint64(0);
  const negative = raw >> 63n === 1n;
  const exponent = Number((raw >> 52n) & 0x7ffn);
  const fraction = raw & ((1n << 52n) - 1n);
  const mantissa = exponent === 0 ? fraction : fraction | (1n << 52n);
  const shift = BigInt((exponent === 0 ? -1074 : exponent - 1075)) + FRAC;
  const v = shift >= 0n ? mantissa << shift : mantissa >> -shift;
  return negative ? -v : v;
}

/** The nearest double (Number(bigint) rounds to nearest; the division by 2^240 is exact). */
export function toDouble(x: Fx): number {
  return Number(x) / SCALE;
}

function mul(a: Fx, b: Fx): Fx {
  return (a * b) >> FRAC;
}

function div(a: Fx, b: Fx): Fx {
  return (a << FRAC) / b;
}

function isqrt(n: bigint): bigint {
  if (n < 0n) throw new Error('reference: sqrt of a negative number');
  if (n < 2n) return n;
  let x = 1n << BigInt((n.toString(2).length + 1) >> 1);
  for (;;) {
    const y = (x + n / x) >> 1n;
    if (y >= x) return x;
    x = y;
  }
}

function sqrt(a: Fx): Fx {
  return isqrt(a << FRAC);
}

function abs(a: Fx): Fx {
  return a < 0n ? -a : a;
}

/** sin and cos by their Taylor series, for |x| <= 2 (all we need: half-angles up to pi/2). */
function sinCos(x: Fx): [Fx, Fx] {
  if (abs(x) > 2n * ONE) throw new Error('reference: sinCos argument out of range');
  let sin = 0n, cos = 0n;
  let term = ONE; // x^k / k!
  for (let k = 0; term !== 0n; k++) {
    if (k % 4 === 0) cos += term;
    else if (k % 4 === 1) sin += term;
    else if (k % 4 === 2) cos -= term;
    else sin -= term;
    term = k === 0 ? x : mul(term, x) / BigInt(k + 1);
    if (k > 400) throw new Error('reference: sinCos did not converge');
  }
  return [sin, cos];
}

/** atan(x) for 0 <= x <= 1: two half-angle reductions x -> x / (1 + sqrt(1 + x^2)), then Taylor. */
function atanUnit(x: Fx): Fx {
  let y = x;
  for (let r = 0; r < 2; r++) y = div(y, ONE + sqrt(ONE + mul(y, y)));
  return 4n * atanSeries(y);
}

/** atan(y) by its Taylor series, |y| <= 0.2. */
function atanSeries(y: Fx): Fx {
  const y2 = mul(y, y);
  let power = y, sum = 0n;
  for (let k = 0; power !== 0n; k++) {
    const term = power / BigInt(2 * k + 1);
    sum += k % 2 === 0 ? term : -term;
    power = mul(power, y2);
    if (k > 400) throw new Error('reference: atan did not converge');
  }
  return sum;
}

/** Machin: pi = 16 atan(1/5) - 4 atan(1/239). */
export const PI: Fx = 16n * atanSeries(ONE / 5n) - 4n * atanSeries(ONE / 239n);

/** atan2(y, x) for y >= 0, x >= 0 (not both 0), in [0, pi/2]. */
function atan2Quadrant(y: Fx, x: Fx): Fx {
  if (y === 0n) return 0n;
  if (x === 0n) return PI / 2n;
  return y <= x ? atanUnit(div(y, x)) : PI / 2n - atanUnit(div(x, y));
}

function qmul(a: FxQuat, b: FxQuat): FxQuat {
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  return [
    mul(ax, bw) + mul(aw, bx) + mul(ay, bz) - mul(az, by),
    mul(ay, bw) + mul(aw, by) + mul(az, bx) - mul(ax, bz),
    mul(az, bw) + mul(aw, bz) + mul(ax, by) - mul(ay, bx),
    mul(aw, bw) - mul(ax, bx) - mul(ay, by) - mul(az, bz),
  ];
}

function conj(q: FxQuat): FxQuat {
  return [-q[0], -q[1], -q[2], q[3]];
}

/** The length, from the exact sum of squares (2 FRAC fraction bits): exact to one unit even when tiny. */
function norm(q: readonly Fx[]): Fx {
  return isqrt(q.reduce((s, c) => s + c * c, 0n));
}

function normalize(q: FxQuat): FxQuat {
  const n = norm(q);
  return q.map((c) => div(c, n)) as FxQuat;
}

export function fxQuat(q: ArrayLike<number>): FxQuat {
  return [fx(q[0]!), fx(q[1]!), fx(q[2]!), fx(q[3]!)];
}

/** [n sin(half), cos(half)] for a unit axis n given as doubles (normalized exactly here). */
export function fxAxisAngle(axis: readonly number[], angle: number): FxQuat {
  const n = [fx(axis[0]!), fx(axis[1]!), fx(axis[2]!)];
  const len = norm(n);
  const [s, c] = sinCos(fx(angle) / 2n);
  return [div(mul(n[0]!, s), len), div(mul(n[1]!, s), len), div(mul(n[2]!, s), len), c];
}

export function multiplyFx(a: FxQuat, b: FxQuat): FxQuat {
  return qmul(a, b);
}

export function quatToDoubles(q: FxQuat): Float64Array {
  return Float64Array.from(q, toDouble);
}

/** r^u for a unit quaternion r with w >= 0: [n sin(u phi), cos(u phi)]. */
function power(r: FxQuat, u: Fx): FxQuat {
  const s = norm([r[0], r[1], r[2]]);
  if (s === 0n) return [0n, 0n, 0n, ONE];
  const phi = atan2Quadrant(s, r[3]);
  const [sin, cos] = sinCos(mul(u, phi));
  // the axis first (r / s is O(1)), then the sine: dividing r sin by s would magnify the
  // product's last unit by 1/s, 1e-60 absolute at the smallest angles
  return [mul(div(r[0], s), sin), mul(div(r[1], s), sin), mul(div(r[2], s), sin), cos];
}

function shorter(r: FxQuat): FxQuat {
  return r[3] < 0n ? (r.map((c) => -c) as FxQuat) : r;
}

/** The exact slerp of the rotations a and b (doubles, any length) at u, a unit quaternion. */
export function referenceSlerp(a: ArrayLike<number>, b: ArrayLike<number>, u: number): FxQuat {
  const A = normalize(fxQuat(a)), B = normalize(fxQuat(b));
  return qmul(A, power(shorter(qmul(conj(A), B)), fx(u)));
}

/**
 * The same rotation the other way round, as a check: from B (with the sign nearer A) back
 * towards A by 1 - u.
 */
function referenceSlerpFromB(a: ArrayLike<number>, b: ArrayLike<number>, u: number): FxQuat {
  const A = normalize(fxQuat(a));
  let B = normalize(fxQuat(b));
  if (qmul(conj(A), B)[3] < 0n) B = B.map((c) => -c) as FxQuat;
  return qmul(B, power(shorter(qmul(conj(B), A)), ONE - fx(u)));
}

/**
 * The rotation angle (rad) between the rotation of q (doubles, any length: the rotation of q
 * does not depend on its length) and the unit reference e: 2 atan2(|v|, |w|) of e^-1 q, with
 * |v| and |w| exact in fixed point and only the final atan2 in doubles (relative error 1e-16
 * of an error, not of an angle).
 */
export function angleError(q: ArrayLike<number>, e: FxQuat): number {
  const rel = qmul(conj(e), fxQuat(q));
  const v = norm([rel[0], rel[1], rel[2]]);
  return 2 * Math.atan2(toDouble(v), toDouble(abs(rel[3])));
}

/** | |q| - 1 | of the doubles q, exactly. */
export function unitError(q: ArrayLike<number>): number {
  return Math.abs(toDouble(norm(fxQuat(q)) - ONE));
}

/** The rotation angle between two fixed-point quaternions, in fixed point. */
function fxAngle(p: FxQuat, q: FxQuat): Fx {
  const rel = qmul(conj(p), q);
  return 2n * atan2Quadrant(norm([rel[0], rel[1], rel[2]]), abs(rel[3]));
}

const PI_DIGITS = '314159265358979323846264338327950288419716939937510582097494459230781640628620899862803482534211706798214808651328230664709384460955058223172535940812848111745028410270193852110555964462294895493038196';

export interface SelfCheck {
  /** Digits of pi that agree with the published value (of 70 compared). */
  readonly piDigits: number;
  /** Largest |f_ref(x) - f_Math(x)| in ulps of the result over sin, cos, atan at seeded x. */
  readonly mathUlps: number;
  /** Largest |sin^2 + cos^2 - 1| and |atan(tan x) - x|, in the reference. */
  readonly identities: number;
  /** Largest angle (rad) between the slerp from A and the slerp back from B. */
  readonly twoRoutes: number;
  /** Largest |angle(A, slerp(u)) - u angle(A, B)| and |angle(slerp(u), B) - (1 - u) angle(A, B)| (rad). */
  readonly split: number;
}

/**
 * Validates the reference: `pairs` are test pairs [a, b, u] in doubles; `xs` are arguments in
 * (0, 1.5] for the function checks.
 */
export function referenceSelfCheck(pairs: ReadonlyArray<readonly [ArrayLike<number>, ArrayLike<number>, number]>, xs: readonly number[]): SelfCheck {
  const scaled = (PI * 10n ** 69n) >> FRAC;
  let piDigits = 0;
  const got = scaled.toString();
  while (piDigits < 70 && got[piDigits] === PI_DIGITS[piDigits]) piDigits++;
  let mathUlps = 0, identities = 0;
  const ulp = (x: number) => {
    const e = Math.floor(Math.log2(Math.abs(x)));
    return 2 ** (e - 52);
  };
  for (const x of xs) {
    const [s, c] = sinCos(fx(x));
    const t = atanUnit(fx(Math.min(x, 1)));
    mathUlps = Math.max(mathUlps,
      Math.abs(toDouble(s) - Math.sin(x)) / ulp(Math.sin(x)),
      Math.abs(toDouble(c) - Math.cos(x)) / ulp(Math.cos(x)),
      Math.abs(toDouble(t) - Math.atan(Math.min(x, 1))) / ulp(Math.atan(Math.min(x, 1))));
    const y = fx(x / 2);
    const [sy, cy] = sinCos(y);
    identities = Math.max(identities,
      Math.abs(toDouble(mul(s, s) + mul(c, c) - ONE)),
      Math.abs(toDouble(atan2Quadrant(sy, cy) - y)));
  }
  let twoRoutes = 0, split = 0;
  for (const [a, b, u] of pairs) {
    const e = referenceSlerp(a, b, u), f = referenceSlerpFromB(a, b, u);
    twoRoutes = Math.max(twoRoutes, toDouble(fxAngle(e, f)));
    const A = normalize(fxQuat(a)), B = normalize(fxQuat(b));
    const whole = fxAngle(A, B), U = fx(u);
    split = Math.max(split, toDouble(abs(fxAngle(A, e) - mul(U, whole))), toDouble(abs(fxAngle(e, B) - mul(ONE - U, whole))));
  }
  return { piDigits, mathUlps, identities, twoRoutes, split };
}
