import { InvalidInputError } from '../errors';
import { keyAt } from './keys';
import { double } from './operators';
import { conjugate, exp, log, multiply } from './quaternion';

const MAX_NEWTON_ITERATIONS = 30;
const FIT_TOLERANCE = 1e-15;
const ACCEPT_TOLERANCE = 1e-13;
const JACOBIAN_STEP = 1e-7;
const fitValue = new Float64Array(4), fitResidual = new Float64Array(4);
const step = new Float64Array(4), inverse = new Float64Array(4), scaled = new Float64Array(3), partial = new Float64Array(4);

/**
 * A C2 rotation curve: Kim, Kim and Shin's cumulative form of the uniform cubic B-spline
 * (SIGGRAPH 1995, "A general construction scheme for unit quaternion curves with simple
 * high order derivatives"). With the cumulative basis B~_j = sum_{l >= j} B_l, segment i is
 *   q(v) = c_{i-1} exp(w_i B~1(v)) exp(w_{i+1} B~2(v)) exp(w_{i+2} B~3(v)),  w_k = log(c_{k-1}^-1 c_k),
 * B~1 = 1 - (1 - v)^3 / 6, B~2 = (1 + 3v + 3v^2 - 2v^3) / 6, B~3 = v^3 / 6: a product of
 * rotations whose angular velocity and acceleration are continuous because the B~ are C2.
 * A B-spline passes near its control points, not through them, so the control points are
 * fitted by Newton's method until the curve meets every key to rounding (about 1e-15 rad;
 * the Jacobi iteration of the 1 4 1 / 6 system this replaced stalled or diverged once
 * neighbouring keys were 90 degrees or more apart); reflected phantom control points at
 * the ends make the end keys exact.
 */
export class CumulativeBSpline {
  readonly segmentCount: number;
  /** c_{-1} .. c_N at index k + 1. */
  private readonly control: Float64Array;
  /** w_k = log(c_{k-1}^-1 c_k) for k = 0 .. N, 3 numbers each. */
  private readonly steps: Float64Array;

  constructor(keys: Float64Array) {
    const count = keys.length / 4;
    this.segmentCount = count - 1;
    this.control = new Float64Array((count + 2) * 4);
    this.control.set(keys, 4);
    this.steps = new Float64Array((count + 1) * 3);
    this.fit(keys);
  }

  at(segment: number, v: number, out: Float64Array): Float64Array {
    const u = 1 - v;
    const b1 = 1 - (u * u * u) / 6;
    const b2 = (1 + 3 * v + 3 * v * v - 2 * v * v * v) / 6;
    const b3 = (v * v * v) / 6;
    out.set(this.control.subarray(segment * 4, segment * 4 + 4));
    this.applyStep(out, segment, b1);
    this.applyStep(out, segment + 1, b2);
    return this.applyStep(out, segment + 2, b3);
  }

  /** out = out exp(b w_k). */
  private applyStep(out: Float64Array, k: number, b: number): Float64Array {
    const o = k * 3;
    scaled[0] = this.steps[o]! * b;
    scaled[1] = this.steps[o + 1]! * b;
    scaled[2] = this.steps[o + 2]! * b;
    partial.set(out);
    return multiply(out, partial, exp(step, scaled));
  }

  private point(k: number): Float64Array {
    return this.control.subarray((k + 1) * 4, (k + 2) * 4);
  }

  private updateSteps(): void {
    const count = this.segmentCount + 1;
    double(this.point(-1), this.point(1), this.point(0));
    double(this.point(count), this.point(count - 2), this.point(count - 1));
    for (let k = 0; k <= count; k++) {
      conjugate(inverse, this.point(k - 1));
      log(this.steps.subarray(k * 3, k * 3 + 3), multiply(step, inverse, this.point(k)));
    }
  }

  /** Rotation-vector residuals log(value_k^-1 key_k) of the interior keys into `out` (3 per key); returns the largest angle. */
  private residuals(keys: Float64Array, out: Float64Array): number {
    const count = this.segmentCount + 1;
    this.updateSteps();
    let worst = 0;
    for (let k = 1; k < count - 1; k++) {
      this.at(k, 0, fitValue);
      multiply(fitResidual, conjugate(inverse, fitValue), keyAt(keys, k));
      // the shorter way to the key, whichever sign the product took
      if (fitResidual[3]! < 0) for (let i = 0; i < 4; i++) fitResidual[i] = -fitResidual[i]!;
      const r = log(out.subarray(k * 3, k * 3 + 3), fitResidual);
      worst = Math.max(worst, 2 * Math.hypot(r[0]!, r[1]!, r[2]!));
    }
    return worst;
  }

  /** c_k = base_k exp(t delta_k) for the interior control points. */
  private moveControls(base: Float64Array, delta: Float64Array, t: number, only = -1): void {
    const count = this.segmentCount + 1;
    for (let k = 1; k < count - 1; k++) {
      if (only >= 0 && k % 3 !== only) continue;
      for (let i = 0; i < 3; i++) scaled[i] = t * delta[k * 3 + i]!;
      multiply(this.point(k), base.subarray((k + 1) * 4, (k + 2) * 4), exp(step, scaled));
    }
  }

  /**
   * Newton's method on the residuals F_k(c) = log(q(key k)^-1 key_k), k = 1 .. N-2, in
   * the control points' own frames, c_k -> c_k exp(delta_k). Key k's value depends on
   * c_{k-1}, c_k, c_{k+1} only, so the Jacobian is block tridiagonal (3 x 3 blocks): it is
   * taken by forward differences, perturbing every third control point at once (9
   * residual evaluations), and solved by block elimination; a step that does not reduce
   * the worst residual is halved.
   */
  private fit(keys: Float64Array): void {
    const count = this.segmentCount + 1;
    const n3 = count * 3;
    const F = new Float64Array(n3), Fp = new Float64Array(n3), delta = new Float64Array(n3);
    const lower = new Float64Array(count * 9), diag = new Float64Array(count * 9), upper = new Float64Array(count * 9);
    const base = new Float64Array(this.control.length);
    let worst = this.residuals(keys, F);
    for (let iteration = 0; iteration < MAX_NEWTON_ITERATIONS && worst > FIT_TOLERANCE; iteration++) {
      base.set(this.control);
      for (let color = 0; color < 3; color++) {
        for (let d = 0; d < 3; d++) {
          delta.fill(0);
          for (let l = 1; l < count - 1; l++) if (l % 3 === color) delta[l * 3 + d] = JACOBIAN_STEP;
          this.moveControls(base, delta, 1, color);
          this.residuals(keys, Fp);
          this.control.set(base);
          for (let l = 1; l < count - 1; l++) {
            if (l % 3 !== color) continue;
            // column d of the blocks (k, l) for k = l - 1, l, l + 1
            for (let k = Math.max(1, l - 1); k <= Math.min(count - 2, l + 1); k++) {
              const blocks = k < l ? upper : k === l ? diag : lower;
              for (let r = 0; r < 3; r++) blocks[k * 9 + r * 3 + d] = (Fp[k * 3 + r]! - F[k * 3 + r]!) / JACOBIAN_STEP;
            }
          }
        }
      }
      if (!solveBlockTridiagonal(lower, diag, upper, F, delta, count)) break;
      // J delta = F; the Newton step is -delta, halved until the worst residual falls
      let t = -1, improved = false, stalled = false;
      for (let halving = 0; halving < 12; halving++, t /= 2) {
        this.moveControls(base, delta, t);
        const next = this.residuals(keys, Fp);
        if (next < worst) {
          // at rounding level a step gains little: stop there rather than iterate on noise
          stalled = next > worst / 2 && next < 4e-15;
          worst = next;
          F.set(Fp);
          improved = true;
          break;
        }
        this.control.set(base);
      }
      if (!improved) {
        worst = this.residuals(keys, F);
        break;
      }
      if (stalled) break;
    }
    this.updateSteps();
    if (!(worst <= ACCEPT_TOLERANCE)) {
      throw new InvalidInputError('keys', `no C2 curve through these keys was found (off by ${worst.toExponential(1)} rad); are two neighbouring keys almost half a turn apart?`);
    }
  }
}

/**
 * Solves the block tridiagonal system (3 x 3 blocks, rows 1 .. count-2) lower_k x_{k-1} +
 * diag_k x_k + upper_k x_{k+1} = rhs_k by block elimination (the block Thomas algorithm);
 * false if a pivot block is singular.
 */
function solveBlockTridiagonal(lower: Float64Array, diag: Float64Array, upper: Float64Array, rhs: Float64Array, x: Float64Array, count: number): boolean {
  const first = 1, last = count - 2;
  if (last < first) return true;
  const inv = new Float64Array(9), m = new Float64Array(9);
  const d = diag.slice(), b = rhs.slice();
  for (let k = first; k <= last; k++) {
    if (k > first) {
      // m = lower_k inv(d_{k-1}); d_k -= m upper_{k-1}; b_k -= m b_{k-1}
      if (!invert3(inv, d, (k - 1) * 9)) return false;
      mul3(m, 0, lower, k * 9, inv, 0);
      for (let r = 0; r < 3; r++) {
        for (let c = 0; c < 3; c++) {
          let s = 0;
          for (let j = 0; j < 3; j++) s += m[r * 3 + j]! * upper[(k - 1) * 9 + j * 3 + c]!;
          d[k * 9 + r * 3 + c] = d[k * 9 + r * 3 + c]! - s;
        }
        let s = 0;
        for (let j = 0; j < 3; j++) s += m[r * 3 + j]! * b[(k - 1) * 3 + j]!;
        b[k * 3 + r] = b[k * 3 + r]! - s;
      }
    }
  }
  for (let k = last; k >= first; k--) {
    let r0 = b[k * 3]!, r1 = b[k * 3 + 1]!, r2 = b[k * 3 + 2]!;
    if (k < last) {
      const u = k * 9, n = (k + 1) * 3;
      r0 -= upper[u]! * x[n]! + upper[u + 1]! * x[n + 1]! + upper[u + 2]! * x[n + 2]!;
      r1 -= upper[u + 3]! * x[n]! + upper[u + 4]! * x[n + 1]! + upper[u + 5]! * x[n + 2]!;
      r2 -= upper[u + 6]! * x[n]! + upper[u + 7]! * x[n + 1]! + upper[u + 8]! * x[n + 2]!;
    }
    if (!invert3(inv, d, k * 9)) return false;
    for (let r = 0; r < 3; r++) x[k * 3 + r] = inv[r * 3]! * r0 + inv[r * 3 + 1]! * r1 + inv[r * 3 + 2]! * r2;
  }
  return true;
}

/** out = a b for 3 x 3 row-major blocks at offsets. */
function mul3(out: Float64Array, o: number, a: Float64Array, ao: number, b: Float64Array, bo: number): void {
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) {
      out[o + r * 3 + c] = a[ao + r * 3]! * b[bo + c]! + a[ao + r * 3 + 1]! * b[bo + 3 + c]! + a[ao + r * 3 + 2]! * b[bo + 6 + c]!;
    }
  }
}

/** The inverse of the 3 x 3 block at offset o, by cofactors; false if it is singular. */
function invert3(out: Float64Array, a: Float64Array, o: number): boolean {
  const a00 = a[o]!, a01 = a[o + 1]!, a02 = a[o + 2]!, a10 = a[o + 3]!, a11 = a[o + 4]!, a12 = a[o + 5]!, a20 = a[o + 6]!, a21 = a[o + 7]!, a22 = a[o + 8]!;
  const c00 = a11 * a22 - a12 * a21, c01 = a12 * a20 - a10 * a22, c02 = a10 * a21 - a11 * a20;
  const det = a00 * c00 + a01 * c01 + a02 * c02;
  if (!(Math.abs(det) > 1e-300) || !Number.isFinite(det)) return false;
  out[0] = c00 / det; out[1] = (a02 * a21 - a01 * a22) / det; out[2] = (a01 * a12 - a02 * a11) / det;
  out[3] = c01 / det; out[4] = (a00 * a22 - a02 * a20) / det; out[5] = (a02 * a10 - a00 * a12) / det;
  out[6] = c02 / det; out[7] = (a01 * a20 - a00 * a21) / det; out[8] = (a00 * a11 - a01 * a10) / det;
  return true;
}
